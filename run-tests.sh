#!/usr/bin/env bash
# Command 2: all the set-up, then the whole test suite (ctest prints the summary).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
"$top/tools/setup.sh"
ctest --test-dir "$top/build" --output-on-failure "$@"
