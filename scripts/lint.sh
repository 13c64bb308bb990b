#!/usr/bin/env bash
# Static analysis of the suite's own sources with the checks of .clang-tidy (make lint builds
# first: the compile database is the build's). Lints every source under a package's src/ (cores,
# nodes, tools; tests, benchmarks and fuzz harnesses are not linted), or the files given
# (repository paths, e.g. pdr_fusion/src/core/attitude_filter.cpp). Exits non-zero on any
# warning (.clang-tidy makes them errors). About 20 minutes for all on two cores.
set -uo pipefail
source "$(dirname "$0")/env.sh"
db="$PDR_WS/build/compile_commands.json"
[ -f "$db" ] || { echo "lint: $db is missing: run make build first" >&2; exit 1; }
command -v run-clang-tidy >/dev/null || {
  echo "lint: run-clang-tidy not found (package clang-tidy; make setup installs it)" >&2
  exit 1
}
if [ $# -gt 0 ]; then
  files=()
  for f in "$@"; do files+=("$PDR_WS/src/${f#./}"); done
else
  mapfile -t files < <(/usr/bin/python3 -c '
import json, sys
seen = set()
for e in json.load(open(sys.argv[1])):
    f = e["file"]
    parts = f.split("/")
    if "src" in parts[-4:-1] and f not in seen and not any(p in ("test", "bench", "fuzz") for p in parts):
        seen.add(f)
        print(f)
' "$db" | sort)
fi
[ ${#files[@]} -gt 0 ] || { echo "lint: no sources found in $db" >&2; exit 1; }
echo "lint: ${#files[@]} sources, clang-tidy with $PDR_ROOT/.clang-tidy"
log=$(mktemp)
run-clang-tidy -p "$PDR_WS/build" -j "${PDR_JOBS:-2}" -quiet "${files[@]}" > "$log" 2>&1
rc=$?
# The findings without the per-file command lines and the count of suppressed system warnings.
grep -E 'warning:|error:' "$log" | grep -v '^Error while processing' | sed 's/\x1b\[[0-9;]*m//g' |
  sed "s|$PDR_WS/src/||" | sort -u
rm -f "$log"
[ $rc -eq 0 ] && echo "lint: no findings" || echo "lint: findings above (exit $rc)" >&2
exit $rc
