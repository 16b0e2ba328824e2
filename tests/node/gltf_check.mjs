// Validates glTF/GLB files with the Khronos glTF-Validator; exits 1 on any error or warning.
// Usage: node gltf_check.mjs FILE...
import fs from "node:fs";
import validator from "gltf-validator";

let failures = 0;
for (const file of process.argv.slice(2)) {
  const data = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(data, { uri: file, maxIssues: 100 });
  const { numErrors, numWarnings, numInfos } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  for (const m of report.issues.messages)
    if (m.severity <= 1) console.log(`  ${m.code} ${m.pointer ?? ""}: ${m.message}`);
  if (numErrors || numWarnings) failures++;
}
process.exit(failures ? 1 : 0);
