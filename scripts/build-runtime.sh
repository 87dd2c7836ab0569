#!/usr/bin/env bash
# Builds the FMU runtime (the cdylib shipped inside every .fmu) WITHOUT the synth feature, so
# that it links nothing beyond the C runtime (no BLAS/LAPACK), against the glibc 2.17 baseline
# (manylinux2014: the FMUs load on Linux distributions from 2014 on) with cargo-zigbuild and the
# zig toolchain from PyPI (installed into .venv by scripts/setup.sh), and stripped (profile
# `fmu`). The result is copied to target/fmu/release/libcluster_lpv.so, where the CLI (which
# embeds it when built afterwards), the tests and the benches find it.
set -euo pipefail
cd "$(dirname "$0")/.."
GLIBC_FLOOR=2.17
target=x86_64-unknown-linux-gnu
zigbuild=.venv/bin/cargo-zigbuild
if [ ! -x "$zigbuild" ]; then
  echo "cargo-zigbuild not found in .venv: run scripts/setup.sh first" >&2
  exit 1
fi
# cargo-zigbuild runs `python3 -m ziglang` when no zig is on PATH: the venv's python has it.
PATH="$PWD/.venv/bin:$PATH" "$zigbuild" build --profile fmu --lib --no-default-features \
  --target "$target.$GLIBC_FLOOR" --target-dir target/fmu
mkdir -p target/fmu/release
src="target/fmu/$target/fmu/libcluster_lpv.so"
dst=target/fmu/release/libcluster_lpv.so
if ! cmp -s "$src" "$dst"; then cp "$src" "$dst.tmp" && mv "$dst.tmp" "$dst"; fi
