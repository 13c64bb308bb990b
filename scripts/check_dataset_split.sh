#!/usr/bin/env bash
# The dataset tests on another split of the data: builds a stand-in split from the datasets folder
# (a temporary folder of symlinks, never a copy: a subset of the IPOL trials and of the site-1
# traces under renamed ids, the same floor files and calibration recording), runs the dataset test
# tests on it (PDR_DATASETS_DIR) and fails when one of them does not run to its end or ends without
# a [ FIGURE ] line. A threshold that fails on the subset after the figures are printed is listed,
# not counted: the thresholds guard the full folder, where make test runs the same tests.
# The reviewers run these tests on other walkers and buildings of the same layout; this checks that
# no test counts on this split's ids, counts or file names.
#
# Usage: check_dataset_split.sh [OUTDIR]      one JUnit case per binary in OUTDIR/dataset_split.xml
#                                             (scripts/test.sh), the binaries' output beside it
#        check_dataset_split.sh --make-split DIR   only builds the split in DIR (to run by hand)
# The source folder: $PDR_DATASETS_DIR, else ../shared/datasets from the repository root (or one
# level further up, for a worktree). Skips, saying so, when it is absent. Needs the test binaries
# built (make test builds them; by hand: make -C .ws/build tests); PDR_TEST_BIN_DIR runs those of
# another build (default .ws/devel/lib).
set -uo pipefail
source "$(dirname "$0")/env.sh"

src="${PDR_DATASETS_DIR:-}"
if [ -z "$src" ]; then
  for d in "$PDR_ROOT/../shared/datasets" "$PDR_ROOT/../../shared/datasets"; do
    [ -d "$d" ] && { src="$d"; break; }
  done
fi
[ -n "$src" ] && [ -d "$src" ] && src=$(cd "$src" && pwd)  # the symlinks point at absolute paths

# The split: every second IPOL trial (sorted names) up to 19, plus the last trial of the folder
# (a walker with one trial only, when the 19 stop short of the last walker), named
# <subject + 10>-<trial>; every third site-1 trace up to 30, its id reversed (another sort order);
# every other file as it is.
make_split() {  # source folder, split folder (each data set only when the source has it)
  local from="$1" to="$2" i name subject trial id
  if [ -d "$from/imu_tk-xsens" ]; then
    mkdir -p "$to/imu_tk-xsens"
    for f in "$from"/imu_tk-xsens/*; do ln -sfn "$f" "$to/imu_tk-xsens/"; done
  fi
  local names=() picked=() ids=()
  if [ -d "$from/ipol-gait-dev" ]; then
    mkdir -p "$to/ipol-gait-dev"
    for f in "$from"/ipol-gait-dev/*; do
      case "$f" in *.json | *_lb.txt) ;; *) ln -sfn "$f" "$to/ipol-gait-dev/" ;; esac
    done
    mapfile -t names < <(cd "$from/ipol-gait-dev" && ls -- *.json | sed 's/\.json$//' | sort)
  fi
  for ((i = 0; i < ${#names[@]} && ${#picked[@]} < 19; i += 2)); do picked+=("${names[i]}"); done
  [ ${#names[@]} -gt 0 ] && picked+=("${names[${#names[@]} - 1]}")
  for name in $(printf '%s\n' "${picked[@]}" | sort -u); do
    subject=${name%%-*}
    trial=${name#*-}
    [[ "$subject" =~ ^[0-9]+$ ]] && subject=$((subject + 10))
    ln -sfn "$from/ipol-gait-dev/$name.json" "$to/ipol-gait-dev/$subject-$trial.json"
    ln -sfn "$from/ipol-gait-dev/${name}_lb.txt" "$to/ipol-gait-dev/$subject-${trial}_lb.txt"
  done
  if [ -d "$from/indoor-location-site1-f1" ]; then
    mkdir -p "$to/indoor-location-site1-f1/traces"
    for f in "$from"/indoor-location-site1-f1/*; do
      [ -f "$f" ] && ln -sfn "$f" "$to/indoor-location-site1-f1/"
    done
    mapfile -t ids < <(cd "$from/indoor-location-site1-f1/traces" && ls -- *.waypoints.csv |
      sed 's/\.waypoints\.csv$//' | sort)
  fi
  local n=0
  for ((i = 0; i < ${#ids[@]} && n < 30; i += 3, ++n)); do
    id=$(printf '%s' "${ids[i]}" | rev)
    for suffix in .imu.csv .waypoints.csv; do
      ln -sfn "$from/indoor-location-site1-f1/traces/${ids[i]}$suffix" \
        "$to/indoor-location-site1-f1/traces/$id$suffix"
    done
  done
}

if [ "${1:-}" = "--make-split" ]; then
  [ -n "$src" ] || { echo "check_dataset_split: no datasets folder" >&2; exit 1; }
  make_split "$src" "${2:?usage: check_dataset_split.sh --make-split DIR}"
  exit 0
fi

out="${1:-}"
# Each binary, the data set it reads (skipped when the source folder lacks it) and its tests that
# read it (a gtest filter; the others use no dataset).
binaries=(
  'pdr_fusion/test_ipol_gait:ipol-gait-dev:*'
  'pdr_fusion/test_forward_axis_ipol:ipol-gait-dev:*'
  'pdr_fusion/test_calibration_real_data:imu_tk-xsens:*'
  'pdr_fusion/test_calibration_independent:imu_tk-xsens:*'
  'pdr_fusion/test_calibration_io:imu_tk-xsens:CalibrateTool.XsensRecordingThroughTheTool'
  'pdr_fuzzy/test_ipol_walks:ipol-gait-dev:*'
  'pdr_fuzzy/test_ipol_pelvis:ipol-gait-dev:IpolPelvis.RotationAndHorizontalFeaturesAgainstTheStepLength'
  'pdr_localization/test_site1_own_steps:indoor-location-site1-f1:*'
  'pdr_localization/test_real_floor_plan:indoor-location-site1-f1:-*FilterOnRecordedStepsWhenAvailable'
  'pdr_localization/test_fit_building:indoor-location-site1-f1:*Site1*'
  'pdr_localization/test_offline_scoring:indoor-location-site1-f1:*Site1*'
  'pdr_driver/test_pdr_import:ipol-gait-dev:PdrImport.RealIpolTrial'
  'pdr_driver/test_recording_readers:ipol-gait-dev:*RealIpolTrial:*RealIndoorLocationTrace:*RealWalk*'
)

# Per gtest test of a log: name, status (OK, FAILED, SKIPPED, or CRASH when it never ended) and
# the number of [ FIGURE ] lines it printed.
test_results() {
  awk '/^\[ RUN      \] / { cur = $4; fig = 0; next }
       /^\[ FIGURE \]/ { if (cur != "") fig++; next }
       cur != "" && $4 == cur && /^\[       OK \] / { print cur, "OK", fig; cur = ""; next }
       cur != "" && $4 == cur && /^\[  FAILED  \] / { print cur, "FAILED", fig; cur = ""; next }
       cur != "" && $4 == cur && /^\[  SKIPPED \] / { print cur, "SKIPPED", fig; cur = ""; next }
       END { if (cur != "") print cur, "CRASH", fig }' "$1"
}

cases=""
failures=0
add_case() {  # name, failure message ('' = pass), skipped ('' or a message)
  local msg
  msg=$(printf '%s' "$2${3:-}" | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' \
    -e 's/"/\&quot;/g')
  if [ -n "${3:-}" ]; then
    cases+="  <testcase classname=\"dataset_split\" name=\"$1\"><skipped message=\"$msg\"/></testcase>"$'\n'
  elif [ -z "$2" ]; then
    cases+="  <testcase classname=\"dataset_split\" name=\"$1\"/>"$'\n'
  else
    cases+="  <testcase classname=\"dataset_split\" name=\"$1\"><failure message=\"$msg\"/></testcase>"$'\n'
    failures=$((failures + 1))
    echo "check_dataset_split: $1: $2" >&2
  fi
}
write_xml() {
  [ -n "$out" ] || return 0
  mkdir -p "$out"
  local n
  n=$(printf '%s' "$cases" | grep -c '<testcase' || true)
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"dataset_split\" tests=\"$n\" failures=\"$failures\" errors=\"0\">"
    printf '%s' "$cases"
    echo '</testsuite>'
  } > "$out/dataset_split.xml"
}

if [ -z "$src" ] || [ ! -d "$src" ]; then
  echo "[ SKIP ] dataset split check: no datasets folder (../shared/datasets or \$PDR_DATASETS_DIR)"
  add_case dataset_split "" "no datasets folder"
  write_xml
  exit 0
fi

split=$(mktemp -d "${TMPDIR:-/tmp}/pdr_dataset_split.XXXXXX")
trap 'rm -rf "$split"' EXIT
make_split "$src" "$split"
logs="${out:-$(mktemp -d "${TMPDIR:-/tmp}/pdr_dataset_split_logs.XXXXXX")}"
mkdir -p "$logs"
echo "check_dataset_split: the test programs' output in $logs"
echo "check_dataset_split: split of $src in $split: $(find "$split" -name '*.json' -path '*ipol*' | wc -l) IPOL trials, $(find "$split" -name '*.waypoints.csv' | wc -l) site-1 traces"
start_all=$(date +%s)
notes=""
for entry in "${binaries[@]}"; do
  b=${entry%%:*}
  rest=${entry#*:}
  dataset=${rest%%:*}
  filter=${rest#*:}
  name=$(basename "$b")
  exe="${PDR_TEST_BIN_DIR:-$PDR_WS/devel/lib}/$b"
  if [ ! -d "$src/$dataset" ]; then
    echo "[ SKIP ] dataset split check, $name: $src/$dataset is absent"
    add_case "$name" "" "$src/$dataset is absent"
    continue
  fi
  if [ ! -x "$exe" ]; then
    add_case "$name" "$exe is not built (make -C .ws/build tests)"
    continue
  fi
  start=$(date +%s)
  (cd "$split" && PDR_DATASETS_DIR="$split" "$exe" --gtest_filter="$filter") > "$logs/$name.log" 2>&1
  status=$?
  echo "check_dataset_split: $name: exit $status, $(grep -c '^\[ FIGURE \]' "$logs/$name.log") figure lines, $(($(date +%s) - start)) s"
  ran=0
  while read -r test result figures; do
    ran=$((ran + 1))
    if [ "$result" = CRASH ]; then
      add_case "$name.$test" "did not run to its end on the split (exit $status, see $logs/$name.log)"
    elif [ "$figures" -eq 0 ]; then
      add_case "$name.$test" "$result without a [ FIGURE ] line on the split (see $logs/$name.log)"
    else
      # A threshold that fails on the subset, after the figures: reported, not counted (the
      # thresholds are regression guards of the full folder, make test checks them there).
      [ "$result" = FAILED ] && notes+="  $name.$test: $(grep -c 'Failure$' "$logs/$name.log") assertion(s) failed on the split after $figures figure lines"$'\n'
      add_case "$name.$test" ""
    fi
  done < <(test_results "$logs/$name.log")
  [ "$ran" -eq 0 ] && add_case "$name" "no test ran on the split (exit $status, see $logs/$name.log)"
done
[ -n "$notes" ] && printf 'check_dataset_split: thresholds failed on the split (figures printed):\n%s' "$notes"
echo "check_dataset_split: $(($(date +%s) - start_all)) s, $failures failed"
write_xml
[ "$failures" -eq 0 ]
