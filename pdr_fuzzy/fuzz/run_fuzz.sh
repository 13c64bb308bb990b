#!/usr/bin/env bash
# Builds pdr_fuzzy's libFuzzer harness (the rule-base readers, then the engine) with clang
# (ASan + UBSan) and runs it for the given number of seconds (default 60), seeded with
# fuzz/corpus. Prints one '[ FIGURE ]' line. 0 seconds builds it without running it
# (scripts/check_repo.sh: the source list below links).
#   pdr_fuzzy/fuzz/run_fuzz.sh [SECONDS]
set -euo pipefail
seconds="${1:-60}"
here=$(cd "$(dirname "$0")" && pwd)
pkg=$(dirname "$here")
source "$pkg/../scripts/fuzz_lib.sh"
out="${PDR_FUZZ_DIR:-$pkg/../.ws/fuzz/pdr_fuzzy}"
mkdir -p "$out"
# The core sources the harness needs.
core=(membership_function rule_base mamdani_engine rule_base_io rule_base_yaml rule_base_fll)
sources=()
for c in "${core[@]}"; do sources+=("$pkg/src/core/$c.cpp"); done
exe="$out/fuzz_rule_base"
clang++ -std=c++17 -O1 -g -fno-sanitize-recover=undefined -fsanitize=fuzzer,address,undefined \
  -I"$pkg/include" -I"$pkg/src/core" -I/usr/include/eigen3 "$here/fuzz_rule_base.cpp" \
  "${sources[@]}" -lyaml-cpp -o "$exe"
[ "$seconds" = 0 ] && exit 0
run_fuzz_target "$exe" "$out" "$seconds" "$here/corpus"
