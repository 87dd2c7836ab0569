#!/usr/bin/env bash
# The README's test command: installs what it needs, builds, and runs every test (Rust and Python).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== setup ($(date +%T))"
bash scripts/setup.sh
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT  # no background check outlives a failure
# zig builds each cross target's C runtime on one core: in the background while cargo builds
mkdir -p target
bash scripts/zig-warm.sh > target/zig-warm.log 2>&1 &
zig_warm=$!
bash scripts/build.sh --with-tests
echo "== the wheel (at ${SECONDS} s): python_harness/tests/test_wheel.py installs it in a fresh venv"
bash scripts/wheel.sh
echo "== cargo clippy and cargo doc, warnings denied (at ${SECONDS} s)"
cargo clippy --release --all-targets --quiet -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --release --no-deps --quiet
echo "== cargo test (at ${SECONDS} s)"
cargo test --release
# valgrind runs one thread on one core: beside pytest, its result checked after it
echo "== valgrind memcheck in the background: paper co-simulations, 300 instantiate/free cycles, FMU-state cycles (at ${SECONDS} s)"
mc=$(cargo test --release --test memcheck --no-run 2>&1 | grep -o 'target/release/deps/memcheck-[0-9a-f]*' | head -1)
valgrind --leak-check=full --errors-for-leak-kinds=definite,possible --error-exitcode=99 \
  --suppressions=tests/memcheck/valgrind.supp "$mc" all > target/memcheck.log 2>&1 &
memcheck=$!
wait "$zig_warm"; sed 's/^/  /' target/zig-warm.log
echo "== pytest (at ${SECONDS} s)"
CLUSTER_LPV_DIST="$PWD/dist" .venv/bin/python -m pytest python_harness/tests -q -n 2 --dist loadfile --durations=20
echo "== valgrind memcheck (at ${SECONDS} s)"
mc_status=0; wait "$memcheck" || mc_status=$?
grep -E "^(cosim|cycles|states):|lost:|reachable:|suppressed:|ERROR SUMMARY" target/memcheck.log
if [ "$mc_status" != 0 ]; then echo "valgrind memcheck failed ($mc_status): target/memcheck.log" >&2; tail -40 target/memcheck.log >&2; exit 1; fi
echo "== every test passed in ${SECONDS} s"
