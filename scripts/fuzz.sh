#!/bin/sh
# Builds the libFuzzer targets with clang (in build-sanitize/) and runs each from
# the seed corpus with a fixed seed and a fixed number of inputs, so that a
# run on a clean clone is repeatable; the first argument (seconds, default 30)
# caps the time of each target.
# A crash leaves its input in build-fuzz/crashes/: copy it into
# fuzz/regressions/<target>/ so that the normal test suite replays it.
set -eu
cd "$(dirname "$0")/.."
seconds="${1:-30}"
# The clang build the sanitized tests use (nothing to build after scripts/sanitize.sh).
targets="fuzz_model_loader fuzz_numeric_inputs"
. scripts/sanitized_build.sh
mkdir -p build-fuzz/crashes
status=0
for t in model_loader:model:2000 numeric_inputs:numbers:20000; do
  name="${t%%:*}"
  rest="${t#*:}"
  corpus="${rest%%:*}"
  runs="${rest##*:}"
  work="build-fuzz/corpus-$name"
  mkdir -p "$work"
  echo "fuzzing $name: $runs inputs (seed 1), at most $seconds s"
  if ! ASAN_OPTIONS=detect_leaks=0 build-sanitize/bin/fuzz_$name "$work" "fuzz/corpus/$corpus" "fuzz/regressions/$corpus" \
      -seed=1 -runs="$runs" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -artifact_prefix=build-fuzz/crashes/$name- \
      -print_final_stats=1 > "build-fuzz/$name.log" 2>&1; then
    echo "fuzz_$name found a crash: see build-fuzz/$name.log and build-fuzz/crashes/"
    tail -40 "build-fuzz/$name.log"
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "build-fuzz/$name.log" | tail -2
  fi
done
exit $status
