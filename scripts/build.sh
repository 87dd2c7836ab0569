#!/usr/bin/env bash
# Builds the command-line tool (with synthesis) and the FMU runtime (without BLAS), then
# packages the plant FMU and the controller FMUs of the preset artifacts (controllers/) into dist/.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== cargo build (cluster-lpv tool)"
cargo build --release --bins
echo "== cargo build (FMU runtime, no BLAS)"
bash scripts/build-runtime.sh
echo "== package FMUs into dist/"
args=()
for a in controllers/*.controller.json; do args+=(--controller "$a"); done
./target/release/cluster-lpv build-fmus --out dist "${args[@]}"
