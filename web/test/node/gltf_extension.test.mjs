// GLTFWfcExtension under three's GLTFLoader in node: GLB files made here
// byte by byte around the must-decode goldens' wfc streams, decoded by the
// node decoder standing in for the worker pool (browser only); the browser
// test runs the real pool. Checks the geometry against the decoder's own
// output and each rule of format-spec/gltf-extension.md 3 and 4.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { createDecoder } from '../../dist/wfc.mjs';
import { loaderDecodingWith } from '../common/node_pool.mjs';
import { GLTFWfcExtension, WFC_MESH_COMPRESSION } from '../../src/GLTFWfcExtension.js';
import { compressedAsset as assetOf, kGoldenAttributes } from '../common/gltf_asset.mjs';

const decoder = await createDecoder();
const golden = new URL('../../../tests/golden/must-decode/', import.meta.url);
const streamOf = (name) => new Uint8Array(readFileSync(new URL(name, golden)));

const wfcLoader = () => loaderDecodingWith((b) => decoder.decode(b), (b) => decoder.info(b));

const compressedAsset = (stream, options) => assetOf(decoder.decode(stream), stream, options);

async function load(asset) {
  const loader = new GLTFLoader().register((parser) => new GLTFWfcExtension(parser, wfcLoader()));
  const gltf = await loader.parseAsync(asset, '');
  let found = null;
  gltf.scene.traverse((o) => { if (o.isMesh && !found) found = o; });
  return found.geometry;
}

function assertDecodedAs(geometry, stream) {
  const mesh = decoder.decode(stream);
  assert.deepEqual(Array.from(geometry.index.array), Array.from(mesh.indices));
  assert.deepEqual(geometry.getAttribute('position').array, mesh.positions);
  return mesh;
}

test('WFC_mesh_compression: a GLB primitive decodes to the stream\'s mesh and attributes, in glTF\'s names', async () => {
  const stream = streamOf('attributes-q14.wfc');
  const geometry = await load(compressedAsset(stream));
  const mesh = assertDecodedAs(geometry, stream);
  assert.deepEqual(geometry.getAttribute('normal').array, mesh.attributes[0].values);
  assert.deepEqual(geometry.getAttribute('uv').array, mesh.attributes[1].values);
  assert.deepEqual(geometry.getAttribute('color').array, mesh.attributes[2].values);
  assert.equal(geometry.getAttribute('color').normalized, true);
  assert.deepEqual(geometry.getAttribute('_label').array, mesh.attributes[3].values);
  assert.deepEqual(geometry.getAttribute('_weight').array, mesh.attributes[4].values);
});

test('WFC_mesh_compression: the fallback\'s data is never read', async () => {
  const stream = streamOf('attributes-q14.wfc');
  const mesh = decoder.decode(stream);
  // Every accessor gets a fallback view of zeros after the stream.
  const floats = 3 * mesh.vertexCount * 4, indexBytes = 12 * mesh.triangleCount;
  const at = stream.length + (4 - (stream.length % 4)) % 4;
  const bin = new Uint8Array(at + Math.max(floats, indexBytes));
  bin.set(stream);
  const asset = compressedAsset(stream, { bin, edit(json) {
    json.extensionsRequired = undefined;
    json.bufferViews.push({ buffer: 0, byteOffset: at, byteLength: bin.length - at });
    for (const a of json.accessors) a.bufferView = 1;
  } });
  const geometry = await load(asset);
  assertDecodedAs(geometry, stream);
  assert.deepEqual(geometry.getAttribute('normal').array, mesh.attributes[0].values);
});

test('WFC_mesh_compression: unsigned short indices', async () => {
  const stream = streamOf('tetrahedron-q14.wfc');
  const geometry = await load(compressedAsset(stream, { attributes: [], indexType: 5123 }));
  assert.ok(geometry.index.array instanceof Uint16Array);
  assertDecodedAs(geometry, stream);
});

test('WFC_mesh_compression: morph targets need a stream that keeps the vertex order', async () => {
  const withTarget = (json) => {
    const count = json.accessors[1].count;
    // A target of no data: zeros (glTF: an accessor without a buffer view).
    json.accessors.push({ count, componentType: 5126, type: 'VEC3', min: [0, 0, 0], max: [0, 0, 0] });
    json.meshes[0].primitives[0].targets = [{ POSITION: json.accessors.length - 1 }];
  };
  const kept = streamOf('attributes-q14-keep-order.wfc');
  const geometry = await load(compressedAsset(kept, { edit: withTarget }));
  assertDecodedAs(geometry, kept);
  assert.equal(geometry.morphAttributes.position.length, 1);
  await assert.rejects(load(compressedAsset(streamOf('attributes-q14.wfc'), { edit: withTarget })),
    { name: 'WfcGltfError', code: 'invalid_gltf', message: /mesh 0 primitive 0: morph targets/ });
});

test('WFC_mesh_compression: a damaged stream rejects with the decoder\'s error name', async () => {
  const stream = streamOf('attributes-q14.wfc').slice();
  stream[stream.length - 9] ^= 0x40;
  await assert.rejects(load(compressedAsset(streamOf('attributes-q14.wfc'), { bin: stream })),
    { name: 'WfcGltfError', code: 'checksum_mismatch', message: /mesh 0 primitive 0/ });
});

test('WFC_mesh_compression: accessors that do not match the stream are errors, each named', async () => {
  const stream = streamOf('attributes-q14.wfc');
  const cases = [
    [(j) => { j.accessors[0].count += 3; }, /indices count/],
    [(j) => { j.accessors[1].count -= 1; }, /POSITION count/],
    [(j) => { j.accessors[1].componentType = 5122; }, /POSITION must be VEC3 float/],
    [(j) => { j.accessors[4].componentType = 5126; }, /COLOR_0: accessor VEC4 of componentType 5126/],
    [(j) => { delete j.meshes[0].primitives[0].extensions[WFC_MESH_COMPRESSION].attributes._WEIGHT; },
      /_WEIGHT is not in the extension's map/],
    [(j) => { j.meshes[0].primitives[0].extensions[WFC_MESH_COMPRESSION].attributes._WEIGHT = 9; },
      /stream attribute 9 does not exist/],
    [(j) => { j.meshes[0].primitives[0].extensions[WFC_MESH_COMPRESSION].attributes._WEIGHT = 3; },
      /(mapped twice|_WEIGHT: accessor)/],
    [(j) => { j.meshes[0].primitives[0].mode = 1; }, /mode 1, not TRIANGLES/],
    [(j) => { j.accessors[0].componentType = 5121; }, /indices must be SCALAR/],
    [(j) => { j.accessors[1].sparse = { count: 1 }; }, /sparse/],
  ];
  for (const [edit, message] of cases)
    await assert.rejects(load(compressedAsset(stream, { edit })), { name: 'WfcGltfError', code: 'invalid_gltf', message });
});
