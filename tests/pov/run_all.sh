#!/bin/sh
# Runs the glint / POV-Ray 3.7 comparisons of tests/pov (see README.md).
#   tests/pov/run_all.sh [GLINT [THRESHOLD [WxH]]]   defaults: build/bin/glint 0.0005 160x120
# Exit status 1 if a scene expected to match fails; scenes with a known glint difference are
# reported as XFAIL (or XPASS once glint is fixed) and do not change the status.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
glint=${1:-$root/build/bin/glint}
threshold=${2:-0.0005}
resolution=${3:-160x120}
status=0
run() {  # expectation scene
  out=$(python3 "$here/compare_pov.py" --glint "$glint" --scene "$2" --threshold "$threshold" --resolution "$resolution" 2>&1)
  rc=$?
  rmse=$(printf '%s\n' "$out" | sed -n 's/^rmse //p')
  half=$(printf '%s\n' "$out" | sed -n 's/^half_rmse \([^ ]*\).*/\1/p')
  case "$1:$rc" in
    pass:0) verdict=PASS ;;
    pass:*) verdict=FAIL; status=1; printf '%s\n' "$out" ;;
    xfail:0) verdict=XPASS ;;
    xfail:1) verdict=XFAIL ;;
    *) verdict=ERROR; status=1; printf '%s\n' "$out" ;;
  esac
  printf '%-6s rmse %-12s half_rmse %-12s %s\n' "$verdict" "${rmse:--}" "${half:--}" "${2#$root/}"
}
run pass "$root/scenes/whitted.json"
run pass "$here/scenes/transforms.json"
run pass "$here/scenes/materials.json"
run pass "$here/scenes/meshes.json"
# Known glint differences (README.md): quadric self-shadowing, shadowless highlights, absorption.
run xfail "$root/scenes/quadrics.json"
run xfail "$here/scenes/shadowless.json"
run xfail "$here/scenes/absorption.json"
exit $status
