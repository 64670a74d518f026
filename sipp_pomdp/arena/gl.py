"""Choose the offscreen OpenGL backend, once per process.

Honours ``MUJOCO_GL`` (egl, osmesa, glfw). When it is unset, EGL is tried
first (it runs on GPUs and, through Mesa's llvmpipe, on CPU-only machines),
then OSMesa. If nothing works, one error says what was tried and what to
install. ``LP_NUM_THREADS=0`` is set by default: llvmpipe then rasterises in
the calling thread, which is faster for 84x84 frames than handing each tiny
frame to a thread pool (DESIGN.md: about 400 vs 270 frames/s here).
"""

from __future__ import annotations

import importlib
import os
import sys

SUPPORTED = ("egl", "osmesa", "glfw")
INSTALL_HINT = (
    "Install an offscreen GL: on Debian/Ubuntu `apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri` "
    "for EGL (GPU or Mesa's software llvmpipe), or `apt-get install libosmesa6` for OSMesa; "
    "then run with MUJOCO_GL=egl or MUJOCO_GL=osmesa."
)

_backend: str | None = None
_renderer: str | None = None


class GLBackendError(RuntimeError):
    """No offscreen OpenGL backend could be started."""


def _reset_pyopengl(platform: str) -> None:
    """PyOpenGL binds its platform at first import; forget it so another can load."""
    for name in list(sys.modules):
        if name == "OpenGL" or name.startswith("OpenGL.") or name.startswith(("mujoco.egl", "mujoco.osmesa")):
            del sys.modules[name]
    os.environ["PYOPENGL_PLATFORM"] = platform


def _context_class(backend: str):
    if backend == "egl":
        return importlib.import_module("mujoco.egl").GLContext
    if backend == "osmesa":
        return importlib.import_module("mujoco.osmesa").GLContext
    return importlib.import_module("mujoco.glfw").GLContext


def create_context(width: int, height: int):
    """A current GL context of at least ``width`` x ``height``; returns (context, backend)."""
    global _backend
    os.environ.setdefault("LP_NUM_THREADS", "0")
    if _backend is not None:
        ctx = _context_class(_backend)(width, height)
        ctx.make_current()
        return ctx, _backend
    requested = os.environ.get("MUJOCO_GL", "").strip().lower()
    if requested and requested not in SUPPORTED:
        raise GLBackendError(f"MUJOCO_GL={requested!r} is not supported; use one of {', '.join(SUPPORTED)}")
    candidates = [requested] if requested else ["egl", "osmesa"]
    errors = []
    for backend in candidates:
        try:
            if backend in ("egl", "osmesa") and os.environ.get("PYOPENGL_PLATFORM", backend) != backend:
                _reset_pyopengl(backend)
            elif backend in ("egl", "osmesa"):
                os.environ["PYOPENGL_PLATFORM"] = backend
            ctx = _context_class(backend)(width, height)
            ctx.make_current()
        except Exception as exc:  # noqa: BLE001 - every failure is reported below
            errors.append(f"{backend}: {type(exc).__name__}: {exc}")
            continue
        _backend = backend
        return ctx, backend
    raise GLBackendError("could not start offscreen OpenGL; tried " + "; ".join(errors) + ". " + INSTALL_HINT)


def backend_in_use() -> str | None:
    return _backend


def renderer_in_use() -> str | None:
    """What draws the frames, as GL names it: 'llvmpipe (LLVM ...)' on a CPU, the GPU's name
    on NVIDIA EGL (None before the first context). Read once, with a context current."""
    global _renderer
    if _renderer is None and _backend is not None:
        try:
            from OpenGL import GL  # here: PyOpenGL binds its platform at first import, set by create_context

            _renderer = GL.glGetString(GL.GL_RENDERER).decode(errors="replace")
        except Exception as exc:  # noqa: BLE001 - reporting only; never fail a run over it
            _renderer = f"unknown ({type(exc).__name__})"
    return _renderer
