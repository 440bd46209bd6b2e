// Runs Khronos' glTF validator on each file given; exits 1 if any has errors.
// usage: node validate_gltf.js VALIDATOR_MODULE_DIR FILE...
const fs = require('fs');
const validator = require(process.argv[2]);
(async () => {
  let failed = false;
  for (const file of process.argv.slice(3)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    const n = report.issues.numErrors;
    console.log(`${file}: ${n} errors, ${report.issues.numWarnings} warnings`);
    if (n > 0) {
      failed = true;
      for (const m of report.issues.messages) if (m.severity === 0) console.log(`  ${m.code}: ${m.message} ${m.pointer || ''}`);
    }
  }
  process.exit(failed ? 1 : 0);
})().catch((e) => { console.error(e); process.exit(1); });
