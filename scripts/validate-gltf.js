#!/usr/bin/env node
// Validates glTF files with the Khronos glTF-Validator (npm `gltf-validator`, installed by
// scripts/install-deps.sh into .tools/). Prints one JSON line per file with its counts and
// first messages; exits 1 when any file has an error.
// Usage: node scripts/validate-gltf.js FILE.glb|FILE.gltf ...
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(__dirname, '..', '.tools', 'node_modules', 'gltf-validator'));

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 20,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
        fs.readFile(resource, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
      }),
  });
  const issues = report.issues;
  return {
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    messages: issues.messages.slice(0, 10).map((m) => `${m.code} ${m.pointer || ''}: ${m.message}`),
    attributes: (report.info && report.info.resources || []).length,
  };
}

(async () => {
  let failed = false;
  for (const file of process.argv.slice(2)) {
    const result = await validate(file);
    console.log(JSON.stringify(result));
    failed = failed || result.errors > 0;
  }
  process.exit(failed ? 1 : 0);
})().catch((e) => {
  console.error(`validate-gltf: ${e}`);
  process.exit(2);
});
