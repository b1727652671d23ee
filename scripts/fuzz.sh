#!/usr/bin/env bash
# Builds the libFuzzer targets of the readers (preset `fuzz`: clang++, ASan + UBSan, build/fuzz) and
# runs each for a fixed number of inputs, then prints per target: inputs run, crashes, sanitizer
# reports, hangs (inputs over the time limit) and seconds (docs/reliability.md).
#   scripts/fuzz.sh [inputs-per-target] [target...]     default 1000000 inputs, every target
# Environment: SSMC_FUZZ_JOBS (build jobs, default 1), SSMC_FUZZ_SEED (libFuzzer -seed, default 1),
# SSMC_FUZZ_TIMEOUT (seconds one input may take before it counts as a hang, default 10),
# SSMC_FUZZ_SKIP_BUILD=1 (run the targets as built, e.g. while build/fuzz builds the others),
# SSMC_FUZZ_MAX_SECONDS (libFuzzer -max_total_time: stop a target after that long even if it has
# not run all its inputs; the table then shows how many it ran).
# Each target starts from its seed corpus (tests/fuzz/corpus/<target>, plus the repository's own
# studies or fronts) in a fresh work corpus build/fuzz/corpus/<target>; the log of each run is
# build/fuzz/logs/<target>.log and any crashing or hanging input is in build/fuzz/artifacts/<target>/.
# The exit status is non-zero when any target crashed, reported or hung.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-1000000}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] ||
  targets=(fuzz_scenario fuzz_study fuzz_front_csv fuzz_checkpoint_manifest)
seed=${SSMC_FUZZ_SEED:-1}
timeout=${SSMC_FUZZ_TIMEOUT:-10}

if [[ ${SSMC_FUZZ_SKIP_BUILD:-0} != 1 ]]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j"${SSMC_FUZZ_JOBS:-1}"
fi

extra_seeds() {  # the repository's own examples of each input
  case $1 in
    fuzz_study) echo experiments/studies ;;
    fuzz_front_csv) echo tests/data/pareto ;;
  esac
}
max_len() {  # room for a scenario with every key and comments (about 12 kB)
  case $1 in
    fuzz_scenario | fuzz_study) echo 16384 ;;
    *) echo 4096 ;;
  esac
}

status=0
rows=()
for target in "${targets[@]}"; do
  work=build/fuzz/corpus/$target
  artifacts=build/fuzz/artifacts/$target
  log=build/fuzz/logs/$target.log
  rm -rf "$work" "$artifacts"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  echo "== $target: $runs inputs (log $log)"
  start=$(date +%s.%N)
  set +e
  # shellcheck disable=SC2046
  "build/fuzz/tests/fuzz/$target" -runs="$runs" -seed="$seed" -max_len="$(max_len "$target")" \
    -timeout="$timeout" -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    -max_total_time="${SSMC_FUZZ_MAX_SECONDS:-0}" \
    "$work" "tests/fuzz/corpus/$target" $(extra_seeds "$target") >"$log" 2>&1
  rc=$?
  set -e
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  inputs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' ||
    true)
  [[ -n $inputs ]] || inputs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)
  reports=$(grep -cE 'ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer)|runtime error:' "$log" || true)
  hangs=$(grep -c 'ERROR: libFuzzer: timeout' "$log" || true)
  crashes=$(grep -cE 'ERROR: libFuzzer: (deadly signal|out-of-memory|fuzz target exited|malloc)' "$log" || true)
  # libFuzzer exits 72 when interrupted (SIGINT): the inputs run so far are still counted.
  if [[ $rc -eq 72 ]] && grep -q 'libFuzzer: run interrupted' "$log"; then
    rc=0
    echo "   interrupted"
  fi
  if [[ $rc -ne 0 && $reports -eq 0 && $hangs -eq 0 && $crashes -eq 0 ]]; then crashes=1; fi
  [[ $rc -eq 0 && $reports -eq 0 && $hangs -eq 0 && $crashes -eq 0 ]] || status=1
  rows+=("$(printf '%-26s %10s %8s %8s %6s %9.1f' "$target" "${inputs:-?}" "$crashes" "$reports" \
    "$hangs" "$seconds")")
  grep -E '^Done|run interrupted|^SUMMARY|Test unit written' "$log" || true
done

printf '\n%-26s %10s %8s %8s %6s %9s\n' target inputs crashes reports hangs seconds
printf '%s\n' "${rows[@]}"
exit $status
