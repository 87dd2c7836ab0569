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
for t in x86_64-windows-gnu aarch64-linux-gnu.2.17 x86_64-macos aarch64-macos x86_64-linux-gnu.2.17; do
  s=$SECONDS
  pic=(); case $t in *linux*) pic=(-fPIC) ;; esac
  if (cd "$dir" && "${zig[@]}" cc -target "$t" -std=c99 -O2 -shared "${pic[@]}" w.c -o "w-$t.lib" 2>&1); then
    case $t in *macos*) ;; *) (cd "$dir" && "${zig[@]}" cc -target "$t" -std=c99 -O2 w.c -o "w-$t.exe" 2>&1) ;; esac
    echo "zig runtime for $t: $((SECONDS - s)) s"
  else
    echo "zig runtime for $t: FAILED (the C tests will show why)"
  fi
done
