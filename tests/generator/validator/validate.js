// Validates glTF / GLB files with the Khronos glTF-Validator.
// Usage: node validate.js FILE...   Prints one summary line per file (and every error),
// exits 1 when any file has an error or cannot be validated.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validateFile(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      fs.promises.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const message of issues.messages) {
    if (message.severity === 0 || message.severity === 1)
      console.log(`  ${message.severity === 0 ? 'error' : 'warning'} ${message.code} at ${message.pointer}: ${message.message}`);
  }
  return issues.numErrors;
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate.js FILE...');
    process.exit(2);
  }
  let failed = 0;
  for (const file of files) {
    try {
      if (await validateFile(file) > 0) failed++;
    } catch (error) {
      console.log(`${file}: cannot be validated: ${error}`);
      failed++;
    }
  }
  process.exit(failed > 0 ? 1 : 0);
}

main();
