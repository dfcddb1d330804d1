#!/usr/bin/env bash
# The one command that renders: sets up and builds glint, then renders every scene in scenes/
# (or the paths given) into out/ (or $GLINT_OUT) as linear EXR and display PNG.
#   tools/render.sh                    # all bundled scenes -> out/
#   tools/render.sh scenes/whitted.json --spp 16
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/build.sh"
paths=()
while (($#)) && [[ $1 != -* ]]; do paths+=("$1"); shift; done
((${#paths[@]})) || paths=("$root/scenes")
exec "$root/build/bin/glint" render "${paths[@]}" -o "${GLINT_OUT:-$root/out}" "$@"
