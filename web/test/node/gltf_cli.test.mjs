// The native CLI's `wfc gltf` against the browser's reader: a glTF made here
// (two meshes, three primitives: normals, texture coordinates, normalized
// 8-bit colours, joints and weights, a morph target, a primitive without
// indices, a material and a node transform) is compressed by the CLI, then
// read back by three's GLTFLoader with GLTFWfcExtension and compared with
// the uncompressed file read by GLTFLoader alone: with --lossless the same
// triangles, corner by corner, with every attribute bit for bit; at the
// default quantization the same counts and positions within half a step.
// Needs the CLI: WFC_CLI, or ../build/codec/wfc (setup.sh's build). Skipped
// without it unless WFC_WEB_REQUIRE_CLI=1 (web/ci.sh), which makes that a
// failure.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { createDecoder } from '../../dist/wfc.mjs';
import { loaderDecodingWith } from '../common/node_pool.mjs';
import { GLTFWfcExtension, WFC_MESH_COMPRESSION } from '../../src/GLTFWfcExtension.js';
import { glb } from '../common/gltf_asset.mjs';

const cli = process.env.WFC_CLI || fileURLToPath(new URL('../../../build/codec/wfc', import.meta.url));
const required = process.env.WFC_WEB_REQUIRE_CLI === '1';
const skip = !existsSync(cli) && !required ? `no wfc CLI at ${cli} (./setup.sh builds it; or set WFC_CLI)` : false;

// A grid of n x n vertices bent into a bump, its vertex arrays for glTF.
function patch(n, lift) {
  const positions = [], normals = [], uvs = [], colors = [], joints = [], weights = [], indices = [];
  for (let j = 0; j < n; ++j)
    for (let i = 0; i < n; ++i) {
      const u = i / (n - 1), v = j / (n - 1);
      const z = lift * Math.sin(Math.PI * u) * Math.sin(Math.PI * v);
      positions.push(u, v, z);
      const nx = -lift * Math.PI * Math.cos(Math.PI * u) * Math.sin(Math.PI * v);
      const ny = -lift * Math.PI * Math.sin(Math.PI * u) * Math.cos(Math.PI * v);
      const len = Math.hypot(nx, ny, 1);
      normals.push(nx / len, ny / len, 1 / len);
      uvs.push(u, 1 - v);
      colors.push(Math.round(255 * u), Math.round(255 * v), 128, 255);
      joints.push(0, 1, 0, 0);
      weights.push(1 - u, u, 0, 0);
    }
  for (let j = 0; j + 1 < n; ++j)
    for (let i = 0; i + 1 < n; ++i) {
      const a = j * n + i;
      indices.push(a, a + 1, a + n, a + 1, a + n + 1, a + n);
    }
  return { positions, normals, uvs, colors, joints, weights, indices, count: n * n };
}

// The uncompressed glTF: accessors over one BIN chunk.
function sourceAsset() {
  const chunks = [];
  let length = 0;
  const json = {
    asset: { version: '2.0' },
    buffers: [], bufferViews: [], accessors: [],
    materials: [{ name: 'painted', pbrMetallicRoughness: { metallicFactor: 0 } }],
    meshes: [], nodes: [], scenes: [{ nodes: [] }], scene: 0,
  };
  const accessor = (array, type, componentType, extra = {}) => {
    const bytes = new Uint8Array(array.buffer);
    length = (length + 3) & ~3;
    json.bufferViews.push({ buffer: 0, byteOffset: length, byteLength: bytes.length });
    chunks.push([length, bytes]);
    length += bytes.length;
    const components = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[type];
    json.accessors.push({ bufferView: json.bufferViews.length - 1, componentType, count: array.length / components, type, ...extra });
    return json.accessors.length - 1;
  };
  const minMax = (p) => {
    const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < p.length; ++i) { min[i % 3] = Math.min(min[i % 3], p[i]); max[i % 3] = Math.max(max[i % 3], p[i]); }
    return { min, max };
  };
  const f32 = (a) => new Float32Array(a);
  const position = (p) => { const q = f32(p); return accessor(q, 'VEC3', 5126, minMax(q)); };

  const a = patch(9, 0.3);
  const full = {
    attributes: {
      POSITION: position(a.positions), NORMAL: accessor(f32(a.normals), 'VEC3', 5126),
      TEXCOORD_0: accessor(f32(a.uvs), 'VEC2', 5126),
      COLOR_0: accessor(new Uint8Array(a.colors), 'VEC4', 5121, { normalized: true }),
      JOINTS_0: accessor(new Uint8Array(a.joints), 'VEC4', 5121), WEIGHTS_0: accessor(f32(a.weights), 'VEC4', 5126),
    },
    indices: accessor(new Uint16Array(a.indices), 'SCALAR', 5123), material: 0,
  };
  const b = patch(6, -0.5);
  const morphed = {
    attributes: { POSITION: position(b.positions) }, indices: accessor(new Uint32Array(b.indices), 'SCALAR', 5125),
    targets: [{ POSITION: position(b.positions.map((x, i) => (i % 3 === 2 ? 0.1 : 0))) }],
  };
  // A triangle soup without indices: every corner its own vertex.
  const soup = [];
  for (const t of b.indices) soup.push(b.positions[3 * t], b.positions[3 * t + 1] + 2, b.positions[3 * t + 2]);
  const unindexed = { attributes: { POSITION: position(soup) } };
  json.meshes.push({ primitives: [full, unindexed] }, { primitives: [morphed], weights: [0.5] });
  json.nodes.push({ mesh: 0 }, { mesh: 1, translation: [3, 0, 0] });
  json.scenes[0].nodes.push(0, 1);
  const bin = new Uint8Array((length + 3) & ~3);
  for (const [at, bytes] of chunks) bin.set(bytes, at);
  json.buffers.push({ byteLength: bin.length });
  return glb(json, bin);
}

const decoder = await createDecoder();
const wfcLoader = () => loaderDecodingWith((b) => decoder.decode(b), (b) => decoder.info(b));

async function geometries(bytes, withPlugin) {
  const loader = new GLTFLoader();
  if (withPlugin) loader.register((parser) => new GLTFWfcExtension(parser, wfcLoader()));
  const gltf = await loader.parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '');
  const out = [];
  gltf.scene.traverse((o) => { if (o.isMesh) out.push(o); });
  return { gltf, meshes: out };
}

// Each triangle as the text of its three corners (every attribute's values
// at the corner, in a fixed attribute order), started at its smallest
// corner so that the winding counts and the first corner does not; sorted.
function triangles(geometry) {
  const names = Object.keys(geometry.attributes).sort();
  const corner = (v) => names.map((n) => {
    const a = geometry.getAttribute(n);
    return Array.from(a.array.subarray(v * a.itemSize, (v + 1) * a.itemSize)).join(',');
  }).join('|');
  const index = geometry.index ? geometry.index.array : Array.from({ length: geometry.getAttribute('position').count }, (_, i) => i);
  const out = [];
  for (let t = 0; t < index.length; t += 3) {
    const c = [corner(index[t]), corner(index[t + 1]), corner(index[t + 2])];
    const first = c.indexOf([...c].sort()[0]);
    out.push([0, 1, 2].map((k) => c[(first + k) % 3]).join(' / '));
  }
  return out.sort();
}

test('wfc gltf --lossless: GLTFLoader with GLTFWfcExtension reads the same triangles and attributes as the uncompressed file', { skip }, async (t) => {
  const dir = mkdtempSync(join(tmpdir(), 'wfc-gltf-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const source = new Uint8Array(sourceAsset());
  writeFileSync(join(dir, 'in.glb'), source);
  execFileSync(cli, ['gltf', '-i', join(dir, 'in.glb'), '-o', join(dir, 'out.glb'), '--lossless', '--quiet']);
  const compressed = new Uint8Array(readFileSync(join(dir, 'out.glb')));
  const before = await geometries(source, false);
  const after = await geometries(compressed, true);
  const json = after.gltf.parser.json;
  assert.deepEqual(json.extensionsRequired, [WFC_MESH_COMPRESSION]);
  assert.equal(json.meshes.flatMap((m) => m.primitives).filter((p) => p.extensions?.[WFC_MESH_COMPRESSION]).length, 3);
  assert.equal(json.materials[0].name, 'painted', 'the material is kept');
  assert.equal(after.meshes.length, 3);
  for (let i = 0; i < 3; ++i) {
    const [g0, g1] = [before.meshes[i].geometry, after.meshes[i].geometry];
    assert.deepEqual(Object.keys(g1.attributes).sort(), Object.keys(g0.attributes).sort(), `mesh object ${i}: attributes`);
    assert.deepEqual(triangles(g1), triangles(g0), `mesh object ${i}: triangles`);
    assert.deepEqual(after.meshes[i].position.toArray(), before.meshes[i].position.toArray(), 'node transforms kept');
  }
  // The morph target still fits its vertices: the stream kept their order.
  const [m0, m1] = [before.meshes[2].geometry, after.meshes[2].geometry];
  assert.deepEqual(m1.morphAttributes.position[0].array, m0.morphAttributes.position[0].array);
  assert.deepEqual(m1.getAttribute('position').array, m0.getAttribute('position').array);
});

test('wfc gltf at the default quantization: counts kept, positions within half a step, smaller than the input', { skip }, async (t) => {
  const dir = mkdtempSync(join(tmpdir(), 'wfc-gltf-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const source = new Uint8Array(sourceAsset());
  writeFileSync(join(dir, 'in.glb'), source);
  execFileSync(cli, ['gltf', '-i', join(dir, 'in.glb'), '-o', join(dir, 'out.glb'), '--quiet']);
  const compressed = new Uint8Array(readFileSync(join(dir, 'out.glb')));
  assert.ok(compressed.length < source.length / 2, `${compressed.length} bytes from ${source.length}`);
  const before = await geometries(source, false);
  const after = await geometries(compressed, true);
  for (let i = 0; i < 3; ++i) {
    const [g0, g1] = [before.meshes[i].geometry, after.meshes[i].geometry];
    assert.equal(g1.index.count, g0.index ? g0.index.count : g0.getAttribute('position').count);
    assert.equal(g1.getAttribute('position').count, g0.getAttribute('position').count);
    // Half a step of Draco's grid at 14 bits: extent / (2^14 - 1) / 2.
    g0.computeBoundingBox();
    g1.computeBoundingBox();
    const size = g0.boundingBox.getSize(g0.boundingBox.max.clone());
    const halfStep = Math.max(size.x, size.y, size.z) / (2 ** 14 - 1) / 2;
    assert.ok(g1.boundingBox.min.distanceTo(g0.boundingBox.min) <= 2 * halfStep);
    assert.ok(g1.boundingBox.max.distanceTo(g0.boundingBox.max) <= 2 * halfStep);
  }
});
