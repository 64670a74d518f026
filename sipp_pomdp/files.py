"""Files that are never half-written: a reader sees the old file or the new one.

The one atomic writer of the package. Everything is written to a hidden temp
name beside the target (``.NAME.tmpPID.SUFFIX``: same file system, so the
rename is atomic; same suffix, for writers that go by it, such as ffmpeg and
matplotlib), fsynced, renamed over the target, and the folder fsynced. It sits
at the bottom of the package (it imports nothing of it), so the agent's
checkpoints and the run layer's config, metrics, reports and videos share it.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path


class WriteError(OSError):
    """A file that could not be written (a full disk, a read-only folder); says how much space it needed."""


def temp_beside(path) -> Path:
    """The hidden temp name beside ``path`` that an atomic write goes through."""
    path = Path(path)
    return path.with_name(f".{path.name}.tmp{os.getpid()}{path.suffix}")


def fsync_dir(folder) -> None:
    dir_fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def move_into_place(tmp, path, keep_previous=None) -> None:
    """Rename the written ``tmp`` over ``path`` (with ``keep_previous``, the file it replaces
    becomes that one, so the last two are kept), then fsync the folder."""
    path = Path(path)
    if keep_previous is not None and path.exists():
        keep_previous = Path(keep_previous)
        link = temp_beside(keep_previous)
        link.unlink(missing_ok=True)
        try:  # a hard link, so that ``path`` exists at every instant: a kill here loses nothing
            os.link(path, link)
            os.replace(link, keep_previous)
        except OSError:  # a file system without hard links: a kill before the next rename leaves only previous
            link.unlink(missing_ok=True)
            os.replace(path, keep_previous)
    os.replace(tmp, path)
    fsync_dir(path.parent)


@contextlib.contextmanager
def atomic_path(path, keep_previous=None):
    """Yield a temp path beside ``path`` to write (by any means); when the block ends without
    error it is moved into place (see move_into_place), else removed."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = temp_beside(path)
    try:
        yield tmp
        move_into_place(tmp, path, keep_previous)
    finally:
        tmp.unlink(missing_ok=True)


def atomic_write(path, data: bytes | str, keep_previous=None) -> None:
    """Write ``data`` (text is UTF-8) to ``path`` atomically; WriteError, and no temp file
    left, when it cannot be written."""
    data = data.encode() if isinstance(data, str) else data
    path = Path(path)
    try:
        free = shutil.disk_usage(path.parent).free
    except OSError:
        free = None
    try:
        with atomic_path(path, keep_previous) as tmp:
            if free is not None and free < len(data):
                raise OSError(28, "No space left on device")
            with open(tmp, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
    except WriteError:
        raise
    except OSError as exc:
        space = f"; it needs {len(data):,} bytes" + (f", {free:,} are free there" if free is not None else "")
        raise WriteError(f"cannot write {path}: {exc.strerror or exc}{space}") from None


def writable_folder_problem(folder) -> str | None:
    """Why no file can be made in ``folder``, or None. Tried for real: os.access says yes to
    root on a read-only mount or /proc."""
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".sipp-pomdp-probe-"):
            return None
    except OSError as exc:
        return f"cannot write in {folder}: {exc.strerror or exc}"


class UsageError(Exception):
    """A bad command line (exit code 2, as argparse's own errors). Here, at the bottom of the
    package, so that the commands' library code can raise it without importing the CLI."""


def check_output_path(path, option: str) -> Path:
    """Fail before any work if ``path`` cannot be written (its folder is made if missing)."""
    path = Path(path)
    if path.is_dir():
        raise UsageError(f"{option} {path}: is a folder; give a file name")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"{option} {path}: cannot make its folder: {exc.strerror or exc}") from None
    problem = writable_folder_problem(path.parent)
    if problem is None and path.exists() and not os.access(path, os.W_OK):
        problem = "the file is not writable"
    if problem:
        raise UsageError(f"{option} {path}: {problem}")
    return path
