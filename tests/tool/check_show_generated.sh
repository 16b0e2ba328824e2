#!/usr/bin/env bash
# The committed example show matches its generator's output byte for byte.
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$src/examples/show/generate_show.py" "$tmp"
for f in show.json show_near_miss.json; do cmp "$tmp/$f" "$src/examples/show/$f"; done
echo "examples/show matches generate_show.py"
