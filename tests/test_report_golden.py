"""`sipp-pomdp report` on fixed run directories gives the same text, byte for byte, as stored.

The runs are hand-made and checked in (tests/data/report_golden/runs: arena runs of two tasks, two
or three seeds per agent, REPLAY columns, provenance and a run with no finished episode yet; Atari
runs of two games); the expected outputs are in tests/data/report_golden/expected/<arena|atari>/.
Each generated Markdown/CSV file, the command's stdout and its stderr are compared whole. The one
thing normalised is the absolute location of the checkout and of the output folder (runs.csv's
run_dir, the "wrote PATH" lines, the "skipping PATH" note): replaced by ``<runs>`` and ``<out>``.
Plots are compared by name only (which files were written), not by their bytes.

After an intended change of the report's text: ``python tests/test_report_golden.py --update``,
and read the diff of expected/ before committing it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parent / "data" / "report_golden"
RUNS = DATA / "runs"
EXPECTED = DATA / "expected"
# (name, arguments after the run folder)
CASES = {
    "arena": ["--grid-points", "50"],
    "atari": ["--atari", "--smooth", "3", "--final-fraction", "0.25"],
}
PLOTS = (".png", ".svg")


def _report(case: str, out: Path, capsys) -> dict[str, str]:
    """Run the report command of ``case`` into ``out`` -> {file name: normalised text}."""
    from sipp_pomdp.cli import report as report_cli

    parser = argparse.ArgumentParser(prog="sipp-pomdp report")
    report_cli.add_arguments(parser)
    capsys.readouterr()
    rc = report_cli.run(parser.parse_args([str(RUNS / case), "--out", str(out), *CASES[case]]))
    captured = capsys.readouterr()
    assert rc == 0, captured.err

    def normalise(text: str) -> str:
        return text.replace(str(RUNS.resolve()), "<runs>").replace(str(out), "<out>")

    texts = {p.name: normalise(p.read_text()) for p in sorted(out.iterdir()) if p.suffix not in PLOTS}
    texts["stdout.txt"] = normalise(captured.out)
    texts["stderr.txt"] = normalise(captured.err)
    texts["plots.txt"] = "".join(f"{p.name}\n" for p in sorted(out.iterdir()) if p.suffix in PLOTS)
    return texts


@pytest.mark.parametrize("case", sorted(CASES))
def test_report_text_is_the_stored_one(case, tmp_path, capsys):
    texts = _report(case, tmp_path / "report", capsys)
    expected = {p.name: p.read_text() for p in sorted((EXPECTED / case).iterdir())}
    assert sorted(texts) == sorted(expected)
    for name, text in texts.items():
        assert text == expected[name], f"{case}/{name} differs from {EXPECTED / case / name}"


class _Capture:
    """capsys for --update, outside pytest."""

    def readouterr(self):
        import io
        from types import SimpleNamespace

        out, err = sys.stdout.getvalue(), sys.stderr.getvalue()
        sys.stdout, sys.stderr = io.StringIO(), io.StringIO()
        return SimpleNamespace(out=out, err=err)


def _update() -> None:
    import io
    import shutil
    import tempfile

    real = sys.stdout, sys.stderr
    for case in CASES:
        with tempfile.TemporaryDirectory() as tmp:
            sys.stdout, sys.stderr = io.StringIO(), io.StringIO()
            try:
                texts = _report(case, Path(tmp) / "report", _Capture())
            finally:
                sys.stdout, sys.stderr = real
        shutil.rmtree(EXPECTED / case, ignore_errors=True)
        (EXPECTED / case).mkdir(parents=True)
        for name, text in texts.items():
            (EXPECTED / case / name).write_text(text)
        print(f"wrote {EXPECTED / case}: {', '.join(sorted(texts))}")


if __name__ == "__main__":
    if sys.argv[1:] != ["--update"]:
        sys.exit("usage: python tests/test_report_golden.py --update")
    _update()
