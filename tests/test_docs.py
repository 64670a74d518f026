"""The docs stay true to the CLI and to the tree: every `sipp-pomdp ...` command that README.md
and docs/*.md show (in code blocks and inline code), and that the shipped grid and agent files
show in their comments, parses with the CLI's own argparse parser,
flags spelled in full, without running anything; every docs/*.md page is linked from the README;
every relative link and image in them points to a file that exists; and the README's test
command is the one CI runs."""

from __future__ import annotations

import argparse
import contextlib
import io
import re
import shlex
from pathlib import Path

import pytest

from sipp_pomdp.cli import COMMANDS, build_parser

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
PAGES = sorted((REPO / "docs").glob("*.md"))
DOCS = [README, *PAGES]

# fenced blocks whose commands are checked (a ```python or an output block is not a command line)
SHELL_FENCES = {"", "bash", "sh", "shell", "console"}
SEPARATORS = {"&&", "||", ";", "|", "&"}
REDIRECTS = {">", ">>", "<", "2>", "2>>", "&>"}
FENCE = re.compile(r"^\s*```(\w*)")
INLINE = re.compile(r"(`+)(.+?)\1", re.S)
LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")


def _is_program(tokens: list[str], i: int) -> int:
    """How many tokens the program takes at tokens[i] (0 if it is not the CLI): `sipp-pomdp` by any
    path (`.venv/bin/sipp-pomdp`), or `python -m sipp_pomdp` by any python."""
    token = tokens[i]
    if token.rsplit("/", 1)[-1] == "sipp-pomdp":
        return 1
    if re.fullmatch(r"(.*/)?python[0-9.]*", token) and tokens[i + 1:i + 3] == ["-m", "sipp_pomdp"]:
        return 3
    return 0


def cli_invocations(command_line: str) -> list[list[str]]:
    """The argument lists of the CLI's invocations in one shell command line: comments dropped,
    `&&`/`;`/`|` split, whatever comes before the program (`MUJOCO_GL=egl`, `taskset -c 0`,
    `nice`) and redirections ignored. A bare program name with no arguments is not a command."""
    lexer = shlex.shlex(command_line, posix=True)
    lexer.whitespace_split = True
    lexer.commenters = "#"
    tokens = list(lexer)
    segments, current = [], []
    for token in tokens:
        if token in SEPARATORS:
            segments.append(current)
            current = []
        else:
            current.append(token)
    segments.append(current)
    found = []
    for segment in segments:
        kept, skip = [], False
        for token in segment:
            if skip:
                skip = False
            elif token in REDIRECTS:
                skip = True
            elif not re.fullmatch(r"[0-9]?>&[0-9]", token):
                kept.append(token)
        for i in range(len(kept)):
            n = _is_program(kept, i)
            if n:
                if kept[i + n:]:
                    found.append(kept[i + n:])
                break
    return found


def shown_commands(text: str) -> list[tuple[int, str]]:
    """(line number, command line) for every shell command shown in a Markdown text: each line of
    a shell code block (continuation lines ending in `\\` joined), and each inline code span that
    names the CLI (a span may run over a line break, which is a space), or that starts with one of
    its commands and has a flag (`evaluate RUN --episodes 50`). Lines and spans that do not name
    the CLI are left out."""
    lines = text.split("\n")
    shown: list[tuple[int, str]] = []
    prose: list[tuple[int, str]] = []  # (line number, line) outside code blocks
    fence, pending, pending_line = None, "", 0
    for number, line in enumerate(lines, start=1):
        opened = FENCE.match(line)
        if fence is None:
            if opened:
                fence = opened.group(1).lower()
            else:
                prose.append((number, line))
            continue
        if re.match(r"^\s*```\s*$", line):
            if pending:
                shown.append((pending_line, pending))
            fence, pending = None, ""
            continue
        if fence not in SHELL_FENCES:
            continue
        if not pending:
            pending_line = number
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
        else:
            shown.append((pending_line, pending + line))
            pending = ""
    # inline code: spans over the prose, which may run across line breaks within a paragraph
    joined = "\n".join(line for _, line in prose)
    starts, offset = [], 0
    for number, line in prose:
        starts.append((offset, number))
        offset += len(line) + 1
    for match in INLINE.finditer(joined):
        line_number = max(n for o, n in starts if o <= match.start())
        span = match.group(2).replace("\n", " ")
        words = span.split()
        if len(words) > 1 and words[0] in COMMANDS and any(w.startswith("-") for w in words):
            span = "sipp-pomdp " + span  # `evaluate RUN --episodes 50`: a command shown without the program
        shown.append((line_number, span))
    return [(n, c) for n, c in shown if "sipp-pomdp" in c or "-m sipp_pomdp" in c]


def _strict(parser: argparse.ArgumentParser) -> None:
    """No abbreviated flags anywhere in the tree of parsers: a doc spells each flag in full."""
    parser.allow_abbrev = False
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                _strict(sub)


_PARSER = None


def parser() -> argparse.ArgumentParser:
    global _PARSER
    if _PARSER is None:
        _PARSER = build_parser()
        _strict(_PARSER)
    return _PARSER


def check_command(where: str, command_line: str) -> int:
    """Parse each CLI invocation in the command line with the CLI's parser (no command runs);
    an AssertionError names where it is shown, the command and argparse's message. Returns how
    many invocations were checked."""
    try:
        invocations = cli_invocations(command_line)
    except ValueError as exc:  # shlex: an unclosed quote
        raise AssertionError(f"{where}: `{command_line.strip()}` does not parse: {exc}") from None
    for args in invocations:
        err = io.StringIO()
        try:
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
                parser().parse_args(args)
        except SystemExit as exc:
            if exc.code not in (0, None):  # --help exits 0
                message = err.getvalue().strip().splitlines()
                raise AssertionError(f"{where}: `{command_line.strip()}` does not parse: "
                                     f"{message[-1] if message else exc}") from None
    return len(invocations)


def _all_shown():
    for path in DOCS:
        for number, command_line in shown_commands(path.read_text()):
            yield f"{path.relative_to(REPO)}:{number}", command_line


def check_all(shown) -> int:
    """check_command over (where, command line) pairs, failing once with every bad one named;
    returns how many invocations were checked."""
    failures, checked = [], 0
    for where, command_line in shown:
        try:
            checked += check_command(where, command_line)
        except AssertionError as exc:
            failures.append(str(exc))
    assert not failures, "\n".join(failures)
    return checked


def test_every_command_the_docs_show_parses():
    checked = check_all(_all_shown())
    # the finder found the docs' commands (dozens); none found would pass vacuously
    assert checked >= 40, checked


def commented_commands(text: str) -> list[tuple[int, str]]:
    """(line number, command line) for each command a YAML file shows in its comments: the text
    after a `#` that starts with the program (`#   sipp-pomdp sweep paper_mujoco   # -> runs/`),
    or follows a label (`# On GPUs:  sipp-pomdp sweep ...`). Prose that names a module
    (`sipp_pomdp/agent/config.py`) is not a command."""
    found = []
    for number, line in enumerate(text.split("\n"), start=1):
        _, hash_, comment = line.partition("#")
        match = re.search(r"(?:^|:\s+)((?:\S*/)?sipp-pomdp\s.*)$", comment.strip()) if hash_ else None
        if match:
            found.append((number, match.group(1)))
    return found


def test_every_command_the_grid_and_agent_files_show_parses():
    """A grid's header says how to run and report it; a wrong flag there (`--parallel 2`, which
    `sweep` never had) is what a user copies first."""
    files = sorted((REPO / "sweeps").glob("*.yaml")) + sorted((REPO / "agents").glob("*.yaml"))
    checked = check_all((f"{path.relative_to(REPO)}:{number}", command_line)
                        for path in files for number, command_line in commented_commands(path.read_text()))
    assert checked >= 30, checked  # every grid and agent file shows one or two


def test_the_comment_finder_takes_commands_not_prose():
    text = "\n".join([
        "#   sipp-pomdp sweep figure9_rest --parallel 2       # -> runs/figure9_rest/",
        "# On GPUs:                sipp-pomdp sweep paper_atari --cores-per-run 8",
        "# (2018) protocol of sipp_pomdp.atari (sticky actions 0.25, frame-skip 4,",
        "env: null                 # the protocol is fixed (sipp_pomdp.atari.AtariProtocol)",
        "# the report `sipp-pomdp report` aggregates them",
    ])
    found = commented_commands(text)
    assert [n for n, _ in found] == [1, 2]
    with pytest.raises(AssertionError, match="does not parse"):
        check_command("self-check", found[0][1])
    check_command("self-check", found[1][1])


def test_the_checker_fails_on_a_flag_the_cli_does_not_have():
    check_command("self-check", "sipp-pomdp train --task goal --agent ppo --seed 0")
    for bad in ("sipp-pomdp train --task goal --no-such-flag 3",
                "MUJOCO_GL=egl .venv/bin/sipp-pomdp evaluate RUN --episods 100",  # a typo
                "sipp-pomdp train --task goal --step 100",  # an abbreviation of --steps
                "python -m sipp_pomdp arena frobnicate x.yaml",  # no such subcommand
                "sipp-pomdp sweep paper_arenas --backend slurm"):  # not a choice
        with pytest.raises(AssertionError, match="does not parse"):
            check_command("self-check", bad)


def test_the_finder_reads_blocks_continuations_comments_prefixes_and_inline_code():
    text = "\n".join([
        "Run `sipp-pomdp evaluate random --task T",
        "--episodes 50` and `sipp-pomdp` (a name, not a command) and `--set a.b=1`.",
        "`bench train --iterations 1` runs it; `train` (new or resumed) and `report` do not.",
        "```bash",
        "MUJOCO_GL=egl .venv/bin/sipp-pomdp train --task goal \\",
        "    --steps 10   # a comment --bad",
        "taskset -c 0 python -m sipp_pomdp report runs/ --out r/ && echo done > log",
        "```",
        "```python",
        "subprocess.run('sipp-pomdp --not-checked')",
        "```",
        "```",
        "bash scripts/setup.sh && sipp-pomdp arena check my_arenas/  # validate",
        "```",
    ])
    shown = shown_commands(text)
    invocations = [(n, cli_invocations(c)) for n, c in shown]
    assert invocations == [
        (5, [["train", "--task", "goal", "--steps", "10"]]),
        (7, [["report", "runs/", "--out", "r/"]]),
        (13, [["arena", "check", "my_arenas/"]]),
        (1, [["evaluate", "random", "--task", "T", "--episodes", "50"]]),
        (2, []),
        (3, [["bench", "train", "--iterations", "1"]]),
    ]


def _prose(path: Path) -> str:
    """The text outside fenced code blocks."""
    kept, fenced = [], False
    for line in path.read_text().split("\n"):
        if FENCE.match(line):
            fenced = not fenced
        elif not fenced:
            kept.append(line)
    return "\n".join(kept)


def _relative_links(path: Path) -> list[str]:
    return [target for target in LINK.findall(_prose(path)) if not re.match(r"^[a-z][a-z0-9+.-]*:", target)]


def _anchors(path: Path) -> set[str]:
    """GitHub's anchors for a page's headings: lower case, punctuation but `-` and `_` dropped,
    spaces as `-`."""
    headings = re.findall(r"^#+\s+(.+?)\s*$", _prose(path), re.M)
    return {re.sub(r"[^\w\- ]", "", h.lower()).replace(" ", "-") for h in headings}


def test_every_relative_link_and_image_points_to_a_file():
    missing = []
    for path in DOCS:
        for target in _relative_links(path):
            file, _, anchor = target.partition("#")
            linked = (path.parent / file) if file else path
            if not linked.exists():
                missing.append(f"{path.relative_to(REPO)}: {target}")
            elif anchor and linked.suffix == ".md" and anchor not in _anchors(linked):
                missing.append(f"{path.relative_to(REPO)}: {target} (no such heading)")
    assert not missing, missing


def test_every_docs_page_is_linked_from_the_readme():
    assert PAGES, "docs/*.md"
    linked = {(REPO / target.split("#", 1)[0]).resolve() for target in _relative_links(README)
              if not target.startswith("#")}
    unlinked = [p.relative_to(REPO).as_posix() for p in PAGES if p.resolve() not in linked]
    assert not unlinked, unlinked


def test_the_readme_test_command_is_the_one_ci_runs():
    # the README's second line of its first block runs the tests; .ci/run runs the same pytest
    # with MUJOCO_GL=egl after the same setup script
    top = README.read_text().split("```")[1]
    test_line = next(line for line in top.splitlines() if "pytest" in line)
    command = test_line.split("#", 1)[0].split()
    assert command[:3] == ["bash", "scripts/setup.sh", "&&"], test_line
    assert command[3:] == ["MUJOCO_GL=egl", ".venv/bin/python", "-m", "pytest", "-q"], test_line
    ci = (REPO / ".ci" / "run").read_text()
    assert "bash scripts/setup.sh" in ci and "export MUJOCO_GL=egl" in ci
    assert ci.strip().splitlines()[-1] == ".venv/bin/python -m pytest -q"
    assert "bash scripts/quickstart.sh" in top.splitlines()[1]
