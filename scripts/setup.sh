#!/usr/bin/env bash
# Installs what the project needs on a fresh Debian machine with Rust and Python 3.11:
# system packages (as root, with apt-get), the Python venv (.venv) with the harness and fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."

# qemu-user + libc6-arm64-cross run the aarch64 C build of the plant, wine64 the Windows one
# (python_harness/tests/test_c_plant_*.py)
pkgs=(libopenblas-dev gfortran binutils gcc valgrind qemu-user libc6-arm64-cross wine64)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then missing+=(python3-venv); fi
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "== apt-get install ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
  else
    echo "missing system packages: ${missing[*]} (run as root, or: sudo apt-get install ${missing[*]})" >&2
    exit 1
  fi
fi

if [ ! -x .venv/bin/python ]; then
  echo "== python venv .venv"
  python3 -m venv .venv
fi
if ! .venv/bin/python -c 'import cluster_lpv_harness, fmpy, pytest' >/dev/null 2>&1 \
   || [ python_harness/pyproject.toml -nt .venv/.harness-installed ]; then
  echo "== pip install python_harness"
  .venv/bin/pip install -q --upgrade pip
  .venv/bin/pip install -q -e "python_harness[test]"
  touch .venv/.harness-installed
fi
# cmake (fmpy's build of a source FMU, python_harness/tests/test_c_plant_fmpy_build.py) comes
# from PyPI with the harness's [test] extras above, into the venv; no system package needed
if [ ! -x .venv/bin/cmake ]; then
  echo "cmake is missing from .venv (it comes with: .venv/bin/pip install -e 'python_harness[test]')" >&2
  exit 1
fi
# The FMU runtime is linked against the glibc 2.17 baseline with zig (scripts/build-runtime.sh),
# and so is the wheel's CLI, which maturin packs (scripts/wheel.sh).
if [ ! -x .venv/bin/cargo-zigbuild ] || [ ! -x .venv/bin/maturin ] || ! .venv/bin/python -c 'import ziglang' >/dev/null 2>&1; then
  echo "== pip install cargo-zigbuild ziglang maturin (FMU runtime and wheel toolchain)"
  .venv/bin/pip install -q "cargo-zigbuild==0.24.1" "ziglang==0.17.1" "maturin==1.16.0"
fi
