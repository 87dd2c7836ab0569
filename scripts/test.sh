#!/usr/bin/env bash
# The README's test command: installs what it needs, builds, and runs every test (Rust and Python).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
echo "== cargo test"
cargo test --release
echo "== pytest"
CLUSTER_LPV_DIST="$PWD/dist" .venv/bin/python -m pytest python_harness/tests -q
