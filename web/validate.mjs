// Validate glTF files with the Khronos glTF validator: prints each file's issue counts and its errors as JSON
// lines, and exits 1 if any file has an error. Usage: node web/validate.mjs FILE.glb [...]
import fs from "node:fs";
import path from "node:path";
import validator from "gltf-validator";

let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file), maxIssues: 100,
  });
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  console.log(JSON.stringify({
    file, errors: report.issues.numErrors, warnings: report.issues.numWarnings, infos: report.issues.numInfos,
    hints: report.issues.numHints, messages: report.issues.messages.map((m) => `${m.code} ${m.pointer ?? ""} ${m.message}`),
  }));
  if (errors.length) failed = true;
}
process.exit(failed ? 1 : 0);
