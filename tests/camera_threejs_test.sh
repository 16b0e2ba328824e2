#!/usr/bin/env bash
# The camera rig through a real glTF reader: three.js's GLTFLoader with the KHR_animation_pointer
# plugin plays the glTF of each camera example, and tests/node/camera_check.mjs compares the
# camera's position, view axis, aim node and field of view with the JSON samples of the same plan.
set -euo pipefail
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pairs=()
for ex in camera_orbit_lookat camera_flythrough_lookahead camera_target_follow; do
  "$tool" plan "$src/examples/$ex.json" --format glb -o "$tmp/$ex.glb"
  "$tool" plan "$src/examples/$ex.json" -o "$tmp/$ex.json"
  pairs+=("$tmp/$ex.glb" "$tmp/$ex.json")
done
# three.js and the plugin are npm packages (tests/node, `npm ci` there); without them the test is
# reported as skipped (ctest SKIP_RETURN_CODE 77), the files above having been written.
if [ ! -d "$src/tests/node/node_modules/@needle-tools/three-animation-pointer" ] ||
   [ ! -d "$src/tests/node/node_modules/three" ]; then
  echo "SKIPPED: tests/node/node_modules is missing (run 'npm ci' in tests/node to play the glTF)"
  exit 77
fi
node "$src/tests/node/camera_check.mjs" "${pairs[@]}"
