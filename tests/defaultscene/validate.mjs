// Runs the Khronos glTF-Validator on one .glb/.gltf file and prints its report summary.
//
//   node tests/defaultscene/validate.mjs scenes/default.glb [--max-warnings N]
//
// Exit status: 0 valid (and at most N warnings when --max-warnings is given), 1 not valid,
// 2 bad usage or unreadable file, 77 the validator is not installed (scripts/install-validator.sh).
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const SKIP = 77;  // CTest's SKIP_RETURN_CODE for this test

function usage(message) {
  console.error(`validate.mjs: ${message}`);
  console.error('usage: node validate.mjs FILE.glb|FILE.gltf [--max-warnings N]');
  process.exit(2);
}

const args = process.argv.slice(2);
let file = null;
let maxWarnings = null;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--max-warnings') {
    const n = Number(args[++i]);
    if (!Number.isInteger(n) || n < 0) usage('--max-warnings needs a non-negative integer');
    maxWarnings = n;
  } else if (file === null) {
    file = args[i];
  } else {
    usage(`unexpected argument '${args[i]}'`);
  }
}
if (file === null) usage('no input file');

let validator;
try {
  validator = (await import('gltf-validator')).default;
} catch (error) {
  console.log(`SKIP: the gltf-validator npm package is not installed next to ${import.meta.url}` +
              ` (${error.code ?? error.message}); run scripts/install-validator.sh`);
  process.exit(SKIP);
}

let data;
try {
  data = await readFile(file);
} catch (error) {
  console.error(`${file}: cannot read: ${error.message}`);
  process.exit(2);
}

const dir = path.dirname(path.resolve(file));
const report = await validator.validateBytes(new Uint8Array(data), {
  uri: path.basename(file),
  maxIssues: 0,            // report every issue, not the first 100
  writeTimestamp: false,
  externalResourceFunction: async (uri) => new Uint8Array(await readFile(path.resolve(dir, decodeURIComponent(uri)))),
}).catch((error) => {
  console.error(`${file}: the validator could not parse it: ${error}`);
  process.exit(1);
});

const issues = report.issues;
const severities = ['error', 'warning', 'info', 'hint'];
console.log(`${file}: glTF-Validator ${report.validatorVersion}: ${issues.numErrors} errors, ` +
            `${issues.numWarnings} warnings, ${issues.numInfos} infos, ${issues.numHints} hints`);
for (const m of issues.messages) {
  console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? m.offset ?? '-'}: ${m.message}`);
}
const info = report.info ?? {};
console.log(`  info: ${info.drawCallCount ?? '?'} draw calls, ${info.totalVertexCount ?? '?'} vertices, ` +
            `${info.totalTriangleCount ?? '?'} triangles, ${info.materialCount ?? '?'} materials, ` +
            `extensions: ${(info.extensionsUsed ?? []).join(', ') || 'none'}`);

if (issues.numErrors > 0) process.exit(1);
if (maxWarnings !== null && issues.numWarnings > maxWarnings) {
  console.error(`${file}: ${issues.numWarnings} warnings, more than the ${maxWarnings} allowed`);
  process.exit(1);
}
process.exit(0);
