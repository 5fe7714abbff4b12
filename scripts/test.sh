#!/usr/bin/env bash
# Set-up (Debian packages + build) and the whole test suite. This is what .ci/run calls.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$@"
ctest --test-dir "$here/build" --output-on-failure --timeout 1200
