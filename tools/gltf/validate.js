#!/usr/bin/env node
// Runs the Khronos glTF-Validator on every FILE given (.glb or .gltf) and prints a one-line summary per
// file plus every reported issue. Exits 0 only when every file has 0 errors and 0 warnings; 1 when any
// file has an error or a warning; 2 on a usage error or a file that cannot be read or parsed at all.
'use strict';

const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require('gltf-validator');
} catch (error) {
  console.error('validate.js: the gltf-validator package is missing; run `npm ci` in ' + __dirname);
  process.exit(2);
}

const severityNames = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
  const bytes = fs.readFileSync(file);
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: path.basename(file),
    maxIssues: 0,  // report every issue
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
      fs.readFile(resource, (error, data) => (error ? reject(error.toString()) : resolve(new Uint8Array(data))));
    }),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const message of issues.messages) {
    const where = message.pointer ? ` at ${message.pointer}` : (message.offset !== undefined ? ` at byte ${message.offset}` : '');
    console.log(`  ${severityNames[message.severity] || message.severity}: ${message.code}: ${message.message}${where}`);
  }
  return issues.numErrors === 0 && issues.numWarnings === 0;
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate.js FILE...');
    process.exit(2);
  }
  let clean = true;
  for (const file of files) {
    try {
      if (!(await validateFile(file))) clean = false;
    } catch (error) {
      console.error(`${file}: cannot validate: ${error}`);
      process.exit(2);
    }
  }
  process.exit(clean ? 0 : 1);
}

main();
