#!/usr/bin/env bash
# End-to-end: the same 10^4 keyframes, centripetal Catmull–Rom, 10^6 equal-arc-length samples
# written as JSON, by flightpath and by three.js (CatmullRomCurve3 centripetal, getSpacedPoints)
# in one run (flightpath twice: every field, and `--fields u,position`, what three.js writes); wall time and peak memory of both (median of REPEAT alternating runs), their ratio,
# and both tools' spacing error against an independent Gauss–Kronrod reference; then three.js
# with arcLengthDivisions raised, and the divisions, time and memory it would need to match us.
# Usage: tests/bench/e2e_threejs.sh [BUILD_DIR]   (needs tests/node: npm ci)
# PATH_KIND=smooth (default: a smooth, wandering flight) or walk (a random walk, uniform steps
# in [-1, 1]³: sharp turns everywhere, the hard case of the arc-length build). KEYS, SAMPLES,
# REPEAT and DIVISIONS change the run; CHECK=1 fails unless our spacing error is below 1e-9 and
# below three.js's (CI runs a small one so that the benchmark cannot rot).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
kind=${PATH_KIND:-smooth}
keys=${KEYS:-10000}
n=${SAMPLES:-1000000}
repeat=${REPEAT:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Both kinds from the same seeded generator (Park–Miller), written once for both tools.
case $kind in
  smooth)  # Keys along a Lissajous-like curve with a seeded jitter.
    key='const a = i * 0.05;
      k.push([100*Math.cos(a) + 20*Math.cos(3.1*a) + rnd(), 80*Math.sin(1.3*a) + rnd(),
              10*Math.sin(0.7*a) + rnd()]);' ;;
  walk)  # Each key a uniform step in [-1, 1]³ from the previous one.
    key='p = p.map((x) => x + 2 * rnd()); k.push(p);' ;;
  *) echo "e2e_threejs.sh: PATH_KIND must be smooth or walk, not '$kind'" >&2; exit 2 ;;
esac
node -e '
  let seed = 7; const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5;
  const k = []; let p = [0, 0, 0];
  for (let i = 0; i < '"$keys"'; i++) { '"$key"' }
  process.stdout.write(JSON.stringify({keyframes: k, tangents: {strategy: "catmull-rom", alpha: 0.5}}));' > "$tmp/keys.json"
measure() {  # appends "seconds peak_MiB" to the file $1 for the command that follows
  local log=$1
  shift
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$@" >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr"; exit 1; }
  awk '{printf "%s %.0f\n", $1, $2/1024}' "$tmp/time" >> "$log"
}
median() { sort -n -k1,1 "$1" | awk '{a[NR]=$0} END {print a[int((NR+1)/2)]}'; }
fp=("$build/flightpath" plan "$tmp/keys.json" --samples "$n" -o "$tmp/fp.json")
fp_same=("$build/flightpath" plan "$tmp/keys.json" --samples "$n" --fields u,position
  -o "$tmp/fp_same.json")
th=(node tests/node/threejs_spaced.mjs "$tmp/keys.json" "$n")
for ((r = 0; r < repeat; r++)); do  # Alternating, so that both see the same machine.
  measure "$tmp/fp.log" "${fp[@]}"
  measure "$tmp/fp_same.log" "${fp_same[@]}"
  measure "$tmp/stream.log" "${th[@]}" "$tmp/three.json" default stream
  measure "$tmp/array.log" "${th[@]}" "$tmp/three_array.json" default array
done
read -r fp_s fp_mb < <(median "$tmp/fp.log")
read -r fs_s fs_mb < <(median "$tmp/fp_same.log")
read -r st_s st_mb < <(median "$tmp/stream.log")
read -r ar_s ar_mb < <(median "$tmp/array.log")
ref="$build/tests/bench/spacing_reference"
fp_err=$("$ref" "$tmp/keys.json" "$tmp/fp.json")
fs_err=$("$ref" "$tmp/keys.json" "$tmp/fp_same.json")
th_err=$("$ref" "$tmp/keys.json" "$tmp/three.json")
ar_err=$("$ref" "$tmp/keys.json" "$tmp/three_array.json")
mb() { echo $(($(stat -c %s "$1") / 1000000)); }
echo "path $kind, keyframes $keys, samples $n, median of $repeat runs"
printf "%-36s %9s %9s %12s %10s\n" tool seconds peak_MiB spacing_err output_MB
printf "%-36s %9s %9s %12s %10s\n" flightpath "$fp_s" "$fp_mb" "$fp_err" "$(mb "$tmp/fp.json")"
printf "%-36s %9s %9s %12s %10s\n" "flightpath --fields u,position" "$fs_s" "$fs_mb" "$fs_err" \
  "$(mb "$tmp/fp_same.json")"
printf "%-36s %9s %9s %12s %10s\n" "three.js streamed (divisions 200)" "$st_s" "$st_mb" "$th_err" \
  "$(mb "$tmp/three.json")"
printf "%-36s %9s %9s %12s %10s\n" "three.js getSpacedPoints array" "$ar_s" "$ar_mb" "$ar_err" \
  "$(mb "$tmp/three_array.json")"
awk -v a="$st_s" -v g="$ar_s" -v b="$fp_s" -v f="$fs_s" -v c="$th_err" -v d="$fp_err" 'BEGIN {
  printf "ratio: flightpath %.1fx faster than three.js streamed (%.1fx than its array), %.3gx more accurate\n",
    a/b, g/b, c/d
  printf "ratio, the same fields (u, position): %.1fx faster than three.js streamed (%.1fx than its array)\n",
    a/f, g/f}'
if [[ ${CHECK:-0} == 1 ]]; then
  awk -v ours="$fp_err" -v same="$fs_err" -v theirs="$th_err" \
    'BEGIN {exit !(ours < 1e-9 && ours < theirs && same == ours)}' ||
    { echo "FAILED: spacing error $fp_err, $fs_err with --fields (three.js $th_err)"; exit 1; }
fi
: > "$tmp/div.log"
for div in ${DIVISIONS:-2000 20000 200000 2000000 20000000}; do
  : > "$tmp/one.log"
  measure "$tmp/one.log" "${th[@]}" "$tmp/three.json" "$div" stream
  read -r s m < "$tmp/one.log"
  err=$("$ref" "$tmp/keys.json" "$tmp/three.json")
  printf "%-36s %9s %9s %12s\n" "three.js streamed (divisions $div)" "$s" "$m" "$err"
  echo "$div $s $m $err" >> "$tmp/div.log"
done
# three.js's error falls as 1/divisions (its u → t lookup interpolates linearly); from the last
# two runs, the divisions that would reach our error, and the time and memory they would take.
tail -n 2 "$tmp/div.log" | awk -v target="$fp_err" '
  NR == 1 {d1 = $1; s1 = $2; m1 = $3; e1 = $4}
  NR == 2 {d2 = $1; s2 = $2; m2 = $3; e2 = $4
    p = log(e1 / e2) / log(d2 / d1); need = d2 * exp(log(e2 / target) / p)
    secs = s2 + (need - d2) * (s2 - s1) / (d2 - d1); gib = (m2 + (need - d2) * (m2 - m1) / (d2 - d1)) / 1024
    printf "three.js to match %.2g: error ~ divisions^-%.2f, so ~%.2g divisions, ~%.0f s and ~%.0f GiB\n",
      target, p, need, secs, gib}'
