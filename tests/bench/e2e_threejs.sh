#!/usr/bin/env bash
# End-to-end: the same 10^4 keyframes, centripetal Catmull–Rom, 10^6 equal-arc-length samples
# written as JSON, by flightpath and by three.js (CatmullRomCurve3 centripetal, getSpacedPoints)
# in one run; wall time and peak memory of both, their ratio, and both tools' spacing error
# against an independent Gauss–Kronrod reference; then three.js with arcLengthDivisions raised.
# Usage: tests/bench/e2e_threejs.sh [BUILD_DIR]   (needs tests/node: npm ci)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
keys=${KEYS:-10000}
n=${SAMPLES:-1000000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# A smooth, wandering 3D flight: keys along a Lissajous-like curve with a seeded jitter.
node -e '
  let seed = 7; const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5;
  const k = []; for (let i = 0; i < '"$keys"'; i++) { const a = i * 0.05;
    k.push([100*Math.cos(a) + 20*Math.cos(3.1*a) + rnd(), 80*Math.sin(1.3*a) + rnd(), 10*Math.sin(0.7*a) + rnd()]); }
  process.stdout.write(JSON.stringify({keyframes: k, tangents: {strategy: "catmull-rom", alpha: 0.5}}));' > "$tmp/keys.json"
measure() {  # prints "seconds peak_MiB"
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$@" >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr"; exit 1; }
  awk '{printf "%s %.0f\n", $1, $2/1024}' "$tmp/time"
}
read -r fp_s fp_mb < <(measure "$build/flightpath" plan "$tmp/keys.json" --samples "$n" -o "$tmp/fp.json")
read -r th_s th_mb < <(measure node tests/node/threejs_spaced.mjs "$tmp/keys.json" "$n" "$tmp/three.json")
fp_err=$("$build/tests/bench/spacing_reference" "$tmp/keys.json" "$tmp/fp.json")
th_err=$("$build/tests/bench/spacing_reference" "$tmp/keys.json" "$tmp/three.json")
echo "keyframes $keys, samples $n"
printf "%-28s %9s %9s %12s %10s\n" tool seconds peak_MiB spacing_err output_MB
printf "%-28s %9s %9s %12s %10.0f\n" flightpath "$fp_s" "$fp_mb" "$fp_err" "$(($(stat -c %s "$tmp/fp.json") / 1000000))"
printf "%-28s %9s %9s %12s %10.0f\n" "three.js (divisions 200)" "$th_s" "$th_mb" "$th_err" "$(($(stat -c %s "$tmp/three.json") / 1000000))"
awk -v a="$th_s" -v b="$fp_s" -v c="$th_err" -v d="$fp_err" 'BEGIN {printf "ratio: flightpath %.1fx faster, %.3gx more accurate\n", a/b, c/d}'
for div in ${DIVISIONS:-2000 20000 200000}; do
  read -r s mb < <(measure node tests/node/threejs_spaced.mjs "$tmp/keys.json" "$n" "$tmp/three.json" "$div")
  err=$("$build/tests/bench/spacing_reference" "$tmp/keys.json" "$tmp/three.json")
  printf "%-28s %9s %9s %12s\n" "three.js (divisions $div)" "$s" "$mb" "$err"
done
