"""Property-based fuzzing of the arena loader (issue 17): any document either loads or raises
ArenaFileError, within a time and a memory bound. Example counts and deadlines are set
explicitly so that CI spends a few seconds here, not minutes."""

import time
import tracemalloc
import warnings

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sipp_pomdp.arena.config import ArenaConfig, ArenaFileError, parse_arena_config

MEMORY_BOUND = 64 * 2**20  # bytes any one document may make the loader allocate
FUZZ = settings(max_examples=300, deadline=2000, suppress_health_check=[HealthCheck.too_slow],
                derandomize=True)  # the same cases in every CI run: a failure is never a fluke

NAMES = ["GoodGoal", "Wall", "Agent", "BadGoal", "CylinderTunnel", "Cardbox1", "GoldenGoal", "HollowBox",
         "DeathZone", "LightBlock"]
TAGS = ["!Vector3", "!RGB", "!Item", "!Arena", "!ArenaConfig", "!Bogus", "!!python/object:os.system",
        "!!binary", "!!timestamp", "!!float", "!!int", "!!str", "!!set", "!!omap"]
FIELDS = ["name", "positions", "rotations", "sizes", "colors", "t", "timeLimit", "pass_mark", "passMark",
          "blackouts", "items", "x", "y", "z", "r", "g", "b", "randomizeArenas", "arenas", "0", "1", "-1"]

scalars = st.one_of(
    st.integers(-10**3, 10**3).map(str),
    st.integers(1, 1200).map(lambda n: "9" * n),          # integers past float's range
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.sampled_from(["1e3", "1e300", "1e400", "-1e-5", ".inf", "-.inf", ".nan", "~", "null", "true", "no",
                     "0x1F", "0o17", "1_000", "2020-13-45", "2001-12-14", "12:30:45", "''", '""', "-", "?", "*missing"]),
    st.sampled_from(NAMES),
    st.text(st.characters(exclude_categories=["Cc", "Cs"]), max_size=20).map(
        lambda s: '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'),
)
broken = st.text(alphabet="abcxyz019 -:[]{},&*!|>#%@`'\"\n\t", max_size=12)  # mostly not YAML


def _values(children, aliases=True):
    keyed = st.tuples(st.sampled_from(FIELDS), children).map(lambda kv: f"{kv[0]}: {kv[1]}")
    return st.one_of(
        st.lists(children, max_size=4).map(lambda xs: "[" + ", ".join(xs) + "]"),
        st.lists(keyed, max_size=4).map(lambda xs: "{" + ", ".join(xs) + "}"),
        st.tuples(st.sampled_from(TAGS), st.lists(keyed, max_size=3)).map(
            lambda t: f"{t[0]} {{" + ", ".join(t[1]) + "}"),
        st.sampled_from(["*bomb", "*v"] if aliases else ["[]"]),
    )


anchored = st.recursive(scalars, lambda c: _values(c, aliases=False), max_leaves=10)
values = st.one_of(st.recursive(scalars, _values, max_leaves=20), broken)
# well-formed values a file could hold, so that most documents get past the YAML parser
sane = st.one_of(
    st.integers(-5, 45).map(str), st.floats(-5, 45, allow_nan=False).map(repr), st.sampled_from(["-1", "1e3"]))
vector = st.tuples(st.sampled_from(["!Vector3", "!RGB", ""]), sane, sane, sane).map(
    lambda t: f"{t[0]} {{x: {t[1]}, y: {t[2]}, z: {t[3]}}}" if t[0] != "!RGB" else f"!RGB {{r: {t[1]}, g: {t[2]}, b: {t[3]}}}")
vectors = st.lists(st.one_of(vector, sane), max_size=4).map(lambda xs: "[" + ", ".join(xs) + "]")
field_values = st.one_of(vectors, vectors, vectors, sane, values)
BOMB = ("b0: &b0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"
        + "".join(f"b{i}: &b{i} [{', '.join([f'*b{i - 1}'] * 9)}]\n" for i in range(1, 9))
        + "b9: &bomb [" + ", ".join(["*b8"] * 9) + "]\n")


@st.composite
def documents(draw) -> str:
    """An arena file shaped like a real one, with any value anywhere, and anchors to alias."""
    lines = ["!ArenaConfig\n" if draw(st.booleans()) else "", BOMB,
             f"v: &v {draw(anchored)}\n", "arenas:\n"]
    for a in range(draw(st.sampled_from([0, 1, 1, 2, 3]))):
        lines.append(f"  {draw(st.sampled_from([str(a), str(a), '0', 'x', '-1', '[1]', '9' * 30]))}: !Arena\n")
        for key in draw(st.lists(st.sampled_from(["t", "pass_mark", "blackouts", "timeLimit"]), max_size=2)):
            lines.append(f"    {key}: {draw(st.one_of(sane, field_values))}\n")
        lines.append("    items:\n")
        for _ in range(draw(st.integers(0, 4))):
            lines.append(f"    - !Item\n      name: {draw(st.one_of(st.sampled_from(NAMES), st.sampled_from(NAMES), values))}\n")
            for key in draw(st.lists(st.sampled_from(["positions", "rotations", "sizes", "colors", "name"]),
                                     max_size=3)):
                lines.append(f"      {key}: {draw(field_values)}\n")
    text = "".join(lines)
    # a few documents are also cut or spliced at a random point, as a careless edit would
    cut = draw(st.one_of(st.none(), st.none(), st.none(), st.integers(0, max(len(text) - 1, 0))))
    return text if cut is None else text[:cut] + draw(st.sampled_from(["", "\n", "  ", ":", "- ", "&", "*"]))


nested = st.tuples(st.integers(1, 20_000), st.sampled_from([("[", "]"), ("{a: ", "}"), ("- ", "")])).map(
    lambda t: "arenas:\n  0: " + t[1][0] * t[0] + "1" + t[1][1] * t[0] + "\n")

def _loads_or_refuses(text: str) -> ArenaConfig | None:
    """The document's config, or None where it raised ArenaFileError (checked)."""
    config = None
    started = time.perf_counter()
    tracemalloc.start()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                config = parse_arena_config(text, "fuzz.yaml")
                assert isinstance(config, ArenaConfig)
            except ArenaFileError as exc:
                message = str(exc)
                assert message.startswith("fuzz.yaml:") and len(message) < 2000, message[:500]
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < MEMORY_BOUND, f"{peak / 2**20:.0f} MiB"
    assert time.perf_counter() - started < FUZZ.deadline.total_seconds()  # the deadline, for the loader alone
    return config


@settings(FUZZ, deadline=None)  # the loader keeps FUZZ's deadline (above); building and stepping takes longer
@given(documents())
def test_any_arena_document_loads_and_steps_or_raises_arena_file_error(text):
    config = _loads_or_refuses(text)
    if config is not None:  # what check accepts builds and steps (issue 25; _builds_and_steps, below)
        _builds_and_steps(config)


@settings(max_examples=40, deadline=2000, derandomize=True)
@given(nested)
def test_any_nesting_loads_or_raises_arena_file_error(text):
    _loads_or_refuses(text)


@settings(max_examples=200, deadline=2000, derandomize=True)
@given(st.text(max_size=300))
def test_any_text_loads_or_raises_arena_file_error(text):
    _loads_or_refuses(text)


# --------------------------------------------------------------------------- the env's arguments

import numpy as np  # noqa: E402
import pytest  # noqa: E402

actions = st.one_of(
    st.integers(-2**70, 2**70), st.integers(0, 8), st.floats(allow_nan=True), st.booleans(), st.none(),
    st.text(max_size=3), st.lists(st.integers(0, 8), max_size=3), st.complex_numbers(),
    st.sampled_from([np.int64(3), np.uint8(8), np.int32(-1), np.float32(2.0), np.bool_(True), np.array(4),
                     np.array(4.0), np.array([1, 2]), np.array([[3]]), np.array("3"), 3.0, "3", b"3"]),
)
seeds = st.one_of(st.integers(-2**70, 2**70), st.none(), st.floats(), st.booleans(), st.text(max_size=3),
                  st.sampled_from([np.int64(5), np.uint32(7), np.float64(1.0), [1, 2]]))


@pytest.fixture(scope="module")
def goal_env():
    from sipp_pomdp.arena.env import ArenaEnv

    env = ArenaEnv("goal")
    env.reset(seed=0)
    yield env
    env.close()


def _is_valid_action(a) -> bool:
    if isinstance(a, np.ndarray):
        return a.shape == () and a.dtype.kind in "iu" and 0 <= a[()] < 9
    return isinstance(a, (int, np.integer)) and not isinstance(a, (bool, np.bool_)) and 0 <= a < 9


@settings(max_examples=200, deadline=2000, derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(action=actions)
def test_any_action_steps_or_is_refused_naming_the_action(goal_env, action):
    try:
        obs, *_, terminated, truncated, _ = goal_env.step(action)
    except (ValueError, TypeError) as exc:
        assert not _is_valid_action(action)
        assert "action" in str(exc) and len(str(exc)) < 200
        return
    assert _is_valid_action(action) and obs.shape == (84, 84, 3)
    if terminated or truncated:
        goal_env.reset()


@settings(max_examples=100, deadline=2000, derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=seeds)
def test_any_seed_resets_or_is_refused_naming_the_seed(goal_env, seed):
    valid = seed is None or (isinstance(seed, (int, np.integer)) and not isinstance(seed, bool) and seed >= 0)
    try:
        obs, _ = goal_env.reset(seed=seed)
    except (ValueError, TypeError) as exc:
        assert not valid and "seed" in str(exc)
        return
    assert valid and obs.shape == (84, 84, 3)


# --------------------------------------------------------------------------- what check accepts, steps

from sipp_pomdp.arena.catalogue import CATALOGUE  # noqa: E402
from sipp_pomdp.arena.config import load_arena_config  # noqa: E402
from sipp_pomdp.arena.files import arena_files  # noqa: E402
from sipp_pomdp.data import data_dir  # noqa: E402


def _builds_and_steps(config: ArenaConfig, steps: int = 200) -> None:
    """Every arena of ``config`` builds and takes ``steps`` random steps (issue 25: an arena that
    check passes must not crash reset or step, as 100 HeavyBlocks at one spot once did)."""
    from sipp_pomdp.arena.env import ArenaEnv

    env = ArenaEnv(config, size=8)
    blank = np.zeros(env.observation_space.shape, np.uint8)
    env._observe = lambda: blank  # the physics is what is tested here; rendering costs 2/3 of a step
    rng = np.random.default_rng(0)
    try:
        for index in range(len(config.arenas)):
            env.reset(seed=index, options={"arena_index": index})
            for _ in range(steps):
                *_, terminated, truncated, _ = env.step(int(rng.integers(9)))
                if terminated or truncated:
                    env.reset(options={"arena_index": index})
    finally:
        env.close()


SHIPPED = arena_files([data_dir("arenas")])  # the tasks and examples/


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_every_shipped_arena_builds_and_steps(path):
    _builds_and_steps(load_arena_config(path))


SOLID = sorted(name for name, row in CATALOGUE.items() if not row.is_zone and name != "Agent")


@st.composite
def piles(draw) -> str:
    """Objects of every solid type placed as written at one or two spots, inside one another."""
    spots = draw(st.lists(st.tuples(st.integers(3, 37), st.integers(3, 37)), min_size=1, max_size=2))
    lines = ["!ArenaConfig\narenas:\n  0: !Arena\n    items:\n",
             "    - !Item\n      name: Agent\n      positions: [!Vector3 {x: %d, y: 0, z: %d}]\n"
             "      rotations: [0]\n" % spots[0]]
    for _ in range(draw(st.integers(2, 5))):
        x, z = draw(st.sampled_from(spots))
        size = draw(st.sampled_from(["", "\n      sizes: [!Vector3 {x: -1, y: -1, z: -1}]",
                                     "\n      sizes: [!Vector3 {x: 2, y: 1, z: 3}]"]))
        lines.append(f"    - !Item\n      name: {draw(st.sampled_from(SOLID))}\n"
                     f"      positions: [!Vector3 {{x: {x}, y: {draw(st.sampled_from([0, 0, 1]))}, z: {z}}}]\n"
                     f"      rotations: [{draw(st.sampled_from([0, 45, 90]))}]{size}\n")
    return "".join(lines)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(piles())
def test_piles_of_objects_placed_inside_one_another_build_and_step(text):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        config = parse_arena_config(text, "pile.yaml")  # a few objects: far below check's memory bound
    _builds_and_steps(config, steps=20)  # the first steps hold the most contacts
