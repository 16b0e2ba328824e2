#!/usr/bin/env bash
# A fleet's glTF (one animated node per path) passes the Khronos glTF-Validator with zero errors
# and zero warnings, and has one node per path.
set -euo pipefail
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$tool" plan "$src/examples/show/show.json" --format gltf -o "$tmp/show.gltf"
nodes=$(node -e 'const g = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  console.log(g.nodes.length + " " + g.animations[0].channels.length)' "$tmp/show.gltf")
if [ "$nodes" != "102 102" ]; then echo "expected 102 nodes and channels, got $nodes" >&2; exit 1; fi
if [ ! -d "$src/tests/node/node_modules/gltf-validator" ]; then
  echo "SKIPPED: tests/node/node_modules is missing (run 'npm ci' in tests/node to validate glTF)"
  exit 77
fi
node "$src/tests/node/gltf_check.mjs" "$tmp/show.gltf"
