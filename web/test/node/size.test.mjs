// The decoder's download: gzipped dist/wfc.wasm + dist/wfc.mjs (glue and API)
// is no larger than Draco's decoder, draco3d's draco_decoder.wasm + its glue.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const gz = (path) => gzipSync(readFileSync(new URL(path, import.meta.url)), { level: 9 }).length;

test('gzipped wasm + glue is no larger than draco3d\'s decoder', () => {
  const wfc = gz('../../dist/wfc.wasm') + gz('../../dist/wfc.mjs');
  const draco = gz('../../node_modules/draco3d/draco_decoder.wasm') + gz('../../node_modules/draco3d/draco_decoder_nodejs.js');
  console.log(`# gzip -9: wfc ${wfc} bytes (wasm + mjs), draco3d ${draco} bytes (wasm + glue)`);
  assert.ok(wfc <= draco, `wfc ${wfc} > Draco ${draco}`);
});
