#!/usr/bin/env bash
# Set-up (Debian packages + build), the whole test suite, then the sanitizer build's unit tests
# and the fuzz runs (scripts/sanitize.sh). This is what .ci/run calls.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$@"
ctest --test-dir "$here/build" --output-on-failure --timeout 1200
"$here/scripts/sanitize.sh"
