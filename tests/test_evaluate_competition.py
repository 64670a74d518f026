"""`evaluate --arena DIR`: every arena of every file scored against its pass mark."""

import json

from sipp_pomdp.cli import main

ARENA = """!ArenaConfig
arenas:
  0: !Arena
    t: 15
    pass_mark: {mark}
    items:
    - !Item
      name: Agent
      positions: [!Vector3 {{x: 20, y: 0, z: 5}}]
      rotations: [0]
    - !Item
      name: GoodGoal
      positions: [!Vector3 {{x: 20, y: 0, z: 35}}]
"""


def test_pass_rate_over_a_folder_of_arena_files(tmp_path, capsys):
    folder = tmp_path / "tests"
    folder.mkdir()
    # 15 steps cannot reach a goal 30 units away: the score is -1 (time out), so a
    # pass mark of -2 always passes and one of 0.5 never does.
    (folder / "a_pass.yaml").write_text(ARENA.format(mark=-2))
    (folder / "b_fail.yaml").write_text(ARENA.format(mark=0.5))
    out = tmp_path / "result.json"
    assert main(["evaluate", "random", "--arena", str(folder), "--output", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "pass rate: 1/2 = 0.500 over 2 arenas in 2 files" in printed
    result = json.loads(out.read_text())
    assert [(r["arena"], r["passed"]) for r in result["arenas"]] == [(0, 1), (0, 0)]
    assert all(abs(r["mean_score"] + 1.0) < 1e-9 for r in result["arenas"])


def test_a_broken_file_is_reported_and_fails_the_run(tmp_path, capsys):
    (tmp_path / "ok.yaml").write_text(ARENA.format(mark=-2))
    (tmp_path / "bad.yaml").write_text(ARENA.format(mark=-2).replace("GoodGoal", "GoldenGoal"))
    assert main(["evaluate", "random", "--arena", str(tmp_path)]) == 1
    printed = capsys.readouterr().out
    assert "bad.yaml" in printed and "unknown object type 'GoldenGoal'" in printed
    assert "1 files failed to load" in printed
