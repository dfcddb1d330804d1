#!/usr/bin/env bash
# The one command that tests: sets up and builds glint, then runs the whole test suite with ctest,
# twice: a Release build, and a build under AddressSanitizer and UndefinedBehaviorSanitizer that
# also runs the libFuzzer targets for a fixed number of executions.
#   tools/test.sh            # both builds (what CI runs)
#   tools/test.sh --quick    # the Release build only
#   tools/test.sh --all      # both, plus the tests labelled "slow"
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-}
exclude=(-LE slow)
[[ $mode == --all ]] && exclude=()

bash "$root/tools/build.sh"
echo "== tests: Release build =="
(cd "$root/build" && ctest --output-on-failure -j2 "${exclude[@]}")

[[ $mode == --quick ]] && exit 0
echo "== tests: AddressSanitizer + UndefinedBehaviorSanitizer build =="
CXX=clang++ cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGLINT_SANITIZE=ON -DGLINT_FUZZ=ON >/dev/null
cmake --build "$root/build-asan"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp}
# The kill -9 test exercises process deaths, not memory; the Release run covers it. After a Loop
# subdivision, LeakSanitizer's exit-time tracer crashes on a bogus dynamic-TLS entry when run
# under ctest ("Tracer caught signal 11", "DTLS ... at 0x2edc"): the sanitizer runtime, not glint,
# and not seen outside ctest. The Release run covers that test too. pov.export_coverage checks the
# Python exporter against glint's schemas; under the sanitizers its texture syntheses (256x256,
# 3 levels) take minutes each, past its 10-minute limit; the synthesis code runs sanitized in its own
# tests.
asan_exclude=(-LE "kill${exclude[1]:+|${exclude[1]}}"
              -E "^(Subdiv\.LoopIcosahedronIsClosedAndSmooth|pov\.export_coverage)$")
# LeakSanitizer's tracer itself can crash at a process's exit ("Tracer caught signal 11"), rarely and
# in a different test each time, after the test has passed. A run where that happened gets one
# rerun of its failed tests, leak checks still on; any other failure stands.
mkdir -p "$root/build-asan/Testing"
log="$root/build-asan/Testing/sanitizer-run.log"
if ! (cd "$root/build-asan" && ctest --output-on-failure -j2 "${asan_exclude[@]}" 2>&1 | tee "$log"; exit "${PIPESTATUS[0]}"); then
  grep -q "LeakSanitizer has encountered a fatal error" "$log" || exit 1
  echo "== LeakSanitizer's tracer crashed: rerunning the failed tests once =="
  (cd "$root/build-asan" && ctest --output-on-failure --rerun-failed)
fi
