#!/usr/bin/env bash
# Runs every package's libFuzzer harnesses (<pkg>/fuzz/run_fuzz.sh SECONDS) for a bounded time
# each: PDR_FUZZ_SECONDS, default 60.
set -euo pipefail
source "$(dirname "$0")/env.sh"
found=0
for script in "$PDR_ROOT"/pdr_*/fuzz/run_fuzz.sh; do
  [ -f "$script" ] || continue
  found=1
  echo "== $script"
  bash "$script" "${PDR_FUZZ_SECONDS:-60}"
done
[ $found -eq 1 ] || { echo "fuzz: no fuzz harnesses found" >&2; exit 1; }
