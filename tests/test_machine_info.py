"""scripts/machine_info.py, CI's first lines: the machine named, and never a failure."""

import builtins
import importlib.util
import io
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SCRIPT = REPO / "scripts" / "machine_info.py"
_spec = importlib.util.spec_from_file_location("machine_info", SCRIPT)
machine_info = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(machine_info)

XEON = "model name\t: Intel(R) Xeon(R) Processor\nflags\t\t: fpu sse2 avx avx2 avx512f avx512_bf16 amx_bf16 amx_tile\n"
EPYC = "model name\t: AMD EPYC\nflags\t\t: fpu sse2 avx avx2 fma\n"


def _cpuinfo(monkeypatch, text):
    real_open = builtins.open
    monkeypatch.setattr(builtins, "open", lambda path, *a, **k: io.StringIO(text) if path == "/proc/cpuinfo"
                        else real_open(path, *a, **k))


def test_the_cpu_and_its_simd_flags(monkeypatch):
    _cpuinfo(monkeypatch, XEON)
    assert machine_info.cpu_model() == "Intel(R) Xeon(R) Processor"
    assert machine_info.simd_flags() == "avx2 avx512f avx512_bf16 amx_bf16 amx_tile"
    _cpuinfo(monkeypatch, EPYC)
    assert machine_info.cpu_model() == "AMD EPYC"
    assert machine_info.simd_flags() == "avx2 (no avx512*, no amx*)"


def test_it_says_unknown_instead_of_failing(tmp_path):
    # a bare interpreter (no torch, no mujoco, no package) and a GL backend that does not exist
    result = subprocess.run([sys.executable, "-I", "-S", str(SCRIPT)], capture_output=True, text=True,
                            cwd=tmp_path, env={"MUJOCO_GL": "nonesuch", "PATH": "/usr/bin:/bin"}, timeout=60)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) == 2 and lines[0].startswith("machine: ") and "SIMD: " in lines[0]
    assert "torch unknown" in lines[1] and "GL_RENDERER: unknown" in lines[1]
