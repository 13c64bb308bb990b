#!/usr/bin/env bash
# Builds the libFuzzer harnesses of pdr_driver with clang (ASan + UBSan) and runs each for the
# given number of seconds (default 60). Prints one '[ FIGURE ]' line per target. 0 seconds builds
# the harnesses without running them (scripts/check_repo.sh: the source list below links).
#   pdr_driver/fuzz/run_fuzz.sh [SECONDS_PER_TARGET]
set -euo pipefail
seconds="${1:-60}"
here=$(cd "$(dirname "$0")" && pwd)
pkg=$(dirname "$here")
source "$pkg/../scripts/fuzz_lib.sh"
out="${PDR_FUZZ_DIR:-$pkg/../.ws/fuzz/pdr_driver}"
mkdir -p "$out/obj"
# The core sources the harnesses need (what they call and what that calls in turn).
core=(sequence_tracker witmotion pdr_parser csv_stream_parser csv_units decimal_number printable_text
      time_mapper port_url)
common=(-std=c++17 -O1 -g -fno-sanitize-recover=undefined -I"$pkg/include" -I/usr/include/eigen3)
# Each core source compiled once, instrumented as the harnesses are, and linked into all three.
objs=()
for c in "${core[@]}"; do
  clang++ "${common[@]}" -fsanitize=fuzzer-no-link,address,undefined -c "$pkg/src/core/$c.cpp" \
    -o "$out/obj/$c.o"
  objs+=("$out/obj/$c.o")
done
status=0
for target in witmotion pdr csv; do
  exe="$out/fuzz_$target"
  clang++ "${common[@]}" -fsanitize=fuzzer,address,undefined "$pkg/fuzz/fuzz_$target.cpp" \
    "${objs[@]}" -o "$exe"
  [ "$seconds" = 0 ] && continue
  run_fuzz_target "$exe" "$out" "$seconds" || status=1
done
exit $status
