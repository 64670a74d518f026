"""Where this runs, in two lines: the CPU, its SIMD flags and the kernels torch dispatches to;
Python, torch and MuJoCo versions and the GL renderer MuJoCo's offscreen context gets.

    .venv/bin/python scripts/machine_info.py [--no-gl]

CI prints it before the tests, so that a failure can be tied to a machine (floating-point
results depend on which CPU kernels run). It never fails: whatever cannot be read is
printed as 'unknown' and the exit status is 0. The GL renderer honours MUJOCO_GL, as
training does (sipp_pomdp/arena/gl.py); --no-gl skips it.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys

SIMD_PREFIXES = ("avx2", "avx512", "amx")


def _unknown(exc: BaseException) -> str:
    return f"unknown ({type(exc).__name__})"


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except Exception:  # noqa: BLE001 - reporting only
        pass
    return platform.processor() or "unknown"


def simd_flags() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = line.split(":", 1)[1].split()
                    found = [flag for flag in flags if flag.startswith(SIMD_PREFIXES)]
                    absent = [f"no {p}*" for p in SIMD_PREFIXES if not any(flag.startswith(p) for flag in found)]
                    return " ".join(found or ["none"]) + (f" ({', '.join(absent)})" if absent else "")
    except OSError:
        pass
    return "unknown"


def torch_info() -> tuple[str, str]:
    """(version, the CPU kernels torch dispatches to: DEFAULT, AVX2, AVX512 ...)."""
    try:
        import torch
    except Exception as exc:  # noqa: BLE001
        return _unknown(exc), "unknown"
    try:
        capability = torch.backends.cpu.get_cpu_capability()
    except Exception as exc:  # noqa: BLE001
        capability = _unknown(exc)
    return torch.__version__, capability


def mujoco_version() -> str:
    try:
        import mujoco

        return mujoco.__version__
    except Exception as exc:  # noqa: BLE001
        return _unknown(exc)


def gl_renderer() -> str:
    try:
        from sipp_pomdp.arena import gl

        ctx, backend = gl.create_context(16, 16)
        renderer = gl.renderer_in_use()
        try:
            ctx.free()
        except Exception:  # noqa: BLE001
            pass
        return f"{renderer} via {backend}"
    except Exception as exc:  # noqa: BLE001
        return _unknown(exc)


def main(argv: list[str]) -> int:
    try:
        print(f"machine: {cpu_model()}, {os.cpu_count()} CPUs; SIMD: {simd_flags()}; "
              f"torch CPU kernels: {torch_info()[1]}", flush=True)
        software = (f"software: Python {platform.python_version()}, torch {torch_info()[0]}, "
                    f"mujoco {mujoco_version()}")
        if "--no-gl" not in argv:
            software += f"; GL_RENDERER: {gl_renderer()}"
        print(software, flush=True)
    except Exception as exc:  # noqa: BLE001 - never fail the caller
        print(f"machine: {_unknown(exc)}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
