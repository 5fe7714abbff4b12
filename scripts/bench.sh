#!/usr/bin/env bash
# Runs the Google Benchmark binaries pinned to one core and prints their tables; the figures in
# docs/RESULTS.md come from here. Usage: scripts/bench.sh [extra benchmark flags]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ -x "$here/build/tests/maps_benchmark" ] || "$here/scripts/setup.sh" --no-install
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
taskset -c 0 "$here/build/tests/maps_benchmark" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true "$@"
