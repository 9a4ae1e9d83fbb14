#!/usr/bin/env bash
# Command 1: all the set-up, then the main job.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
"$top/tools/setup.sh"
source "$top/build/env.sh"
cd "$top/examples/elastic-wave"
echo "run-main: elastic wave in an iron bar (examples/elastic-wave), log in log.main"
"$LMP" -in in.elastic-wave -log log.main
