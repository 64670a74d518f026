"""The arena file loader: Animal-AI files load; malformed ones say where and what."""

import warnings

import pytest

from sipp_pomdp.arena.config import ArenaFileError, load_arena_config, parse_arena_config

GOOD = """!ArenaConfig
arenas:
  0: !Arena
    t: 250
    pass_mark: 1
    blackouts: [25, 30]
    items:
    - !Item
      name: Cardbox1
      positions: [!Vector3 {x: 10, y: 0, z: 10}, !Vector3 {x: -1, y: 0, z: 30}]
      sizes: [!Vector3 {x: 1, y: 2, z: 3}]
  1: !Arena
    timeLimit: 100
    passMark: 0.5
    items:
    - !Item
      name: GoodGoal
"""


def test_every_shared_animalai_file_loads(animalai_configs):
    files = sorted(animalai_configs.glob("*.yaml"))
    assert len(files) >= 10
    for f in files:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            config = load_arena_config(f, lenient=True)
        assert config.arenas and all(a.items for a in config.arenas), f


def test_old_and_new_names_and_fields():
    config = parse_arena_config(GOOD, "good.yaml")
    a0, a1 = config.arenas
    assert (a0.time_limit, a0.pass_mark, a0.blackouts) == (250, 1.0, (25, 30))
    assert (a1.time_limit, a1.pass_mark) == (100, 0.5)
    box = a0.items[0]
    assert box.name == "LightBlock" and box.source_name == "Cardbox1"
    assert box.copies == 2  # the longest of positions / rotations / sizes
    assert box.positions[1].x == -1  # random, drawn at placement


@pytest.mark.parametrize(
    "text, expected",
    [
        # a tag outside the schema cannot construct anything
        (GOOD.replace("!Vector3 {x: 10", "!!python/object:os.system {x: 10"), ["bad.yaml:10:", "invalid YAML"]),
        (GOOD.replace("!Vector3 {x: 10", "!Vektor3 {x: 10"), ["bad.yaml:10:", "!Vektor3", "known tags"]),
        (GOOD.replace("      name: Cardbox1\n", ""), ["bad.yaml:8:", "arena 0, item 0", "missing 'name'"]),
        (GOOD.replace("{x: 1, y: 2", "{x: wide, y: 2"), ["bad.yaml:11:", "arena 0", "item 0 (Cardbox1)",
                                                          "field 'sizes'", "expected a number", "'wide'"]),
        (GOOD.replace("name: GoodGoal", "name: GoldenGoal"), ["bad.yaml:17:", "arena 1", "field 'name'",
                                                             "unknown object type 'GoldenGoal'", "GoodGoal, "]),
        (GOOD.replace("t: 250", "t: soon"), ["bad.yaml:4:", "arena 0", "field 't'", "expected a number"]),
        (GOOD.replace("  1: !Arena", "  one: !Arena"), ["bad.yaml:12:", "arena number"]),
        ("arenas: [1, 2", ["bad.yaml:", "invalid YAML"]),
    ],
    ids=["python-tag", "unknown-tag", "missing-name", "string-for-number", "unknown-object", "bad-time-limit",
         "bad-arena-key", "broken-yaml"],
)
def test_malformed_files_name_file_line_and_field(text, expected):
    with pytest.raises(ArenaFileError) as err:
        parse_arena_config(text, "bad.yaml")
    for fragment in expected:
        assert fragment in str(err.value), (fragment, str(err.value))


def test_lenient_skips_unknown_types_with_a_warning():
    text = GOOD.replace("name: GoodGoal", "name: SignBoard")
    with pytest.warns(UserWarning, match="SignBoard"):
        config = parse_arena_config(text, "x.yaml", lenient=True)
    assert config.arenas[1].items == ()


def test_missing_file_is_a_clear_error(tmp_path):
    with pytest.raises(ArenaFileError, match="no such arena file"):
        load_arena_config(tmp_path / "nope.yaml")


def test_arena_objects_reference_file(animalai_configs):
    """Every catalogue type in Animal-AI's reference file loads; the rest are named clearly."""
    path = animalai_configs / "arena-objects.yaml"
    with pytest.raises(ArenaFileError, match=r"arena-objects.yaml:\d+: arena 0, item \d+ \(SignBoard\)"):
        load_arena_config(path)
    with pytest.warns(UserWarning) as caught:
        config = load_arena_config(path, lenient=True)
    skipped = {str(w.message).split("'")[1] for w in caught}
    assert {"SignBoard", "SpawnerButton", "DecoyGoal", "DataZone"} <= skipped
    loaded = {i.name for i in config.arenas[0].items}
    assert {"Agent", "Wall", "WallTransparent", "Ramp", "CylinderTunnel", "CylinderTunnelTransparent",
            "LightBlock", "HeavyBlock", "UBlock", "LBlock", "JBlock", "HollowBox", "GoodGoal",
            "GoodGoalBounce", "GoodGoalMulti", "GoodGoalMultiBounce", "BadGoal", "BadGoalBounce",
            "DeathZone", "HotZone"} == loaded
