"""The stop request: SIGTERM or a first Ctrl-C asks the training loop to stop after its
iteration; a second Ctrl-C stops at once; the previous handlers come back afterwards."""

import os
import signal
import threading

import pytest

from sipp_pomdp.run.stop import Stopped, StopRequest


def test_sigterm_and_a_first_ctrl_c_only_ask_and_a_second_ctrl_c_stops_at_once(capsys):
    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    with StopRequest("train: run") as stop:
        assert not stop.requested
        os.kill(os.getpid(), signal.SIGINT)
        assert stop.signum == signal.SIGINT  # the process goes on: the loop decides when
        os.kill(os.getpid(), signal.SIGTERM)  # a sweep's SIGTERM after the terminal's Ctrl-C
        assert stop.signum == signal.SIGINT
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
    assert (signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)) == before
    err = capsys.readouterr().err
    assert err.count("stopping at the end of this iteration") == 1 and "Ctrl-C again" in err


def test_sigterm_is_asked_once_and_the_exit_code_is_the_shells():
    with StopRequest() as stop:
        os.kill(os.getpid(), signal.SIGTERM)
        os.kill(os.getpid(), signal.SIGTERM)
        assert stop.signum == signal.SIGTERM
    assert Stopped(signal.SIGTERM, "x").returncode == 143 and Stopped(signal.SIGINT, "x").returncode == 130


def test_outside_the_main_thread_it_installs_nothing():
    seen = {}

    def enter():
        with StopRequest() as stop:
            seen["handler"] = signal.getsignal(signal.SIGTERM)
            seen["requested"] = stop.requested

    before = signal.getsignal(signal.SIGTERM)
    thread = threading.Thread(target=enter)
    thread.start()
    thread.join()
    assert seen == {"handler": before, "requested": False}
