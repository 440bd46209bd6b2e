#!/usr/bin/env node
// Validates glTF/GLB files with the Khronos glTF-Validator (npm gltf-validator, a library with
// no CLI). Prints the issue counts and every error; exits 1 if any file has an error.
// Usage: node tools/validate_gltf.js FILE.glb [FILE.glb ...]
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, { maxIssues: 1000 });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages) {
    if (m.severity === 0) console.log(`  error ${m.code}: ${m.message} (${m.pointer || ''})`);
    else if (m.severity === 1) console.log(`  warning ${m.code}: ${m.message} (${m.pointer || ''})`);
  }
  return i.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (!files.length) {
    console.error('usage: validate_gltf.js FILE.glb...');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) {
    try {
      errors += await validate(f);
    } catch (e) {
      console.error(`${f}: ${e.message || e}`);
      errors += 1;
    }
  }
  process.exit(errors ? 1 : 0);
})();
