"""REPLAY's imitation buffer and playback: ordering, exact frame stacks, checkpoints, size."""

import io

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.imitation import Episode, EpisodeRecorder, ImitationBuffer, Playback, frame_stack
from toy_env import make_stacked


def _episode(ret: float, tag: int = 0, length: int = 3) -> Episode:
    rewards = np.zeros(length, np.float32)
    rewards[-1] = ret
    frames = np.full((length + 1, 2, 2, 3), tag, np.uint8)
    return Episode(frames=frames, actions=np.zeros(length, np.int64), rewards=rewards, terminated=True)


def _tags(buffer):
    return sorted(int(e.frames[0, 0, 0, 0]) for e in buffer.episodes)


def test_buffer_keeps_the_top_returns_above_the_threshold():
    buffer = ImitationBuffer(capacity=3, threshold=0.0)
    assert not buffer.add(_episode(0.0, tag=1))       # not above the threshold
    assert not buffer.add(_episode(-1.0, tag=2))
    for tag, ret in [(3, 5.0), (4, 1.0), (5, 3.0)]:
        assert buffer.add(_episode(ret, tag))
    assert not buffer.add(_episode(0.5, tag=6))       # below the lowest stored (1.0)
    assert buffer.add(_episode(4.0, tag=7))           # evicts the 1.0
    assert sorted(buffer.returns()) == [3.0, 4.0, 5.0]
    assert _tags(buffer) == [3, 5, 7]


def test_buffer_ties_go_to_the_newer_episode_fifo():
    buffer = ImitationBuffer(capacity=2, threshold=0.0)
    for tag in (1, 2):
        buffer.add(_episode(1.0, tag))
    assert buffer.add(_episode(1.0, tag=3))           # a tie admits the newer, evicting the oldest
    assert _tags(buffer) == [2, 3]
    assert buffer.add(_episode(1.0, tag=4))
    assert _tags(buffer) == [3, 4]
    buffer.add(_episode(2.0, tag=5))                  # higher return evicts the oldest of the lowest
    assert _tags(buffer) == [4, 5]
    assert buffer.add(_episode(1.0, tag=6))           # ties with the lowest (1.0): replaces 4
    assert _tags(buffer) == [5, 6]


def test_threshold_is_strict_and_custom():
    buffer = ImitationBuffer(capacity=5, threshold=2.0)
    assert not buffer.add(_episode(2.0))
    assert buffer.add(_episode(2.5))


def _play_live_episode(seed: int, actions: list[int]):
    """Live stacks and the recorder's episode for one toy episode."""
    env = make_stacked(goal=6, max_steps=len(actions))
    obs, _ = env.reset(seed=seed)
    recorder = EpisodeRecorder()
    recorder.start(obs)
    live = [obs]
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        recorder.step(a, reward, obs)
        live.append(obs)
        if terminated or truncated:
            break
    return live, recorder.finish(terminated=terminated)


@pytest.mark.parametrize("actions", [[0, 1, 2, 1, 1, 0, 2], [1, 1]])
def test_rebuilt_stacks_equal_the_live_wrappers_stacks(actions):
    live, episode = _play_live_episode(seed=7, actions=actions)
    assert episode.frames.shape == (len(live),) + live[0].shape[1:]
    for t, stack in enumerate(live):                  # includes the final observation
        assert np.array_equal(episode.stack(t, 4), stack), f"step {t}"
    # and through playback, step by step, with the stored actions and rewards
    playback = Playback(episode, stack_size=4)
    for t in range(len(episode)):
        assert np.array_equal(playback.obs(), live[t])
        assert playback.action() == actions[t]
        reward, ended, truncated, final_obs = playback.step()
        assert ended == (t == len(episode) - 1)
    assert np.array_equal(final_obs, live[-1])
    assert truncated == (not episode.terminated)


def test_frame_stack_pads_with_the_reset_frame():
    frames = np.arange(5)[:, None]
    assert frame_stack(frames, 0, 4)[:, 0].tolist() == [0, 0, 0, 0]
    assert frame_stack(frames, 2, 4)[:, 0].tolist() == [0, 0, 1, 2]
    assert frame_stack(frames, 4, 4)[:, 0].tolist() == [1, 2, 3, 4]


def test_buffer_survives_a_weights_only_checkpoint():
    buffer = ImitationBuffer(capacity=2, threshold=0.0, ties="shortest")
    for tag, ret in [(1, 1.0), (2, 2.0), (3, 1.0)]:
        buffer.add(_episode(ret, tag), live_steps=100 * tag)
    blob = io.BytesIO()
    torch.save(buffer.state_dict(), blob)
    blob.seek(0)
    restored = ImitationBuffer(capacity=1, threshold=9.0)
    restored.load_state_dict(torch.load(blob, weights_only=True))
    assert (restored.capacity, restored.threshold, restored.arrivals, restored.ties) == (2, 0.0, 3, "shortest")
    assert _tags(restored) == _tags(buffer) == [2, 3]
    assert sorted(e.stored_at for e in restored.episodes) == [200, 300]
    # a checkpoint from before ties and stored_at: the rule the run's config gives, ages from 0
    old = buffer.state_dict()
    del old["ties"]
    for e in old["episodes"]:
        del e["stored_at"]
    from_old = ImitationBuffer(capacity=2, threshold=0.0, ties="newest")
    from_old.load_state_dict(old)
    assert from_old.ties == "newest" and [e.stored_at for e in from_old.episodes] == [0, 0]
    # arrival order survives, so ties keep resolving FIFO after a resume
    restored.add(_episode(2.0, tag=4))
    assert _tags(restored) == [2, 4]


def test_ten_paper_episodes_fit_in_about_250_mb():
    buffer = ImitationBuffer(capacity=10, threshold=0.0)
    for _ in range(12):
        frames = np.zeros((1001, 84, 84, 3), np.uint8)  # calloc'd: no memory touched
        rewards = np.zeros(1000, np.float32)
        rewards[-1] = 1.0
        buffer.add(Episode(frames, np.zeros(1000, np.int64), rewards, terminated=True))
    assert len(buffer) == 10
    assert buffer.nbytes < 250e6


def test_ties_newest_keeps_the_last_successes_of_equal_return_whatever_their_lengths():
    """The paper's FIFO (the default): fed 2,000 successes of 200-800 steps, the buffer holds the
    last 10 (the shortest-wins rule kept the 10 shortest ever seen, admitted early)."""
    buffer = ImitationBuffer(capacity=10, threshold=0.0)
    assert buffer.ties == "newest"
    lengths = np.random.default_rng(0).integers(200, 801, size=2000)
    admitted = [buffer.add(_episode(1.0, tag=k % 256, length=int(n)), live_steps=k) for k, n in enumerate(lengths)]
    assert all(admitted)
    assert sorted(e.stored_at for e in buffer.episodes) == list(range(1990, 2000))
    assert sorted(len(e) for e in buffer.episodes) == sorted(lengths[-10:].tolist())
    assert buffer.mean_length() == pytest.approx(float(np.mean(lengths[-10:])))
    assert buffer.mean_age(2000) == pytest.approx(np.mean(np.arange(1, 11)))
    assert not buffer.add(_episode(0.5, length=10))  # a lower return is still refused


def test_ties_shortest_keeps_the_shortest_successes_ablation():
    buffer = ImitationBuffer(capacity=10, threshold=0.0, ties="shortest")
    lengths = np.random.default_rng(0).integers(200, 801, size=2000)
    for k, n in enumerate(lengths):
        buffer.add(_episode(1.0, length=int(n)), live_steps=k)
    assert sorted(len(e) for e in buffer.episodes) == sorted(lengths)[:10]


def test_among_equal_returns_the_shorter_episode_wins_with_ties_shortest():
    """With binary rewards every success ties: a 900-step meander must not push out a 60-step
    success, and a shorter success evicts the longest one."""
    buffer = ImitationBuffer(capacity=2, threshold=0.0, ties="shortest")
    assert buffer.add(_episode(1.0, tag=1, length=60))
    assert buffer.add(_episode(1.0, tag=2, length=100))
    assert not buffer.add(_episode(1.0, tag=3, length=900))  # longer than every stored success
    assert _tags(buffer) == [1, 2]
    assert buffer.add(_episode(1.0, tag=4, length=80))       # evicts the 100-step one, not the oldest
    assert _tags(buffer) == [1, 4]
    assert buffer.add(_episode(2.0, tag=5, length=900))      # the return still ranks first
    assert _tags(buffer) == [1, 5]
    assert buffer.add(_episode(1.0, tag=6, length=60))       # equal return and length: the newer
    assert _tags(buffer) == [5, 6]


def test_a_recorder_reuses_its_frames_without_touching_stored_episodes():
    buffer = ImitationBuffer(capacity=2, threshold=0.0)
    recorder = EpisodeRecorder()
    stored = []
    for episode_number, length in enumerate([300, 5]):  # 300 > the first allocation: it grows
        recorder.start(np.full((4, 2, 2, 3), episode_number * 100, np.uint8))
        for t in range(length):
            recorder.step(0, float(t == length - 1), np.full((4, 2, 2, 3), episode_number * 100 + t % 50 + 1, np.uint8))
        episode = recorder.finish(terminated=True)
        assert buffer.add(episode)
        stored.append(buffer.episodes[-1])
    assert [len(e) for e in stored] == [300, 5] and [len(e.frames) for e in stored] == [301, 6]
    first = stored[0].frames
    assert first[0].max() == 0 and first[1:, 0, 0, 0].tolist() == [t % 50 + 1 for t in range(300)]
    assert stored[1].frames[:, 0, 0, 0].tolist() == [100, 101, 102, 103, 104, 105]
