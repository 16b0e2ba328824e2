// Validates documents against flightpath's input schema with ajv (JSON Schema 2020-12).
// Usage: node schema_check.mjs SCHEMA --valid FILE... --invalid FILE...
// Exits 1 when a --valid document is rejected or an --invalid one accepted.
import fs from "node:fs";
import Ajv2020 from "ajv/dist/2020.js";

const args = process.argv.slice(2);
const schema = JSON.parse(fs.readFileSync(args.shift(), "utf8"));
// strictRequired is off: "not": {"required": ["count", "spacing"]} forbids giving both.
const ajv = new Ajv2020({ strict: true, strictRequired: false });
const validate = ajv.compile(schema);
let mode = null;
let failures = 0;
let checked = 0;
for (const arg of args) {
  if (arg === "--valid" || arg === "--invalid") {
    mode = arg;
    continue;
  }
  const doc = JSON.parse(fs.readFileSync(arg, "utf8"));
  const ok = validate(doc);
  checked++;
  if (mode === "--valid" && !ok) {
    failures++;
    console.error(`schema rejects valid ${arg}: ${ajv.errorsText(validate.errors)}`);
  } else if (mode === "--invalid" && ok) {
    failures++;
    console.error(`schema accepts invalid ${arg}`);
  }
}
console.log(`${checked} documents checked, ${failures} failures`);
process.exit(failures ? 1 : 0);
