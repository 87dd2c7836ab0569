#!/usr/bin/env bash
# Compiles a two-line C program once for every cross target the C tests build for, so that zig
# builds each target's C runtime (MinGW for Windows, the glibc 2.17 stubs for aarch64, the macOS
# stubs, compiler-rt) into its global cache now. zig does that on one core (the MinGW runtime
# takes about three minutes); scripts/test.sh runs this in the background while cargo builds,
# instead of letting the first C test of each target wait for it. Nothing here is a test: a
# failure is only reported (the C tests then build the runtimes themselves and fail if zig does).
set -uo pipefail
cd "$(dirname "$0")/.."
zig=(${CLUSTER_LPV_ZIG:-$PWD/.venv/bin/python -m ziglang})
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '#include <math.h>\n#include <stdio.h>\ndouble f(double x) { return sin(x); }\nint main(void) { printf("%%g\\n", f(1.0)); return 0; }\n' > "$dir/w.c"
printf '#include <math.h>\n__attribute__((visibility("default"))) double f(double x);\ndouble f(double x) { return sin(x); }\n' > "$dir/l.c"
# zig keys each target's runtime by the compilation's flags too, the strip flag among them (with a
# cold cache, an MinGW executable built with -s after the exporter's DLL took 2 s, without -s
# 145 s), so each build here uses the exact flags of what the tests compile: the exporter's shared
# libraries (src/fmu/csource/build.rs C_FLAGS, -shared, -s) and the tests' C masters
# (python_harness/tests/c_*.py C_FLAGS, an executable, -s too: so they share one runtime).
flags=(-std=c99 -Wall -Wextra -pedantic -Werror -ffp-contract=off -O2)
for t in x86_64-windows-gnu aarch64-linux-gnu.2.17 x86_64-macos aarch64-macos x86_64-linux-gnu.2.17; do
  s=$SECONDS
  pic=(); ext=so
  case $t in *linux*) pic=(-fPIC) ;; *windows*) ext=dll ;; *macos*) ext=dylib ;; esac
  if (cd "$dir" && "${zig[@]}" cc -target "$t" "${flags[@]}" -fvisibility=hidden -shared "${pic[@]}" -s l.c -o "l-$t.$ext" 2>&1); then
    case $t in *macos*) ;; *) (cd "$dir" && "${zig[@]}" cc -target "$t" "${flags[@]}" -s w.c -o "w-$t.exe" 2>&1) ;; esac
    echo "zig runtime for $t: $((SECONDS - s)) s"
  else
    echo "zig runtime for $t: FAILED (the C tests will show why)"
  fi
done
