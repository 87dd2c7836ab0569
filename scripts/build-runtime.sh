#!/usr/bin/env bash
# Builds the FMU runtime (the cdylib shipped inside every .fmu) WITHOUT the synth feature, in its
# own target folder, so that it links nothing beyond the C runtime (no BLAS/LAPACK).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --lib --no-default-features --target-dir target/fmu
