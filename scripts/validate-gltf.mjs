#!/usr/bin/env node
// SPDX-License-Identifier: GPL-3.0-or-later
// Validates glTF 2.0 files with the Khronos glTF-Validator (npm package gltf-validator).
//   node scripts/validate-gltf.mjs FILE.gltf|FILE.glb...
// Exit 0: no errors and no warnings (infos are printed); 1: errors, warnings or an unreadable file;
// 77: gltf-validator not installed (CTest's skip code). The module is looked up in
// $MORPHKIT_NPM_DIR/node_modules (default build/npm, e.g. `npm install --prefix build/npm
// gltf-validator`), then by Node's usual resolution.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const npmDir = process.env.MORPHKIT_NPM_DIR || 'build/npm';
let validator;
for (const base of [path.resolve(npmDir, 'node_modules'), import.meta.url]) {
  try {
    const require = createRequire(base.startsWith('file:') ? base : base + '/');
    validator = require('gltf-validator');
    break;
  } catch {
    // try the next location
  }
}
if (!validator) {
  console.log(`validate-gltf: gltf-validator not found (npm install --prefix ${npmDir} gltf-validator): skipped`);
  process.exit(77);
}
const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: validate-gltf.mjs FILE.gltf|FILE.glb...');
  process.exit(2);
}
let failed = false;
for (const file of files) {
  try {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      externalResourceFunction: (uri) =>
        readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
    for (const m of i.messages) console.log(`  ${['error', 'warning', 'info', 'hint'][m.severity] || 'note'} ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (i.numErrors > 0 || i.numWarnings > 0) failed = true;
  } catch (e) {
    console.error(`${file}: ${e.message || e}`);
    failed = true;
  }
}
process.exit(failed ? 1 : 0);
