#!/usr/bin/env bash
# A reader that leaves early: the tool ends with exit 4 and one error line, not by SIGPIPE
# (exit 141, silent). The output is far larger than a pipe's buffer, so the write must fail.
set -uo pipefail
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect_closed_pipe() {
  local name=$1
  shift
  "$tool" "$@" 2>"$tmp/err" | head -c 10 >/dev/null
  local code=${PIPESTATUS[0]}
  local lines
  lines=$(wc -l <"$tmp/err")
  if [[ $code -ne 4 || $lines -ne 1 ]] || ! grep -q '^flightpath: error: <stdout>: ' "$tmp/err"; then
    echo "$name: exit $code, stderr: $(cat "$tmp/err")"
    fail=1
  fi
}
expect_closed_pipe plan plan "$src/examples/seed_piecewise_1.json" --samples 200000
# 80 parallel paths 1 mm apart: a report of every pair within, well over a pipe's 64 KiB.
{
  printf '{"fleet": {"paths": ['
  for i in $(seq 0 79); do
    [[ $i -gt 0 ]] && printf ','
    printf '{"id": "p%d", "keyframes": [{"position": [0.%03d, 0, 5], "time": 0}, ' "$i" "$i"
    printf '{"position": [0.%03d, 5, 5], "time": 10}]}' "$i"
  done
  printf ']}}'
} >"$tmp/crowd.json"
expect_closed_pipe check check "$tmp/crowd.json" --format json
expect_closed_pipe fleet plan "$src/examples/show/show.json"
expect_closed_pipe csv plan "$src/examples/camera_timed.json" --format csv --fps 20000
[[ $fail -eq 0 ]] && echo "closed pipes end with exit 4 and one line"
exit $fail
