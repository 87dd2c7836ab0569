#!/usr/bin/env bash
# Builds the FMU runtime (without BLAS) and then the command-line tool (with synthesis, carrying
# a copy of the runtime), then
# packages the plant FMUs (the paper's and the formation plants of two and three rovers) and the controller FMUs of the preset artifacts (controllers/) into dist/,
# each as FMI 2.0 (X.fmu) and FMI 3.0 (X-fmi3.fmu).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== cargo zigbuild (FMU runtime: no BLAS, glibc 2.17 baseline, stripped) ($(date +%T))"
bash scripts/build-runtime.sh
# --with-tests (scripts/test.sh): the tests and examples too, in the same cargo call. The tests'
# dev-dependencies add features to shared crates (serde, getrandom, syn), so a build of the bins
# alone and `cargo test` would each compile the library and its dependencies once.
targets=(--bins)
if [ "${1:-}" = "--with-tests" ]; then targets=(--bins --tests --examples); fi
echo "== cargo build ${targets[*]} (cluster-lpv tool, with the FMU runtime embedded) ($(date +%T))"
cargo build --release "${targets[@]}"
echo "== package FMUs into dist/ ($(date +%T))"
args=()
for a in controllers/*.controller.json; do args+=(--controller "$a"); done
./target/release/cluster-lpv build-fmus --out dist --fmi-version 2 --fmi-version 3 --robots 2 --robots 3 "${args[@]}"
./target/release/cluster-lpv reference-fmu --scenario paper --out dist --fmi-version 2 --fmi-version 3
