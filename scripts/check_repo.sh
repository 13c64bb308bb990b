#!/usr/bin/env bash
# Repository checks that no compiler enforces, written as a JUnit result file in $1:
# - core sources (src/core, include/<pkg>/ except ros/) include no ROS header. Debian installs
#   the ROS headers under /usr/include, so the include path alone cannot keep them out.
# - every package.xml is format 3.
# - every tracked C/C++ source is formatted as .clang-format says (clang-format --dry-run;
#   `make format` rewrites them).
# - each package's libFuzzer harnesses build (<pkg>/fuzz/run_fuzz.sh 0: its hand-kept list of core
#   sources links; make fuzz is not part of make test). Needs clang++ (scripts/deps.txt).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="${1:?usage: check_repo.sh OUTDIR}"
mkdir -p "$out"
cases=""
add_case() {  # name, failure message ('' = pass)
  local msg
  msg=$(printf '%s' "$2" | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' -e 's/"/\&quot;/g')
  if [ -z "$2" ]; then
    cases+="  <testcase classname=\"repo\" name=\"$1\"/>"$'\n'
  else
    cases+="  <testcase classname=\"repo\" name=\"$1\"><failure message=\"$msg\"/></testcase>"$'\n'
    echo "check_repo: $1: $2" >&2
  fi
}

ros_pattern='#include *[<"](ros/|tf2_ros/|rosbag/|sensor_msgs/|nav_msgs/|geometry_msgs/|pdr_msgs/|diagnostic_updater/|nodelet/|pluginlib/)'
for pkg in "$root"/pdr_*/ "$root"/launch/; do
  name=$(basename "$pkg")
  [ -f "$pkg/package.xml" ] || continue
  grep -q '<package format="3">' "$pkg/package.xml" && add_case "${name}_package_format_3" "" \
    || add_case "${name}_package_format_3" "$name/package.xml is not format 3"
  core_files=$(find "$pkg/src/core" "$pkg/include" -path '*/ros' -prune -o \
    \( -name '*.cpp' -o -name '*.h' -o -name '*.hpp' \) -print 2>/dev/null)
  [ -z "$core_files" ] && continue
  hits=$(grep -n -E "$ros_pattern" $core_files 2>/dev/null | sed "s|$root/||")
  add_case "${name}_core_is_ros_free" "${hits:+ROS include in core: $hits}"
done

# Formatting: the tracked sources (git ls-files; every file in a checkout without git) that
# clang-format would change, with its first complaint.
if ! command -v clang-format >/dev/null; then
  add_case "sources_clang_formatted" "clang-format not found (make setup installs it)"
else
  mapfile -t sources < <(cd "$root" && { git ls-files -- '*.c' '*.cpp' '*.h' '*.hpp' 2>/dev/null ||
    find pdr_* launch -name '*.c' -o -name '*.cpp' -o -name '*.h' -o -name '*.hpp'; })
  # One run over all (a process per file costs minutes on a loaded machine): the first
  # complaint of each file that would change.
  unformatted=$(cd "$root" && [ ${#sources[@]} -gt 0 ] &&
    clang-format --dry-run "${sources[@]}" 2>&1 | grep 'warning:' |
    awk -F: '!seen[$1]++' | paste -sd ';' -)
  add_case "sources_clang_formatted" "${unformatted:+not formatted (make format): $unformatted}"
fi

for script in "$root"/pdr_*/fuzz/run_fuzz.sh; do
  [ -f "$script" ] || continue
  name=$(basename "$(dirname "$(dirname "$script")")")
  if ! command -v clang++ >/dev/null; then
    add_case "${name}_fuzz_harnesses_build" "clang++ not found (make setup installs it)"
  elif log=$("$script" 0 2>&1); then
    add_case "${name}_fuzz_harnesses_build" ""
  else
    add_case "${name}_fuzz_harnesses_build" \
      "${script#"$root"/} 0 failed: $(printf '%s' "$log" | grep -m3 -E 'error|undefined')"
  fi
done

n=$(printf '%s' "$cases" | grep -c '<testcase' || true)
f=$(printf '%s' "$cases" | grep -c '<failure' || true)
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo "<testsuite name=\"repo\" tests=\"$n\" failures=\"$f\" errors=\"0\">"
  printf '%s' "$cases"
  echo '</testsuite>'
} > "$out/repo_checks.xml"
[ "$f" -eq 0 ]
