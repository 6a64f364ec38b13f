// node validate_gltf.js FILE.glb: the Khronos glTF-Validator (npm gltf-validator) on one file.
// Prints the issue counts and every message; exits 1 on any error or warning, 0 when clean.
const fs = require('fs');
const validator = require('gltf-validator');
const path = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(path)), {maxIssues: 50})
    .then((report) => {
      const issues = report.issues;
      console.log(`errors ${issues.numErrors} warnings ${issues.numWarnings} infos ${
          issues.numInfos} hints ${issues.numHints}`);
      for (const m of issues.messages) console.log(`${m.severity} ${m.code} ${m.pointer || ''} ${m.message}`);
      process.exit(issues.numErrors > 0 || issues.numWarnings > 0 ? 1 : 0);
    })
    .catch((error) => {
      console.log('validator failed: ' + error);
      process.exit(2);
    });
