#!/usr/bin/env bash
# Runs the Google Benchmark binaries pinned to one core and prints their tables; the figures in
# docs/RESULTS.md come from here. Usage: scripts/bench.sh [maps|sim|plan|render|orange] [extra flags]
# (render is not pinned: llvmpipe renders with every core, as the camera would in a trial)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
which="${1:-all}"
[ $# -gt 0 ] && shift
[ -x "$here/build/tests/maps_benchmark" ] || "$here/scripts/setup.sh" --no-install
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
if [ "$which" = all ] || [ "$which" = maps ]; then
  taskset -c 0 "$here/build/tests/maps_benchmark" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true "$@"
fi
if [ "$which" = all ] || [ "$which" = sim ]; then
  taskset -c 0 "$here/build/tests/sim_benchmark" "$@"
fi
if [ "$which" = all ] || [ "$which" = plan ]; then
  taskset -c 0 "$here/build/tests/plan_benchmark" "$@"
fi
if [ "$which" = all ] || [ "$which" = render ]; then
  "$here/build/tests/render_benchmark" "$@"
fi
if [ "$which" = all ] || [ "$which" = orange ]; then
  "$here/build/tests/orange_benchmark" "$@"  # sets its own thread counts (1 and 2)
fi
