"""Videos: frame composition keeps the agent's pixels honest, and the MP4 decodes as written."""

import imageio.v2 as imageio
import imageio.v3 as iio
import numpy as np
import pytest

from sipp_pomdp.run import record as video


def decode(path):
    """(frames, fps, codec, pixel format) as a player sees them."""
    meta = iio.immeta(path, plugin="FFMPEG")
    with imageio.get_reader(path, format="FFMPEG") as reader:
        frames = np.stack([f for f in reader.iter_data()])
    return frames, meta["fps"], meta["codec"], meta["pix_fmt"]


class FrameList:
    """A writer that keeps frames instead of encoding them."""

    def __init__(self):
        self.frames, self.kept = 0, []

    def append(self, frame):
        self.kept.append(frame)
        self.frames += 1


def test_first_person_frame_is_upscaled_nearest_neighbour_beside_the_overhead():
    rng = np.random.default_rng(0)
    first_person = rng.integers(0, 256, (84, 84, 3), dtype=np.uint8)
    overhead = np.full((336, 336, 3), 90, dtype=np.uint8)
    frame = video.compose_arena_frame(first_person, overhead, "episode 1/1", scale=4,
                                      trail=[(10, 10), (50, 60)], goal=(200, 250))
    assert frame.dtype == np.uint8 and frame.shape[0] % 2 == 0 and frame.shape[1] % 2 == 0
    assert frame.shape[1] == 336 + 336
    # Every 4x4 block on the left is exactly one pixel the agent saw.
    np.testing.assert_array_equal(frame[:336, :336], np.repeat(np.repeat(first_person, 4, 0), 4, 1))
    right = frame[:336, 336:]
    ring = right[250, 200 + 8]  # the goal: a ring of radius 8 around its pixel, hollow inside
    assert ring[0] > 200 and ring[1] > 180 and ring[2] < 60, ring
    assert (right[250, 200] == 90).all()
    np.testing.assert_array_equal(right[60, 50], video.AGENT_COLOR)  # current position: a filled dot
    assert (right[300, 300] == 90).all()  # the rest of the overhead view is untouched
    bar = frame[336:]
    assert bar.shape[0] >= 16
    np.testing.assert_array_equal(bar[0, -1], video.BAR_COLOR)
    assert bar.max() > 200  # the text is drawn


def test_odd_sizes_are_padded_to_even_for_yuv420p():
    screen = np.zeros((105, 81, 3), dtype=np.uint8)
    frame = video.compose_atari_frame(screen, "score 0", scale=1)
    assert frame.shape[0] % 2 == 0 and frame.shape[1] == 82
    np.testing.assert_array_equal(frame[:105, :81], screen)


def test_mp4_decodes_with_the_frames_size_and_fps_written(tmp_path):
    path = tmp_path / "clip.mp4"
    frames = [np.full((84, 100, 3), 20 * i, dtype=np.uint8) for i in range(9)]
    with video.Mp4Writer(path, fps=12) as writer:
        for f in frames:
            writer.append(f)
    decoded, fps, codec, pix_fmt = decode(path)
    assert decoded.shape == (9, 84, 100, 3)  # 84 is not a multiple of 16: not resized
    assert fps == pytest.approx(12)
    assert codec == "h264" and pix_fmt.startswith("yuv420p")
    np.testing.assert_allclose(decoded.mean(axis=(1, 2, 3)), [20 * i for i in range(9)], atol=2)
    assert [p.name for p in tmp_path.iterdir()] == ["clip.mp4"]  # no temporary file left
    assert path.stat().st_mode & 0o600 == 0o600 and path.stat().st_mode & 0o044 == 0o044 & ~_umask()


def _umask() -> int:
    import os

    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_a_failed_recording_leaves_no_file(tmp_path):
    path = tmp_path / "clip.mp4"
    with pytest.raises(ValueError, match="frame size changed"):
        with video.Mp4Writer(path, fps=10) as writer:
            writer.append(np.zeros((20, 20, 3), np.uint8))
            writer.append(np.zeros((22, 20, 3), np.uint8))
    assert list(tmp_path.iterdir()) == []


def test_training_videos_are_due_every_n_live_steps(tmp_path):
    config = {"env": {"kind": "arena", "name": "goal", "max_steps": 10}}
    videos = video.TrainingVideos(tmp_path, config, every=1000)
    assert not videos.due(999) and videos.due(1000)
    videos.next_step = (2500 // 1000 + 1) * 1000  # what maybe_record sets after a video at 2500
    assert videos.next_step == 3000 and not videos.due(2999)
    assert videos.spec == video.EnvSpec("arena", "goal", (("max_steps", 10),))


def record_cli(argv):
    """`sipp-pomdp record ...` through the command's own parser (as the CLI runs it)."""
    import argparse

    from sipp_pomdp.cli import record as record_cli

    parser = argparse.ArgumentParser(prog="sipp-pomdp record")
    record_cli.add_arguments(parser)
    return record_cli.run(parser.parse_args(argv))


def test_record_random_atari_episodes(tmp_path, capsys):
    out = tmp_path / "gravitar.mp4"
    assert record_cli(["random", "--atari", "Gravitar", "--seeds", "3", "4", "--max-steps", "15",
                       "--fps", "20", "--scale", "2", "--hold", "0.1", "--out", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    frames, fps, codec, _ = decode(out)
    # Two episodes of 15 steps: the reset frame, 15 step frames and 2 held frames (0.1 s at 20 fps) each.
    assert frames.shape == (2 * (1 + 15 + 2), 210 * 2 + video.bar_height(160 * 2), 160 * 2, 3)
    assert fps == pytest.approx(20) and codec == "h264"
    assert frames[:, :420].max() > 100  # the game screen, not a black frame


def test_record_rejects_bad_input(tmp_path, capsys):
    assert record_cli(["no/such/run", "--task", "goal"]) == 2
    assert "no such run directory or checkpoint" in capsys.readouterr().err
    assert record_cli(["random"]) == 2
    assert "--task, --arena or --atari" in capsys.readouterr().err
    assert record_cli(["random", "--atari", "Gravitar", "--episodes", "3", "--seeds", "1", "2"]) == 2
    assert "3 but 2 seeds" in capsys.readouterr().err


def test_record_random_arena_episodes(tmp_path, capsys):
    out = tmp_path / "goal.mp4"
    assert record_cli(["random", "--task", "goal", "--seeds", "0", "1", "--max-steps", "6", "--fps", "10",
                       "--scale", "2", "--hold", "0", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert f"wrote {out}" in printed
    frames, fps, codec, pix_fmt = decode(out)
    width = 84 * 2 + 84 * 2  # first-person x2 beside a 168-pixel overhead view
    assert frames.shape == (2 * (1 + 6), 168 + video.bar_height(width), width, 3)
    assert fps == pytest.approx(10) and codec == "h264" and pix_fmt.startswith("yuv420p")
    assert frames[:, :168].std() > 5  # a rendered scene, not a blank frame


def test_episode_frames_show_what_the_agent_saw(tmp_path):
    from sipp_pomdp.envs import make_env

    spec = video.EnvSpec("arena", "goal", (("max_steps", 3),))
    env = video.make_recording_env(spec)
    policy = video.RandomPolicy(9, seed=0)

    writer = FrameList()
    result = video.record_episode(env, policy, seed=5, writer=writer, kind="arena", scale=3)
    env.close()
    assert result.steps == 3 and result.frames == 4 and result.success is False
    # The left panel of each frame is the agent's own 84x84 observation, upscaled x3.
    plain = make_env("goal", max_steps=3)
    obs, _ = plain.reset(seed=5)
    np.testing.assert_array_equal(writer.kept[0][:252, :252], video.upscale_nearest(obs, 3))
    plain.close()


def test_record_a_trained_policy_from_its_run_directory(tmp_path, capsys):
    """`record RUN_DIR` loads the network and plays the env it was trained on (from its config)."""
    import torch
    import yaml

    from sipp_pomdp.agent import checkpoint
    from sipp_pomdp.agent.networks import ActorCritic

    run = tmp_path / "run"
    (run / "videos").mkdir(parents=True)
    config = {"env": {"kind": "arena", "name": "goal", "frame_skip": 2, "max_steps": 5, "reward": "binary",
                      "quality": "fast", "frame_stack": 4},
              "agent": {"name": "ppo"}, "seed": 0, "total_steps": 0, "num_envs": 1}
    (run / "config.yaml").write_text(yaml.safe_dump(config))
    torch.manual_seed(0)
    model = ActorCritic((4, 84, 84, 3), 9)
    checkpoint.save({"format": checkpoint.FORMAT, "kind": "model", "config": config, "obs_shape": [4, 84, 84, 3],
                     "num_actions": 9, "intrinsic_value": False, "live_steps": 0, "model": model.state_dict()},
                    run / "final.pt")
    assert record_cli([str(run), "--seeds", "7", "--hold", "0", "--scale", "1", "--overhead-size", "84"]) == 0
    out = run / "videos" / "goal_seed7.mp4"
    assert f"wrote {out}" in capsys.readouterr().out
    frames, _, _, _ = decode(out)
    assert frames.shape[:3] == (1 + 5, 84 + video.bar_height(168), 168)  # max_steps 5 from the run's config

    assert record_cli([str(run), "--atari", "Gravitar"]) == 2  # an arena policy cannot play Atari
    assert "cannot play" in capsys.readouterr().err


def test_an_episode_depends_only_on_its_seed():
    """Seed 3 recorded alone or after seed 1 is the same episode (random actions are drawn per episode)."""
    spec = video.EnvSpec("atari", "Gravitar", (("max_steps", 12),))
    env = video.make_recording_env(spec)
    alone, pair = FrameList(), FrameList()
    video.record_episode(env, video.RandomPolicy(env.action_space.n), 3, alone, "atari", scale=1)
    policy = video.RandomPolicy(env.action_space.n)
    video.record_episode(env, policy, 1, pair, "atari", scale=1)
    video.record_episode(env, policy, 3, pair, "atari", scale=1)
    env.close()
    assert len(alone.kept) == 13 and len(pair.kept) == 26
    np.testing.assert_array_equal(np.stack(alone.kept), np.stack(pair.kept[13:]))
