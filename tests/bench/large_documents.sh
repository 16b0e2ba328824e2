#!/usr/bin/env bash
# Large valid documents: every command on random walks and smooth paths of growing size, each
# under a 4 GB address-space limit (prlimit --as), with its wall time, peak memory and exit code.
# Usage: tests/bench/large_documents.sh [BUILD_DIR]
#   SIZES (default "100000 300000 1000000"), KINDS (default "walk smooth"), COMMANDS (default
#   every one below), DIGITS (decimals written a coordinate, default 6; 3 makes 10^7 keys fit in
#   the default 256 MiB input limit), TIMEOUT (seconds a run, default 300), KEEP=DIR keeps the
#   documents.
# Documents: the same seeded generator (Park–Miller) and path kinds as e2e_threejs.sh: walk, a
# uniform step in [-1, 1]³ from the previous key; smooth, keys along a Lissajous-like curve with a
# seeded jitter; both with centripetal Catmull–Rom, no timing (plan's default sampling).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
sizes=${SIZES:-100000 300000 1000000}
kinds=${KINDS:-walk smooth}
digits=${DIGITS:-6}
timeout=${TIMEOUT:-300}
commands=${COMMANDS:-plan plan-csv plan-gltf plan-svg validate compare closest}
tmp=${KEEP:-$(mktemp -d)}
mkdir -p "$tmp"
[[ -n ${KEEP:-} ]] || trap 'rm -rf "$tmp"' EXIT
fp=$build/flightpath
generate() {  # generate KIND KEYS FILE
  node -e '
    const [kind, n, digits] = [process.argv[1], +process.argv[2], +process.argv[3]];
    let seed = 7; const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5;
    let p = [0, 0, 0], out = "{\"tangents\":{\"strategy\":\"catmull-rom\",\"alpha\":0.5},\"keyframes\":[";
    const fd = require("fs").openSync(process.argv[4], "w");
    for (let i = 0; i < n; i++) {
      let k;
      if (kind === "walk") { p = p.map((x) => x + 2 * rnd()); k = p; }
      else { const a = i * 0.05;
        k = [100*Math.cos(a) + 20*Math.cos(3.1*a) + rnd(), 80*Math.sin(1.3*a) + rnd(),
             10*Math.sin(0.7*a) + rnd()]; }
      out += (i ? "," : "") + "[" + k.map((x) => x.toFixed(digits)).join(",") + "]";
      if (out.length > 1 << 20) { require("fs").writeSync(fd, out); out = ""; }
    }
    require("fs").writeSync(fd, out + "]}\n"); require("fs").closeSync(fd);' \
    "$1" "$2" "$digits" "$3"
}
args_of() {  # the command line of a row
  case $1 in
    plan) echo "plan $2 -o $tmp/out.json" ;;
    plan-csv) echo "plan $2 --format csv -o $tmp/out.csv" ;;
    plan-gltf) echo "plan $2 --format gltf -o $tmp/out.gltf" ;;
    plan-svg) echo "plan $2 --format svg -o $tmp/out.svg" ;;
    validate) echo "validate $2" ;;
    compare) echo "compare $2" ;;
    closest) echo "closest $2 --point 1,2,3" ;;
    *) echo "large_documents.sh: unknown command '$1'" >&2; exit 2 ;;
  esac
}
printf "%-9s %-7s %9s %9s %8s %9s %5s %6s %s\n" command kind keys input_MB wall_s peak_MiB exit load \
  "stderr (first 100 characters)"
for kind in $kinds; do
  for keys in $sizes; do
    doc=$tmp/$kind-$keys.json
    [[ -s $doc ]] || generate "$kind" "$keys" "$doc"
    mb=$(($(stat -c %s "$doc") / 1000000))
    for cmd in $commands; do
      read -ra argv <<< "$(args_of "$cmd" "$doc")"
      rc=0
      prlimit --as=4294967296 /usr/bin/time -f "%e %M" -o "$tmp/time" \
        timeout "$timeout" "$fp" "${argv[@]}" >/dev/null 2>"$tmp/stderr" || rc=$?
      read -r wall kib < <(tail -n 1 "$tmp/time")
      load=$(cut -d' ' -f1 /proc/loadavg)
      printf "%-9s %-7s %9s %9s %8s %9.0f %5s %6s %s\n" "$cmd" "$kind" "$keys" "$mb" "$wall" \
        "$(echo "$kib / 1024" | bc -l)" "$rc" "$load" "$(grep -v '^Command' "$tmp/stderr" | head -c 100 | tr '\n' ' ')"
    done
  done
done
