#!/usr/bin/env bash
# Installs glint's build and test dependencies from Debian 12's packages and Python tools from PyPI
# (--cycles adds what the slow check against Blender's Cycles needs).
# Idempotent: packages already present are skipped, so a second run costs a second or two.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libopenimageio-dev libopencolorio-dev libopenexr-dev libpng-dev libtbb-dev libglm-dev
  libtinygltf-dev nlohmann-json3-dev libstb-dev libosd-dev libgtest-dev libfreetype-dev
  povray povray-examples  # POV-Ray 3.7 and its bundled scenes (the corpus glint reads)
  clang libclang-rt-14-dev  # the sanitizer build and the libFuzzer targets
)
# --cycles: Blender (Cycles, its glTF importer and exporter) and the Khronos glTF samples, for the
# slow check against Cycles (tests/cycles/run_assets.py); Blender's importer needs the system numpy.
if [ "${1:-}" = "--cycles" ]; then packages+=(blender python3-numpy assimp-testmodels); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: Debian packages present"
fi

# Python tools from PyPI (the mesh generator uses numpy), pinned in tools/requirements.txt.
if ! python3 -c "import numpy, dask, distributed, matplotlib, flip_evaluator, PyOpenColorIO" 2>/dev/null; then
  python3 -m pip install -q --root-user-action=ignore -r "$here/requirements.txt"
fi
