#!/usr/bin/env bash
# The README's main command: installs what it needs, builds the FMUs, synthesises the paper's
# controllers (reusing artifacts whose design hash matches) and shows that the paper's own
# heading grid is infeasible.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
for d in lpv1 lpv2 pi; do
  ./target/release/cluster-lpv synth --design "designs/$d.toml" --out "out/$d.controller.json" --reuse
done
echo "== the paper's literal grid (-180..180 deg) must be reported infeasible:"
if ./target/release/cluster-lpv synth --design designs/paper-grid.toml --out out/paper-grid.controller.json; then
  echo "ERROR: the paper grid was reported feasible" >&2
  exit 1
fi
echo "== validate the FMUs with fmpy"
CLUSTER_LPV_DIST="$PWD/dist" .venv/bin/cluster-lpv-harness info
