#!/usr/bin/env bash
# The README's main command: installs what it needs, builds the FMUs and runs the scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
echo "== validate the FMUs with fmpy"
CLUSTER_LPV_DIST="$PWD/dist" .venv/bin/cluster-lpv-harness info
