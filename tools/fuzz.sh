#!/usr/bin/env bash
# Runs a libFuzzer target for RUNS executions (default 20000) from a seed corpus of the bundled
# scenes and glTF files, under the sanitizers it was built with. A fixed number of runs, not a
# time, so that a busy machine does the same work as an idle one, only slower. New crashes are
# written to FUZZ_ARTIFACTS (default build-asan/fuzz-artifacts) and fail the run.
#   tools/fuzz.sh build-asan/bin/scene_fuzzer 200000
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
fuzzer=$1
runs=${2:-20000}
artifacts=${FUZZ_ARTIFACTS:-$(dirname "$fuzzer")/../fuzz-artifacts}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
mkdir -p "$artifacts"
case $(basename "$fuzzer") in
  scene_fuzzer) find "$root/scenes" "$root/tests/bad" -name '*.json' -exec cp -t "$corpus" {} + ;;
  gltf_fuzzer) find "$root/scenes" "$root/tests/bad" \( -name '*.glb' -o -name '*.gltf' \) -exec cp -t "$corpus" {} + ;;
  pov_fuzzer)
    find "$root/tests/bad" -name '*.pov' -exec cp -t "$corpus" {} +
    # POV-Ray's bundled scenes (povray-examples), those under 64 KiB, named by their path.
    examples=/usr/share/doc/povray/examples
    if [[ -d $examples ]]; then
      while IFS= read -r f; do cp "$f" "$corpus/$(echo "${f#$examples/}" | tr / _)"; done \
        < <(find "$examples" -name '*.pov' -size -64k)
    fi ;;
esac
# A dictionary of the target's keys and hostile values, where the project has one.
dict=$root/tests/fuzz/$(basename "$fuzzer" _fuzzer).dict
dict_flag=()
[[ -f $dict ]] && dict_flag=(-dict="$dict")
log="$artifacts/$(basename "$fuzzer").log"
status=0
# -timeout only catches a true hang (every input is capped to milliseconds of work); it is
# generous so that a loaded machine under the sanitizers never trips it.
"$fuzzer" "$corpus" "${dict_flag[@]}" -runs="$runs" -seed=1 -max_len=65536 -timeout=300 -rss_limit_mb=4096 \
  -artifact_prefix="$artifacts/" -print_final_stats=1 >"$log" 2>&1 || status=$?
# The last coverage line and the final statistics; the whole log on failure.
if ((status)); then cat "$log"; else grep -a -E '^#[0-9]+' "$log" | tail -1; grep -a '^stat::' "$log"; fi
exit "$status"
