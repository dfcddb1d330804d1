#!/usr/bin/env bash
# The one command that tests: sets up and builds glint, then runs the whole test suite with ctest.
# Tests labelled "slow" run only with --all.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/build.sh"
cd "$root/build"
if [[ ${1:-} == --all ]]; then
  ctest --output-on-failure -j2
else
  ctest --output-on-failure -j2 -LE slow
fi
