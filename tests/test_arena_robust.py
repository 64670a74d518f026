"""Hostile and careless arena files (issue 17): one ArenaFileError naming the file and line,
or a warning naming what Animal-AI accepts but is likely a mistake; never a traceback or hang."""

import subprocess
import sys
import warnings

import numpy as np
import pytest
import yaml

from sipp_pomdp.arena import config as arena_config
from sipp_pomdp.arena.config import ArenaFileError, parse_arena_config
from sipp_pomdp.arena.geometry import GEOMS_PER_OBJECT, MAX_GEOMS

BOMB = "".join(f"{a}: &{a} [{', '.join([f'*{p}' if p else '1'] * 9)}]\n"
               for p, a in zip(["", *"abcdefgh"], "abcdefghi"))


def _arena(items: str, extra: str = "") -> str:
    return f"!ArenaConfig\narenas:\n  0: !Arena\n{extra}    items:\n{items}"


def _error(text: str) -> str:
    with pytest.raises(ArenaFileError) as err:
        parse_arena_config(text, "bad.yaml")
    return str(err.value)


def _warnings(text: str) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        parse_arena_config(text, "odd.yaml")
    return [str(w.message) for w in caught]


@pytest.mark.parametrize("where", ["    t: *i\n    items: []\n", "    items: [*i]\n",
                                   "    items:\n    - !Item {name: *i}\n"], ids=["t", "items", "name"])
def test_alias_bomb_is_named_by_type_not_printed(where):
    message = _error(BOMB + "arenas:\n  0: !Arena\n" + where)
    assert message.startswith("bad.yaml:") and "a list" in message and len(message) < 300


def test_long_values_are_cut_in_messages():
    message = _error(_arena("    - !Item {name: " + "G" * 100_000 + "}\n"))
    assert "100002 characters" in message and len(message) < 2000


@pytest.mark.parametrize("depth", [3000, 100_000])
@pytest.mark.parametrize("open_, close", [("[", "]"), ("{a: ", "}")], ids=["lists", "maps"])
def test_deep_nesting_is_an_error(depth, open_, close):
    assert "bad.yaml:" in _error("arenas: " + open_ * depth + "1" + close * depth)


def test_huge_integer_is_an_error_naming_its_size():
    message = _error(_arena("    - !Item\n      name: GoodGoal\n      positions: [!Vector3 {x: "
                            + "9" * 401 + ", y: 0, z: 1}]\n"))
    assert "bad.yaml:7:" in message and "too large" in message and "401 digits" in message


def test_files_over_the_size_cap_are_refused_before_parsing(tmp_path, monkeypatch):
    monkeypatch.setattr(arena_config, "MAX_FILE_BYTES", 1000)
    path = tmp_path / "big.yaml"
    path.write_text(_arena("    - !Item {name: Wall}\n" * 100))
    with pytest.raises(ArenaFileError, match="file too large: .* the limit is 1,000"):
        arena_config.load_arena_config(path)


def test_unhashable_key_and_bad_date_are_errors():
    assert "a key must be a name or a number" in _error("arenas:\n  ? [1, 2]\n  : 3\n")
    assert "invalid YAML value" in _error("arenas:\n  0: 2020-13-45\n")


def test_libyaml_is_used_with_the_same_line_numbers():
    if yaml.__with_libyaml__:
        assert issubclass(arena_config._ArenaLoader, yaml.CSafeLoader)
    assert _error(_arena("    - !Item\n      name: GoodGoal\n      rotations: [x]\n")).startswith("bad.yaml:7:")


def test_two_agents_are_refused_by_check():
    message = _error(_arena("    - !Item {name: Agent}\n    - !Item {name: Agent}\n"))
    assert message.startswith("bad.yaml:6:") and "2 Agent items" in message


def test_more_geoms_than_mujoco_holds_are_refused():
    walls = ", ".join(["!Vector3 {x: 1, y: 0, z: 1}"] * (MAX_GEOMS + 1))
    assert "MuJoCo geoms; the limit is" in _error(_arena(f"    - !Item\n      name: Wall\n      positions: [{walls}]\n"))
    tunnels = ", ".join(["!Vector3 {x: 1, y: 0, z: 1}"] * (MAX_GEOMS // 16 + 1))
    assert "MuJoCo geoms" in _error(_arena(f"    - !Item\n      name: CylinderTunnel\n      positions: [{tunnels}]\n"))


def test_geoms_per_object_match_what_the_builders_make():
    from sipp_pomdp.arena.catalogue import CATALOGUE
    from sipp_pomdp.arena.objects import Placed
    from sipp_pomdp.arena.world import build_world

    agent = Placed("Agent", (5, 0, 5), 0, (1, 1, 1), (1, 1, 1), -1, 0)
    base = build_world(agent, []).model.ngeom
    for name in CATALOGUE:
        if name != "Agent":
            obj = Placed(name, (20, 0, 20), 0, (2, 2, 2), (1, 1, 1), 0, 0)
            assert build_world(agent, [obj]).model.ngeom - base == GEOMS_PER_OBJECT.get(name, 1), name


def test_the_geom_budget_builds_and_steps():
    from sipp_pomdp.arena.env import ArenaEnv

    walls = ", ".join(f"!Vector3 {{x: {1 + i % 38}, y: 0, z: {1 + i // 38 % 38}}}" for i in range(MAX_GEOMS))
    env = ArenaEnv(parse_arena_config(_arena(f"    - !Item\n      name: Wall\n      rotations: [0]\n"
                                             f"      sizes: [!Vector3 {{x: 0.5, y: 0.5, z: 0.5}}]\n"
                                             f"      positions: [{walls}]\n")))
    env.reset(seed=0)
    env.step(1)
    env.close()


def _pile(name: str, n: int, size: float = 1.0, at: tuple[float, float] = (20, 20)) -> str:
    """``n`` copies of one object placed as written at one spot: Animal-AI places fully specified
    objects where the file says, inside one another if so."""
    position = f"!Vector3 {{x: {at[0]}, y: 0, z: {at[1]}}}"
    return (f"    - !Item\n      name: {name}\n      positions: [{', '.join([position] * n)}]\n"
            f"      rotations: [{', '.join(['0'] * n)}]\n"
            f"      sizes: [{', '.join([f'!Vector3 {{x: {size}, y: {size}, z: {size}}}'] * n)}]\n")


def test_a_hundred_heavy_blocks_at_one_spot_step():
    """Issue 25: check passed them, and their 20,000 contacts exhausted MuJoCo's default constraint
    memory in mj_forward (mj_stackAlloc in PrimalAllocate). The world sizes it from the overlaps."""
    from sipp_pomdp.arena.env import ArenaEnv

    env = ArenaEnv(parse_arena_config(_arena(_pile("HeavyBlock", 100)), "pile.yaml"), size=8)
    try:
        env.reset(seed=0)
        rng = np.random.default_rng(0)
        for _ in range(200):
            *_, terminated, truncated, _ = env.step(int(rng.integers(9)))
            if terminated or truncated:
                env.reset()
        assert env.data.maxuse_con > 19_000  # the pile was there: 4 contacts for each of 4,950 pairs
        assert env.data.maxuse_arena < env.world.model.narena
    finally:
        env.close()


def test_objects_overlapping_beyond_the_memory_bound_are_refused_by_check():
    message = _error(_arena(_pile("HollowBox", 100, size=3)))
    assert message.startswith("bad.yaml:3:") and "arena 0" in message and "overlap" in message
    assert "GiB" in message and "move them apart" in message
    parse_arena_config(_arena(_pile("HollowBox", 100, size=3, at=(-1, -1))), "ok.yaml")  # drawn: never inside another


def test_duplicate_keys_warn():
    text = ("arenas:\n  0: !Arena\n    t: 5\n  0: !Arena\n    items:\n"
            "    - !Item {name: Wall, name: GoodGoal}\n")
    caught = _warnings(text)
    assert any("odd.yaml:4: duplicate key 0" in m for m in caught)
    assert any("odd.yaml:6: duplicate key 'name'" in m for m in caught)


def test_positions_outside_the_arena_or_under_the_floor_warn():
    caught = _warnings(_arena("    - !Item\n      name: GoodGoal\n      positions: [!Vector3 {x: 50, y: 0, z: 3}, "
                              "!Vector3 {x: 5, y: -3, z: 3}, !Vector3 {x: -1, y: -1, z: -1}]\n"))
    assert len(caught) == 2
    assert "position 0: outside the 40x40 arena: x=50" in caught[0]
    assert "position 1" in caught[1] and "under the floor" in caught[1]


def test_exponent_strings_are_read_as_numbers_with_a_warning():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        config = parse_arena_config("arenas:\n  0: !Arena\n    t: 1e3\n", "odd.yaml")
    assert config.arenas[0].time_limit == 1000
    assert "odd.yaml:3:" in str(caught[0].message) and "'1e3' as the number 1000" in str(caught[0].message)
    assert "finite" in _error("arenas:\n  0: !Arena\n    t: 1e400\n")


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "sipp_pomdp", *args], capture_output=True, text=True,
                          timeout=120, cwd=cwd)


def test_check_fails_with_exit_1_and_warns_without_a_traceback(tmp_path):
    bad, odd = tmp_path / "bad.yaml", tmp_path / "odd.yaml"
    bad.write_text(BOMB + "arenas:\n  0: !Arena\n    items: [*i]\n")
    odd.write_text(_arena("    - !Item {name: GoodGoal, positions: [!Vector3 {x: 50, y: 0, z: 3}]}\n"))
    result = _cli("arena", "check", str(bad), str(odd))
    assert result.returncode == 1 and "Traceback" not in result.stderr + result.stdout
    assert f"FAIL {bad}:9: arena 0, item 0" in result.stdout and "ok (1 warning)" in result.stdout
    assert "outside the 40x40 arena" in result.stderr


def test_arena_run_takes_task_names_as_show_does():
    result = _cli("arena", "run", "goal", "--steps", "2")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "1 passed, 0 failed" in result.stdout
