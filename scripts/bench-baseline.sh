#!/usr/bin/env bash
# The LPV2 controllers' communication step against a baseline commit, in one run
# (benches/controller_vs_baseline.rs). Usage: scripts/bench-baseline.sh COMMIT
# Builds COMMIT's FMU runtime in a git worktree (the same cargo flags as this tree's
# `cargo build --release --no-default-features --lib`), packages its LPV2 FMUs with COMMIT's own
# artifacts and committed model descriptions (the binary checks the GUID), builds this tree's
# runtime the same way, and runs the bench with both.
set -euo pipefail
cd "$(dirname "$0")/.."
commit=$(git rev-parse --short "${1:?usage: scripts/bench-baseline.sh COMMIT}")
work=target/baseline-$commit
mkdir -p "$work"
if [ ! -d "$work/tree" ]; then git worktree add --detach -f "$work/tree" "$commit" >/dev/null; fi
echo "== building the runtime of $commit"
(cd "$work/tree" && cargo build --release --no-default-features --lib --quiet --target-dir "$PWD/../target")
echo "== building this tree's runtime the same way"
cargo build --release --no-default-features --lib --quiet --target-dir target/bench-runtime
cargo build --release --quiet --bin cluster-lpv
for name in lpv2 lpv2-any-heading; do
  git show "$commit:controllers/$name.controller.json" > "$work/$name.controller.json"
  fmu=$(target/release/cluster-lpv export --controller "$work/$name.controller.json" --out "$work" \
    --runtime "$work/target/release/libcluster_lpv.so" | grep -o "$work/[^ ]*\.fmu")
  id=$(basename "$fmu" .fmu)
  # the commit's own model description, if it committed one
  if git show "$commit:model-description/$id.xml" > "$work/$id.xml" 2>/dev/null; then
    .venv/bin/python - "$fmu" "$work/$id.xml" <<'PY'
import shutil, sys, zipfile
fmu, xml = sys.argv[1], sys.argv[2]
tmp = fmu + ".tmp"
with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as dst:
    for item in src.infolist():
        data = open(xml, "rb").read() if item.filename == "modelDescription.xml" else src.read(item)
        dst.writestr(item, data)
shutil.move(tmp, fmu)
PY
  fi
done
echo "== bench"
CLUSTER_LPV_RUNTIME="$PWD/target/bench-runtime/release/libcluster_lpv.so" \
  CLUSTER_LPV_BASELINE_DIR="$PWD/$work" cargo bench --bench controller_vs_baseline
