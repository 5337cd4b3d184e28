// Independent KTX 2.0 read-back for tests: ktx-parse (npm), installed by
// tools/bootstrap.sh into .cache/node. Usage: node ktx_read.mjs FILE.ktx2
// Prints a JSON summary; ktx-parse throws on a malformed container.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const entry = join(here, '..', '.cache', 'node', 'node_modules', 'ktx-parse', 'dist', 'index.mjs');
const { read } = await import(pathToFileURL(entry).href);
const container = read(new Uint8Array(readFileSync(process.argv[2])));
const kv = {};
for (const [k, v] of Object.entries(container.keyValue)) kv[k] = typeof v === 'string' ? v : new TextDecoder().decode(v).replace(/\0$/, '');
const dfd = container.dataFormatDescriptor[0];
console.log(JSON.stringify({
  vkFormat: container.vkFormat,
  pixelWidth: container.pixelWidth,
  pixelHeight: container.pixelHeight,
  faceCount: container.faceCount,
  levelCount: container.levels.length,
  levelBytes: container.levels.map((l) => l.levelData.byteLength),
  colorModel: dfd.colorModel,
  transferFunction: dfd.transferFunction,
  samples: dfd.samples.length,
  keyValue: kv,
}));
