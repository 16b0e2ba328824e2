#!/usr/bin/env bash
# glTF and GLB output of several examples pass the Khronos glTF-Validator with zero errors and
# zero warnings (tests/node, installed by .ci/test with npm ci).
set -euo pipefail
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
files=()
for ex in camera_timed drone_loop_banked camera_flythrough seed_piecewise_2 closed_loop \
    camera_orbit_lookat camera_flythrough_lookahead camera_target_follow; do
  "$tool" plan "$src/examples/$ex.json" --format gltf -o "$tmp/$ex.gltf"
  "$tool" plan "$src/examples/$ex.json" --format glb -o "$tmp/$ex.glb"
  files+=("$tmp/$ex.gltf" "$tmp/$ex.glb")
done
# A point path and a two-key line too.
echo '[[1, 2, 3]]' | "$tool" plan - --format gltf -o "$tmp/point.gltf"
echo '[[0, 0, 0], [1, 0, 0]]' | "$tool" plan - --format glb --samples 5 -o "$tmp/line.glb"
# A zero-length path at a spacing has one sample: drawn as a point, not a one-vertex line strip.
echo '[[0, 0, 0], [0, 0, 0]]' | "$tool" plan - --format gltf --spacing 0.1 -o "$tmp/one_sample.gltf"
files+=("$tmp/point.gltf" "$tmp/line.glb" "$tmp/one_sample.gltf")
# The validator is an npm package (tests/node, installed by `npm ci` there); without it the test
# is reported as skipped (ctest SKIP_RETURN_CODE 77), the files above having been written.
if [ ! -d "$src/tests/node/node_modules/gltf-validator" ]; then
  echo "SKIPPED: tests/node/node_modules is missing (run 'npm ci' in tests/node to validate glTF)"
  exit 77
fi
node "$src/tests/node/gltf_check.mjs" "${files[@]}"
