#!/usr/bin/env bash
# Builds the Google Benchmark programs (PDR_BUILD_BENCH=ON) and runs each bench_* executable.
set -euo pipefail
source "$(dirname "$0")/env.sh"
"$PDR_ROOT/scripts/build.sh" -DPDR_BUILD_BENCH=ON > "$PDR_WS/bench_build.log" 2>&1 || {
  tail -n 30 "$PDR_WS/bench_build.log" >&2
  exit 1
}
found=0
for exe in "$PDR_WS"/devel/lib/*/bench_*; do
  [ -x "$exe" ] || continue
  found=1
  echo "== $(basename "$(dirname "$exe")")/$(basename "$exe")"
  "$exe" --benchmark_min_time=0.2 "$@"
done
[ $found -eq 1 ] || { echo "bench: no benchmark programs were built" >&2; exit 1; }
