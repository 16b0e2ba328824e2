#!/usr/bin/env bash
# The printed JSON Schema and the reader agree: every example (the show's fleets too) is
# accepted by both, every document in tests/data/bad and tests/data/bad_fleet is rejected by
# both (ajv for the schema, `flightpath validate` for the reader, exit code 3).
set -euo pipefail
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$tool" schema > "$tmp/schema.json"
examples=$(ls "$src"/examples/*.json "$src"/examples/show/*.json)
bad=$(ls "$src"/tests/data/bad/*.json "$src"/tests/data/bad_fleet/*.json)
for f in $examples; do "$tool" validate "$f" >/dev/null; done
for f in $bad; do
  set +e
  "$tool" validate "$f" >/dev/null 2>"$tmp/err"
  code=$?
  set -e
  if [ "$code" != 3 ]; then echo "reader accepts (or crashes on) $f: exit $code" >&2; exit 1; fi
  if [ "$(wc -l < "$tmp/err")" != 1 ]; then echo "not one line of error for $f" >&2; exit 1; fi
done
# The schema half needs ajv (tests/node, installed by `npm ci` there); without it the test is
# reported as skipped (ctest SKIP_RETURN_CODE 77), the reader half above having passed.
if [ ! -d "$src/tests/node/node_modules/ajv" ]; then
  echo "SKIPPED: the reader rejects every bad document, but tests/node/node_modules is missing" \
    "(run 'npm ci' in tests/node to check the schema with ajv)"
  exit 77
fi
node "$src/tests/node/schema_check.mjs" "$tmp/schema.json" --valid $examples --invalid $bad
echo "schema and reader agree on $(echo $examples | wc -w) good and $(echo $bad | wc -w) bad documents"
