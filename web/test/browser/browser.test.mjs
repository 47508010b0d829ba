// The decoder in headless Chromium: a sample of the goldens on the main
// thread, the worker pool and WFCLoader, and the demo page drawn (a
// screenshot that is not a blank canvas). Skipped when there is no Chromium,
// unless WFC_WEB_REQUIRE_BROWSER=1 (web/ci.sh), which makes that a failure.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, writeFileSync, mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { startServer } from '../../tools/serve.mjs';
import { haveChromium, launchChromium, openPage } from './chromium.mjs';

const required = process.env.WFC_WEB_REQUIRE_BROWSER === '1';
const skip = !haveChromium() && !required ? 'no Chromium at /usr/bin/chromium (apt-get install chromium)' : false;
const golden = fileURLToPath(new URL('../../../tests/golden/', import.meta.url));
const list = (dir) => readdirSync(golden + dir).filter((f) => f.endsWith('.wfc')).sort();
// Every third must-decode stream, every one with attributes, and every fourth
// must-fail one, so that each input mesh, each mode, each attribute coding and
// each error name family shows up.
const hasAttributes = (name) => existsSync(golden + `must-decode/${name.replace(/\.wfc$/, '.attributes')}`);
const decodeSample = list('must-decode').filter((name, i) => i % 3 === 0 || hasAttributes(name));
const attributeSample = decodeSample.filter(hasAttributes);
const failSample = list('must-fail').filter((_, i) => i % 4 === 0);

let server;
let browser;
const errors = [];

before(async () => {
  if (skip) return;
  server = await startServer();
  browser = await launchChromium();
});
after(async () => {
  if (browser) await browser.close();
  if (server) server.server.close();
});

test('a sample of the goldens decodes in Chromium as in node (attributes too), must-fail ones throw their names', { skip }, async () => {
  const page = await openPage(browser, `${server.url}/test/browser/blank.html`, errors);
  const result = await page.evaluate(async (decodeSample, failSample, attributeSample) => {
    const { createDecoder, WfcError } = await import('/dist/wfc.mjs');
    const { parseOff, meshDifference, attributesDifference, expectedError } = await import('/test/common/golden.mjs');
    const decoder = await createDecoder();
    const bytes = async (path) => new Uint8Array(await (await fetch(path)).arrayBuffer());
    const problems = [];
    for (const name of decodeSample) {
      const mesh = decoder.decode(await bytes(`/golden/must-decode/${name}`));
      const off = await (await fetch(`/golden/must-decode/${name.replace(/\.wfc$/, '.off')}`)).text();
      const diff = meshDifference(mesh, parseOff(off));
      if (diff) problems.push(`${name}: ${diff}`);
      const text = attributeSample.includes(name)
        ? await (await fetch(`/golden/must-decode/${name.replace(/\.wfc$/, '.attributes')}`)).text() : '';
      const attributeDiff = attributesDifference(mesh, text);
      if (attributeDiff) problems.push(`${name}: ${attributeDiff}`);
    }
    for (const name of failSample) {
      try {
        decoder.decode(await bytes(`/golden/must-fail/${name}`));
        problems.push(`${name}: decoded`);
      } catch (e) {
        if (!(e instanceof WfcError) || e.code !== expectedError(name)) problems.push(`${name}: ${e}`);
      }
    }
    return { problems, decoded: decodeSample.length, failed: failSample.length, agent: navigator.userAgent };
  }, decodeSample, failSample, attributeSample);
  assert.deepEqual(result.problems, []);
  assert.ok(result.decoded >= 10 && result.failed >= 10);
  assert.ok(attributeSample.length >= 3, `${attributeSample.length} goldens with attributes`);
  await page.close();
});

test('WFCLoader decodes on workers to the main thread\'s mesh; errors arrive as WfcError', { skip }, async () => {
  const page = await openPage(browser, `${server.url}/test/browser/blank.html`, errors);
  const result = await page.evaluate(async () => {
    const { createDecoder, DecoderPool } = await import('/dist/wfc.mjs');
    const { WFCLoader } = await import('/src/WFCLoader.js');
    const THREE = await import('three');
    const bytes = new Uint8Array(await (await fetch('/dist/demo.wfc')).arrayBuffer());
    const direct = (await createDecoder()).decode(bytes);
    const loader = new WFCLoader().setWorkerLimit(2);
    const geometry = await new Promise((ok, fail) => loader.load('/dist/demo.wfc', ok, undefined, fail));
    const same = (a, b) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
    const out = {
      isGeometry: geometry instanceof THREE.BufferGeometry,
      positionsSame: same(geometry.getAttribute('position').array, direct.positions),
      indicesSame: same(geometry.getIndex().array, direct.indices),
      itemSize: geometry.getAttribute('position').itemSize,
    };
    // Several at once spread over the workers.
    const many = await Promise.all([1, 2, 3, 4, 5].map(() => loader.decodeGeometry(bytes.slice().buffer)));
    out.manyTriangles = many.map((g) => g.getIndex().count / 3);
    try {
      await loader.decodeGeometry(await (await fetch('/golden/must-fail/checksum_mismatch-header.wfc')).arrayBuffer());
      out.errorCode = 'none';
    } catch (e) {
      out.errorCode = e.code;
      out.errorName = e.name;
    }
    // The pool transfers its results: the worker keeps nothing.
    const pool = new DecoderPool({ workerLimit: 1 });
    const input = bytes.slice();
    const pooled = await pool.decode(input, { transferInput: true });
    out.inputDetached = input.byteLength === 0;
    out.pooledSame = same(pooled.indices, direct.indices);
    out.limitCode = await pool.decode(bytes, { limits: { maxVertices: 10 } }).then(() => 'none', (e) => e.code);
    pool.dispose();
    loader.dispose();
    out.triangles = direct.triangleCount;
    return out;
  });
  assert.deepEqual(result, {
    isGeometry: true, positionsSame: true, indicesSame: true, itemSize: 3,
    manyTriangles: Array(5).fill(result.triangles), errorCode: 'checksum_mismatch', errorName: 'WfcError',
    inputDetached: true, pooledSame: true, limitCode: 'limit_exceeded', triangles: result.triangles,
  });
  await page.close();
});

test('WFCLoader puts attributes-q14\'s attributes on the geometry; the pool returns them transferred', { skip }, async () => {
  const page = await openPage(browser, `${server.url}/test/browser/blank.html`, errors);
  const result = await page.evaluate(async () => {
    const { createDecoder, DecoderPool } = await import('/dist/wfc.mjs');
    const { WFCLoader } = await import('/src/WFCLoader.js');
    const url = '/golden/must-decode/attributes-q14.wfc';
    const bytes = new Uint8Array(await (await fetch(url)).arrayBuffer());
    const direct = (await createDecoder()).decode(bytes);
    const same = (a, b) => a.constructor === b.constructor && a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
    const loader = new WFCLoader().setWorkerLimit(1);
    const geometry = await new Promise((ok, fail) => loader.load(url, ok, undefined, fail));
    loader.dispose();
    const byName = Object.fromEntries(direct.attributes.map((a) => [a.name, a.values]));
    const attributes = {};
    for (const [name, a] of Object.entries(geometry.attributes)) {
      attributes[name] = { itemSize: a.itemSize, normalized: a.normalized, array: a.array.constructor.name, count: a.count };
    }
    const out = {
      attributes,
      normalSame: same(geometry.getAttribute('normal').array, byName.normal),
      uvSame: same(geometry.getAttribute('uv').array, byName.texcoord),
      colorSame: same(geometry.getAttribute('color').array, byName.color),
      labelSame: same(geometry.getAttribute('label').array, byName.label),
      weightSame: same(geometry.getAttribute('weight').array, byName.weight),
      // A normalized uint8 colour reads back in 0..1 (vertex 1: 00 00 ff 80).
      color1: [0, 1, 2, 3].map((c) => geometry.getAttribute('color').getComponent(1, c)),
      mapping: geometry.userData.wfc.attributes.map((a) => `${a.name}->${a.attribute}`),
    };
    const pool = new DecoderPool({ workerLimit: 1 });
    const pooled = await pool.decode(bytes);
    const info = await pool.info(bytes);
    pool.dispose();
    out.pooled = pooled.attributes.map((a, i) => `${a.name} ${a.kind} ${a.type} ${a.components} ${same(a.values, direct.attributes[i].values)}`);
    out.pooledOwnBuffers = pooled.attributes.every((a) => a.values.byteOffset === 0 && a.values.buffer.byteLength === a.values.byteLength);
    out.info = info.attributes.map((a) => `${a.name} ${a.coding}`);
    return out;
  });
  const count = 5;  // attributes-q14: Fig. 9's two tetrahedra, 5 vertices
  assert.deepEqual(result, {
    attributes: {
      position: { itemSize: 3, normalized: false, array: 'Float32Array', count },
      normal: { itemSize: 3, normalized: false, array: 'Float32Array', count },
      uv: { itemSize: 2, normalized: false, array: 'Float32Array', count },
      color: { itemSize: 4, normalized: true, array: 'Uint8Array', count },
      label: { itemSize: 1, normalized: false, array: 'Int16Array', count },
      weight: { itemSize: 1, normalized: false, array: 'Float32Array', count },
    },
    normalSame: true, uvSame: true, colorSame: true, labelSame: true, weightSame: true,
    color1: [0, 0, 1, 128 / 255],
    mapping: ['normal->normal', 'texcoord->uv', 'color->color', 'label->label', 'weight->weight'],
    pooled: ['normal normal float32 3 true', 'texcoord texcoord float32 2 true', 'color color uint8 4 true',
      'label generic int16 1 true', 'weight generic float32 1 true'],
    pooledOwnBuffers: true,
    info: ['normal octahedral', 'texcoord grid', 'color integer', 'label integer', 'weight raw'],
  });
  await page.close();
});

test('GLTFLoader with GLTFWfcExtension decodes a WFC_mesh_compression primitive on the workers', { skip }, async () => {
  const page = await openPage(browser, `${server.url}/test/browser/blank.html`, errors);
  const result = await page.evaluate(async () => {
    const { createDecoder } = await import('/dist/wfc.mjs');
    const { WFCLoader } = await import('/src/WFCLoader.js');
    const { GLTFWfcExtension } = await import('/src/GLTFWfcExtension.js');
    const { GLTFLoader } = await import('/node_modules/three/examples/jsm/loaders/GLTFLoader.js');
    const { compressedAsset } = await import('/test/common/gltf_asset.mjs');
    const stream = new Uint8Array(await (await fetch('/golden/must-decode/attributes-q14.wfc')).arrayBuffer());
    const direct = (await createDecoder()).decode(stream);
    const wfcLoader = new WFCLoader().setWorkerLimit(1);
    const loader = new GLTFLoader().register((parser) => new GLTFWfcExtension(parser, wfcLoader));
    const gltf = await loader.parseAsync(compressedAsset(direct, stream), '');
    const broken = stream.slice();
    broken[broken.length - 9] ^= 0x40;
    const error = await loader.parseAsync(compressedAsset(direct, stream, { bin: broken }), '').then(() => null, (e) => e.code);
    wfcLoader.dispose();
    let geometry = null;
    gltf.scene.traverse((o) => { if (o.isMesh) geometry = o.geometry; });
    const same = (a, b) => a.constructor === b.constructor && a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
    return {
      index: same(geometry.index.array, direct.indices),
      position: same(geometry.getAttribute('position').array, direct.positions),
      attributes: ['normal', 'uv', 'color', '_label', '_weight'].map((name, i) =>
        `${name} ${same(geometry.getAttribute(name).array, direct.attributes[i].values)}`),
      error,
    };
  });
  assert.deepEqual(result, {
    index: true, position: true,
    attributes: ['normal true', 'uv true', 'color true', '_label true', '_weight true'],
    error: 'checksum_mismatch',
  });
  await page.close();
});

test('the demo page draws the mesh (the screenshot is not a blank canvas)', { skip }, async () => {
  const page = await openPage(browser, `${server.url}/demo/`, errors);
  await page.waitForFunction(() => window.wfcDemo && (window.wfcDemo.error || window.wfcDemo.frames > 5), { timeout: 60000 });
  const demo = await page.evaluate(() => ({ ...window.wfcDemo, stats: document.getElementById('stats').textContent }));
  assert.equal(demo.error, null);
  assert.ok(demo.triangles > 1000, `${demo.triangles} triangles`);
  assert.deepEqual(demo.attributes, ['normal', 'color'], 'the demo stream\'s normals and colours shade it');
  assert.match(demo.stats, /bytes, .* triangles\ndecode [0-9.]+ ms/);
  const png = await page.screenshot({ type: 'png' });
  const out = fileURLToPath(new URL('../../build/', import.meta.url));
  mkdirSync(out, { recursive: true });
  writeFileSync(out + 'demo-screenshot.png', png);
  // Count the pixels of the canvas's middle that differ from the background.
  const counts = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const w = img.width, h = img.height;
    const data = ctx.getImageData(w / 4, h / 4, w / 2, h / 2).data;
    let differ = 0, shades = new Set();
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - 0x1d) + Math.abs(g - 0x21) + Math.abs(b - 0x26) > 24) differ++;
      shades.add(r >> 3 << 10 | g >> 3 << 5 | b >> 3);
    }
    return { differ, total: data.length / 4, shades: shades.size };
  }, png.toString('base64'));
  console.log(`# demo screenshot: ${counts.differ} of ${counts.total} central pixels drawn, ${counts.shades} shades (web/build/demo-screenshot.png)`);
  assert.ok(counts.differ > counts.total * 0.05, `only ${counts.differ} of ${counts.total} pixels differ from the background`);
  assert.ok(counts.shades > 20, `only ${counts.shades} shades: flat, not a lit mesh`);
  await page.close();
});

test('no page errors', { skip }, () => {
  assert.deepEqual(errors, []);
});
