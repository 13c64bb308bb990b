# Shared by the packages' fuzz/run_fuzz.sh (sourced): runs one built libFuzzer harness.
#   run_fuzz_target EXE OUT_DIR SECONDS [SEED_DIR]
# Corpus in OUT_DIR/corpus_<name> (new inputs are kept there), log in OUT_DIR/<name>.log; prints
# one '[ FIGURE ]' line; returns 1 on a crash.
run_fuzz_target() {
  local exe=$1 out=$2 seconds=$3 seeds=${4:-}
  local name
  name=$(basename "$exe")
  local corpus="$out/corpus_${name#fuzz_}" log="$out/$name.log"
  mkdir -p "$corpus"
  if (cd "$out" && "$exe" -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 \
        "$corpus" ${seeds:+"$seeds"} >"$log" 2>&1); then
    local runs
    runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')
    echo "[ FIGURE ] $name: ${seconds} s, ${runs} inputs, no crash"
  else
    echo "[ FIGURE ] $name: CRASH after less than ${seconds} s, see $log" >&2
    return 1
  fi
}
