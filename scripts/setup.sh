#!/usr/bin/env bash
# Install sipp-pomdp from nothing: system GL libraries, a virtual environment
# in .venv, the CPU build of PyTorch, and the package with its test extras.
# Usage: bash scripts/setup.sh        (re-running is cheap: pip skips what is there)
set -euo pipefail
cd "$(dirname "$0")/.."

if command -v apt-get >/dev/null 2>&1; then
  # EGL (GPU or Mesa's software llvmpipe), OSMesa as the fallback, ffmpeg for videos.
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libglx-mesa0 libosmesa6 ffmpeg >/dev/null
else
  echo "setup: no apt-get here; install EGL or OSMesa and ffmpeg with your package manager" >&2
fi

PY="${PYTHON:-python3}"
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# The pinned CPU build first, so the project's torch range accepts it instead of
# pulling a multi-GB CUDA build. On a GPU machine install the CUDA torch you want first.
.venv/bin/python -c "import torch" 2>/dev/null || .venv/bin/python -m pip install -q "torch==${TORCH_VERSION:-2.13.0}"
.venv/bin/python -m pip install -q -e ".[${EXTRAS:-dev}]"  # EXTRAS=dev,bench for the benchmarks
echo "setup: done; the tools are in .venv/bin (sipp-pomdp, python)"
