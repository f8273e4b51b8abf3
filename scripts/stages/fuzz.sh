#!/usr/bin/env bash
# Stage of scripts/test.sh: builds every libFuzzer harness of tests/fuzz/ with clang
# (-fsanitize=fuzzer,address,undefined) in build-fuzz/, replays the committed seed corpus
# (tests/fuzz/corpus/<family>/), then fuzzes each harness for a bounded time and prints the
# executions and coverage. Any crash, sanitizer finding or failed check fails the stage and
# leaves the reproducer in build-fuzz/crashes/. docs/robustness.md, "Fuzzing".
#   PARDYN_FUZZ_SECONDS  total fuzzing time shared by the harnesses (default 90)
#   PARDYN_FUZZ_RUNS     executions per harness (default 20000), PARDYN_FUZZ_SEED (default 1)
#   PARDYN_FUZZ_REPORT_ONLY  harnesses whose new exploration findings are printed but do not
#                        fail the stage (default: none). Both the replay of the committed
#                        corpus (every input that ever failed, kept as a regression) and the
#                        exploration (seed 1, 20000 runs, from the committed corpus only: the
#                        work corpus is emptied first so that the run is repeatable) gate; a
#                        new finding is a bug to triage (docs/robustness.md, "Fuzzing"): list
#                        the harness here only while its bug is being fixed.
set -uo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
JOBS=${JOBS:-$(nproc)}
BUILD=${PARDYN_FUZZ_BUILD:-build-fuzz}
TOTAL=${PARDYN_FUZZ_SECONDS:-90}
REPORT_ONLY=" ${PARDYN_FUZZ_REPORT_ONLY-} "

CXX_FUZZ=$(command -v clang++ || command -v clang++-14 || true)
if [ -z "$CXX_FUZZ" ]; then echo "fuzz: clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 1; fi

echo "-- fuzz: configure and build $BUILD with $CXX_FUZZ"
cmake -S tests/fuzz -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER="$CXX_FUZZ" >/dev/null || { echo "fuzz: configure failed"; exit 1; }
cmake --build "$BUILD" -j "$JOBS" || { echo "fuzz: build failed"; exit 1; }

harnesses=()
for src in tests/fuzz/*_fuzz.cpp; do harnesses+=("$(basename "$src" .cpp)"); done
per=$(( TOTAL / ${#harnesses[@]} ))
[ "$per" -lt 5 ] && per=5
failed=0
mkdir -p "$BUILD/crashes"
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
for h in "${harnesses[@]}"; do
  family=${h%_fuzz}
  seeds="tests/fuzz/corpus/$family"
  work="$BUILD/corpus/$family"
  mkdir -p "$seeds"
  # Replay the committed seeds first (a regression test of every input that ever mattered).
  if ! "$BUILD/$h" -runs=0 "$seeds" >"$BUILD/$h.replay.log" 2>&1; then
    echo "fuzz: $h FAILED on the committed corpus ($seeds):"; tail -30 "$BUILD/$h.replay.log"; failed=1; continue
  fi
  # A fixed seed and execution count make the stage's run repeatable (the time bound only
  # cuts it short on a slow machine, keeping a prefix of the same sequence); longer or
  # random-seeded runs are for working on the kernels: PARDYN_FUZZ_SEED, PARDYN_FUZZ_RUNS.
  # The work corpus starts empty each time (libFuzzer adds the committed seeds to it).
  runs=${PARDYN_FUZZ_RUNS:-20000}
  rm -rf "$work" && mkdir -p "$work"
  "$BUILD/$h" -seed="${PARDYN_FUZZ_SEED:-1}" -runs="$runs" -max_total_time="$per" -max_len=1024 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$BUILD/crashes/$h-" "$work" "$seeds" >"$BUILD/$h.log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$BUILD/$h.log" | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$BUILD/$h.log" | tail -1)
  corpus=$(ls "$work" | wc -l)
  echo "-- fuzz: $h ${per}s: ${execs:-?} executions, ${cov:-no coverage line} (edges, features), corpus $corpus"
  if [ $rc -ne 0 ]; then
    echo "fuzz: $h FAILED (rc $rc); reproducer in $BUILD/crashes/:"; grep -E "check failed|ERROR|runtime error|SUMMARY" "$BUILD/$h.log" | head -10
    if [[ "$REPORT_ONLY" == *" $h "* ]]; then
      echo "fuzz: $h: new finding, reported for triage (PARDYN_FUZZ_REPORT_ONLY): not failing the stage"
    else
      failed=1
    fi
  fi
done
[ $failed -eq 0 ] && echo "-- fuzz: no crash, no sanitizer finding, every check held"
exit $failed
