// The wasm decoder in node against the golden streams (tests/golden): every
// must-decode stream gives its .off mesh exactly (the native decoder's
// output, which the ctest Golden suite pins), every must-fail stream throws
// its error name; the attributes of those with an .attributes file; limits,
// copies, leaks and the header reader.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { createDecoder, defaultLimits, WfcError } from '../../dist/wfc.mjs';
import { attributesDifference, expectedError, meshDifference, parseOff } from '../common/golden.mjs';

const golden = fileURLToPath(new URL('../../../tests/golden/', import.meta.url));
const mustDecode = readdirSync(golden + 'must-decode').filter((f) => f.endsWith('.wfc')).sort();
const mustFail = readdirSync(golden + 'must-fail').filter((f) => f.endsWith('.wfc')).sort();
const withAttributes = mustDecode.filter((f) => existsSync(golden + `must-decode/${f.replace(/\.wfc$/, '.attributes')}`));
const read = (path) => new Uint8Array(readFileSync(golden + path));
const demoStream = new Uint8Array(readFileSync(new URL('../../dist/demo.wfc', import.meta.url)));

const decoder = await createDecoder();

test('the golden folders are there', () => {
  assert.ok(mustDecode.length >= 40, `${mustDecode.length} must-decode streams`);
  assert.ok(mustFail.length >= 50, `${mustFail.length} must-fail streams`);
});

test('every must-decode golden decodes to its mesh, as the native decoder does', () => {
  for (const name of mustDecode) {
    const mesh = decoder.decode(read(`must-decode/${name}`));
    const expected = parseOff(readFileSync(golden + `must-decode/${name.replace(/\.wfc$/, '.off')}`, 'utf8'));
    assert.equal(meshDifference(mesh, expected), null, name);
  }
});

test('every golden with an .attributes file decodes to exactly those attribute bytes; the others to none', () => {
  assert.ok(withAttributes.length >= 3, `${withAttributes.length} goldens with attributes`);
  for (const name of mustDecode) {
    const mesh = decoder.decode(read(`must-decode/${name}`));
    const text = withAttributes.includes(name)
      ? readFileSync(golden + `must-decode/${name.replace(/\.wfc$/, '.attributes')}`, 'utf8') : '';
    assert.equal(attributesDifference(mesh, text), null, name);
  }
  // What attributes-q14 holds (tests/golden/make_golden.cpp): one attribute of each coding.
  const mesh = decoder.decode(read('must-decode/attributes-q14.wfc'));
  assert.deepEqual(mesh.attributes.map((a) => [a.name, a.kind, a.type, a.components, a.values.constructor.name]), [
    ['normal', 'normal', 'float32', 3, 'Float32Array'],
    ['texcoord', 'texcoord', 'float32', 2, 'Float32Array'],
    ['color', 'color', 'uint8', 4, 'Uint8Array'],
    ['label', 'generic', 'int16', 1, 'Int16Array'],
    ['weight', 'generic', 'float32', 1, 'Float32Array'],
  ]);
});

test('every must-fail golden throws a WfcError with its error name', () => {
  for (const name of mustFail) {
    assert.throws(() => decoder.decode(read(`must-fail/${name}`)), (e) => {
      assert.ok(e instanceof WfcError, `${name}: ${e}`);
      assert.ok(e instanceof Error);
      assert.equal(e.code, expectedError(name), `${name}: ${e.message}`);
      return true;
    }, name);
  }
});

test('info reads the header the decode agrees with', () => {
  const versions = new Set();
  for (const name of mustDecode) {
    const bytes = read(`must-decode/${name}`);
    const info = decoder.info(bytes);
    const mesh = decoder.decode(bytes);
    assert.equal(info.vertexCount, mesh.vertexCount, name);
    assert.equal(info.triangleCount, mesh.triangleCount, name);
    assert.equal(info.totalBytes, bytes.length, name);
    assert.equal(info.streams.length, 6);
    const streamBytes = info.streams.reduce((s, x) => s + x.storedBytes, 0) + info.attributes.reduce((s, a) => s + a.bytes, 0);
    assert.equal(info.headerBytes + streamBytes, bytes.length, name);
    // The attributes as the decode gives them, without values.
    assert.deepEqual(info.attributes.map(({ name: n, kind, type, components }) => ({ name: n, kind, type, components })),
      mesh.attributes.map(({ name: n, kind, type, components }) => ({ name: n, kind, type, components })), name);
    for (const a of info.attributes) {
      assert.ok(['raw', 'grid', 'integer', 'octahedral'].includes(a.coding), `${name}: ${a.name}: coding ${a.coding}`);
      assert.equal(Object.hasOwn(a, 'values'), false);
    }
    versions.add(info.formatVersion);
  }
  versions.add(decoder.info(demoStream).formatVersion);
  assert.equal(versions.size, 1, 'the goldens and the demo stream are of one format version');
  // attributes-q14: an attribute of each coding (make_golden.cpp), at the default bits.
  assert.deepEqual(decoder.info(read('must-decode/attributes-q14.wfc')).attributes.map((a) => [a.name, a.coding, a.bits]), [
    ['normal', 'octahedral', 8], ['texcoord', 'grid', 10], ['color', 'integer', 0], ['label', 'integer', 0], ['weight', 'raw', 0],
  ]);
  assert.deepEqual(decoder.info(read('must-decode/tetrahedron-q14.wfc')).attributes, []);
  assert.throws(() => decoder.info(read('must-fail/bad_magic.wfc')), { code: 'bad_magic' });
  assert.throws(() => decoder.info(read('must-fail/checksum_mismatch-header.wfc')), { code: 'checksum_mismatch' });
});

test('small limits from JS refuse a valid stream with limit_exceeded', () => {
  const bytes = read('must-decode/csaszar-torus-q14.wfc');
  const info = decoder.info(bytes);
  const cases = {
    maxVertices: info.vertexCount - 1,
    maxTriangles: info.triangleCount - 1,
    maxEdges: info.edgeCount - 1,
    maxMemoryBytes: 1024,
    maxCandidates: 1,
  };
  for (const [key, value] of Object.entries(cases)) {
    assert.throws(() => decoder.decode(bytes, { limits: { [key]: value } }), { code: 'limit_exceeded' }, key);
  }
  // At the counts themselves it decodes.
  const mesh = decoder.decode(bytes, { limits: { maxVertices: info.vertexCount, maxTriangles: info.triangleCount, maxEdges: info.edgeCount } });
  assert.equal(mesh.triangleCount, info.triangleCount);
  // A decoder created with limits keeps them.
  return createDecoder({ limits: { maxVertices: 3 } }).then((small) => {
    assert.equal(small.limits.maxVertices, 3);
    assert.throws(() => small.decode(bytes), { code: 'limit_exceeded' });
    assert.equal(small.decode(read('must-decode/triangle-q14.wfc')).triangleCount, 1);
  });
});

test('the default limits are below the native ones and refuse the limit goldens', () => {
  assert.ok(defaultLimits.maxVertices < 2 ** 28 && defaultLimits.maxEdges < 2 ** 29 && defaultLimits.maxTriangles < 2 ** 29);
  assert.deepEqual(decoder.limits, defaultLimits);
  for (const name of mustFail.filter((f) => f.startsWith('limit_exceeded-'))) {
    assert.throws(() => decoder.decode(read(`must-fail/${name}`)), { code: 'limit_exceeded' }, name);
  }
  assert.throws(() => decoder.decode(demoStream, { limits: { maxVerticesTypo: 1 } }), TypeError);
  assert.throws(() => decoder.decode(demoStream, { limits: { maxVertices: -1 } }), TypeError);
});

test('the arrays are copies owned by JS, not views into the wasm heap', () => {
  const a = decoder.decode(demoStream);
  assert.equal(a.positions.byteOffset, 0);
  assert.equal(a.positions.buffer.byteLength, a.positions.byteLength);
  assert.equal(a.indices.buffer.byteLength, a.indices.byteLength);
  assert.notEqual(a.positions.buffer.byteLength, decoder.memoryBytes());
  assert.ok(a.attributes.length > 0, 'the demo stream has attributes');
  for (const { values } of [...a.attributes, ...decoder.decode(read('must-decode/attributes-q14.wfc')).attributes]) {
    assert.equal(values.byteOffset, 0);
    assert.equal(values.buffer.byteLength, values.byteLength);
  }
  const before = a.positions.slice();
  const attributesBefore = a.attributes.map((x) => x.values.slice());
  decoder.decode(read('must-decode/tetrahedron-q14.wfc'));
  decoder.decode(read('must-decode/attributes-lossless.wfc'));
  assert.deepEqual(a.positions, before, 'a later decode leaves earlier arrays alone');
  assert.deepEqual(a.attributes.map((x) => x.values), attributesBefore, 'and earlier attributes');
});

test('input may be a Uint8Array, a subarray, an ArrayBuffer or a DataView', () => {
  const expected = decoder.decode(demoStream);
  const padded = new Uint8Array(demoStream.length + 7);
  padded.set(demoStream, 3);
  for (const input of [demoStream, padded.subarray(3, 3 + demoStream.length), demoStream.slice().buffer,
    new DataView(padded.buffer, 3, demoStream.length)]) {
    assert.deepEqual(decoder.decode(input).indices, expected.indices);
  }
  assert.throws(() => decoder.decode('not bytes'), TypeError);
  assert.throws(() => decoder.decode(new Uint8Array(0)), { code: 'truncated' });
});

test('no leak: malloc holds the same bytes after 1000 decodes and failures', () => {
  // The demo stream (normals and colours) and attributes-q14 (every coding) take the attribute paths.
  const ok = demoStream;
  const bad = read('must-fail/corrupt_stream-vertex-stream-of-another-mesh.wfc');
  const attributes = read('must-decode/attributes-q14.wfc');
  decoder.decode(ok);
  const before = decoder.heapBytes();
  for (let i = 0; i < 1000; ++i) {
    decoder.decode(ok);
    assert.throws(() => decoder.decode(bad));
    decoder.info(ok);
    decoder.decode(attributes);
    decoder.info(attributes);
  }
  const after = decoder.heapBytes();
  console.log(`# leak check: malloc'd bytes ${before} before, ${after} after 2000 decodes + 1000 failures + 2000 infos; wasm memory ${decoder.memoryBytes()} bytes`);
  assert.equal(after, before);
});

test('the decoder loads from wasmBinary and from a compiled module too', async () => {
  const bytes = readFileSync(new URL('../../dist/wfc.wasm', import.meta.url));
  const a = await createDecoder({ wasmBinary: bytes });
  const b = await createDecoder({ wasmModule: decoder.wasmModule });
  assert.deepEqual(a.decode(demoStream).positions, b.decode(demoStream).positions);
});
