#!/usr/bin/env bash
# Install sipp-pomdp from nothing: system GL libraries, a virtual environment
# in .venv, the CPU build of PyTorch, and the package with its test extras.
# Usage: bash scripts/setup.sh        (re-running is cheap: pip skips what is there)
# Quiet when it works: apt's and pip's output goes to .venv/setup.log, and is printed
# only when a step fails.
set -euo pipefail
cd "$(dirname "$0")/.."

LOG="$(mktemp "${TMPDIR:-/tmp}/sipp-pomdp-setup.XXXXXX")"
# run WHAT CMD...: CMD's output to the log; on failure, that output and where the log is
run() {
  local what="$1"; shift
  local start status=0; start=$(wc -c <"$LOG")
  "$@" >>"$LOG" 2>&1 || status=$?
  if [ "$status" -ne 0 ]; then
    echo "setup: $what failed (exit status $status): $*" >&2
    tail -c "+$((start + 1))" "$LOG" | tail -n 200 >&2
    echo "setup: the whole log: $LOG" >&2
    exit "$status"
  fi
}

if command -v apt-get >/dev/null 2>&1; then
  # EGL (GPU or Mesa's software llvmpipe), OSMesa as the fallback, ffmpeg for videos.
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  run "apt-get update" $SUDO apt-get update -qq
  run "apt-get install" $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libglx-mesa0 libosmesa6 ffmpeg
else
  echo "setup: no apt-get here; install EGL or OSMesa and ffmpeg with your package manager" >&2
fi

PY="${PYTHON:-python3}"
[ -x .venv/bin/python ] || run "making .venv" "$PY" -m venv .venv
run "upgrading pip" .venv/bin/python -m pip install --upgrade pip
# The pinned CPU build first, so the project's torch range accepts it instead of
# pulling a multi-GB CUDA build. On a GPU machine install the CUDA torch you want first.
.venv/bin/python -c "import torch" 2>/dev/null ||
  run "installing torch" .venv/bin/python -m pip install "torch==${TORCH_VERSION:-2.13.0}"
run "installing sipp-pomdp[${EXTRAS:-dev}]" .venv/bin/python -m pip install -e ".[${EXTRAS:-dev}]"  # EXTRAS=dev,bench for the benchmarks
mv "$LOG" .venv/setup.log
echo "setup: done (torch $(.venv/bin/python -c 'import torch; print(torch.__version__)'), extras ${EXTRAS:-dev}; the log: .venv/setup.log); the tools are in .venv/bin (sipp-pomdp, python)"
