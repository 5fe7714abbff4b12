#!/usr/bin/env bash
# The checking build (issue 22): clang with AddressSanitizer + UndefinedBehaviorSanitizer into
# build-sanitize/, then (1) the unit tests of the libraries that read user files and step the
# physics (core, grasp, sim, scenario) under the sanitizers, and (2) each libFuzzer target of
# tests/fuzz/ for FUZZ_SECONDS (default 60) on a copy of its seed corpus. Any sanitizer report,
# failed test or fuzz finding fails the script; a finding's input is kept in
# build-sanitize/fuzz/NAME/ (add it to tests/fuzz/corpus/NAME/ once fixed).
# Usage: scripts/sanitize.sh [--no-fuzz]   (scripts/test.sh runs it after ctest)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-sanitize"
fuzz_seconds="${FUZZ_SECONDS:-60}"
fuzz=1
for arg in "$@"; do
  case "$arg" in
    --no-fuzz) fuzz=0 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

tests=(core_test grasp_test sim_test scenario_test)
fuzzers=(fuzz_jacquard fuzz_cornell fuzz_predictions fuzz_scenario fuzz_urdf)
start=$(date +%s)
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DORANGESIM_SANITIZE=ON -DORANGESIM_BUILD_FUZZERS=ON \
  -DORANGESIM_BUILD_BENCHMARKS=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --target "${tests[@]}" "${fuzzers[@]}" -- -j2 > "$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log"; exit 1; }
echo "sanitize.sh: built in $(( $(date +%s) - start )) s"

# Leaks are reported too; halt_on_error makes the first report fail the test binary.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for t in "${tests[@]}"; do
  t0=$(date +%s)
  (cd "$build/tests" && "./$t" --gtest_brief=1) > "$build/$t.log" 2>&1 ||
    { tail -60 "$build/$t.log"; echo "sanitize.sh: $t failed under the sanitizers" >&2; exit 1; }
  echo "sanitize.sh: $t passed under ASan+UBSan ($(( $(date +%s) - t0 )) s)"
done

[ "$fuzz" = 1 ] || exit 0
summary="$build/fuzz_summary.txt"
: > "$summary"
for f in "${fuzzers[@]}"; do
  name="${f#fuzz_}"
  work="$build/fuzz/$name"
  rm -rf "$work" && mkdir -p "$work/corpus"
  cp "$here/tests/fuzz/corpus/$name/"* "$work/corpus/"
  # -rss_limit_mb: the readers hold a file at a time; -max_len: long enough for a whole scenario.
  if ! (cd "$work" && LSAN_OPTIONS="suppressions=$here/tests/fuzz/lsan.supp" \
          "$build/tests/fuzz/$f" -max_total_time="$fuzz_seconds" -print_final_stats=1 \
          -rss_limit_mb=2048 -max_len=8192 -timeout=10 corpus > "$work/log.txt" 2>&1); then
    tail -40 "$work/log.txt"
    echo "sanitize.sh: $f found a crash or leak; its input is in $work (crash-*, leak-*)" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log.txt")
  cov=$(grep -o 'cov: [0-9]*' "$work/log.txt" | tail -1)
  echo "$f: $runs executions in ${fuzz_seconds} s, $cov, no finding" | tee -a "$summary"
done
echo "sanitize.sh: done in $(( $(date +%s) - start )) s"
