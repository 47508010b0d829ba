// WFCLoader's attribute mapping in node: the loader's pool (workers, browser
// only) is replaced by the node decoder, or by a made-up decode result for
// the cases no golden has (several texture sets, names that collide). The
// browser test runs the real pool on attributes-q14.wfc.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { BufferGeometry } from 'three';
import { createDecoder } from '../../dist/wfc.mjs';
import { loaderDecodingWith } from '../common/node_pool.mjs';

const decoder = await createDecoder();
const golden = new URL('../../../tests/golden/must-decode/', import.meta.url);


const attribute = (name, kind, type, components, values) => ({ name, kind, type, components, values });

test('WFCLoader: attributes-q14 gives normal, uv, a normalized color and the generic ones by name', async () => {
  const bytes = new Uint8Array(readFileSync(new URL('attributes-q14.wfc', golden)));
  const geometry = await loaderDecodingWith((b) => decoder.decode(b)).decodeGeometry(bytes);
  assert.ok(geometry instanceof BufferGeometry);
  const mesh = decoder.decode(bytes);
  const summary = Object.fromEntries(Object.entries(geometry.attributes).map(([name, a]) =>
    [name, [a.itemSize, a.normalized, a.array.constructor.name, a.count]]));
  assert.deepEqual(summary, {
    position: [3, false, 'Float32Array', 5],
    normal: [3, false, 'Float32Array', 5],
    uv: [2, false, 'Float32Array', 5],
    color: [4, true, 'Uint8Array', 5],
    label: [1, false, 'Int16Array', 5],
    weight: [1, false, 'Float32Array', 5],
  });
  assert.deepEqual(geometry.getAttribute('normal').array, mesh.attributes[0].values);
  assert.deepEqual(geometry.getAttribute('uv').array, mesh.attributes[1].values);
  assert.deepEqual(geometry.getAttribute('color').array, mesh.attributes[2].values);
  // Vertex 0's colour is ff 00 00 ff: normalized, 1 0 0 1.
  assert.deepEqual([0, 1, 2, 3].map((c) => geometry.getAttribute('color').getComponent(0, c)), [1, 0, 0, 1]);
  assert.deepEqual(geometry.userData.wfc.attributes.map((a) => a.attribute), ['normal', 'uv', 'color', 'label', 'weight']);
});

test('WFCLoader: a stream without attributes gives position and index only (no computed normals)', async () => {
  const bytes = new Uint8Array(readFileSync(new URL('tetrahedron-q14.wfc', golden)));
  const geometry = await loaderDecodingWith((b) => decoder.decode(b)).decodeGeometry(bytes);
  assert.deepEqual(Object.keys(geometry.attributes), ['position']);
  assert.deepEqual(geometry.userData.wfc.attributes, []);
});

test('WFCLoader: texture sets go to uv, uv1.., extra normals and colours and clashing names to their own or attribute<i>', async () => {
  const n = 2;
  const f = (k) => new Float32Array(n * k);
  const mesh = {
    positions: f(3), indices: new Uint32Array(0), vertexCount: n, triangleCount: 0, attributes: [
      attribute('position', 'generic', 'float32', 3, f(3)),      // 0: three's name: attribute0
      attribute('normal', 'normal', 'int8', 3, new Int8Array([127, 0, 0, 0, -127, 0])),
      attribute('texcoord', 'texcoord', 'uint16', 2, new Uint16Array([0, 65535, 65535, 0])),
      attribute('texcoord1', 'texcoord', 'float32', 2, f(2)),
      attribute('normal2', 'normal', 'float32', 3, f(3)),        // a second normal: its own name
      attribute('texcoord2', 'texcoord', 'float32', 2, f(2)),
      attribute('texcoord3', 'texcoord', 'float32', 2, f(2)),
      attribute('texcoord4', 'texcoord', 'float32', 2, f(2)),    // a fifth set: its own name
      attribute('uvw', 'texcoord', 'float32', 3, f(3)),          // not 2 components: its own name
      attribute('grey', 'color', 'uint8', 1, new Uint8Array(n)), // not 3 or 4: its own name
      attribute('color', 'color', 'float32', 3, f(3)),
      attribute('quality', 'generic', 'uint16', 1, new Uint16Array(n)),
      attribute('quality', 'generic', 'float32', 1, f(1)),       // taken: attribute12
      attribute('', 'generic', 'float32', 1, f(1)),              // empty: attribute13
    ],
  };
  const geometry = await loaderDecodingWith(() => mesh).decodeGeometry(new Uint8Array(1));
  assert.deepEqual(geometry.userData.wfc.attributes.map((a) => a.attribute), ['attribute0', 'normal', 'uv', 'uv1',
    'normal2', 'uv2', 'uv3', 'texcoord4', 'uvw', 'grey', 'color', 'quality', 'attribute12', 'attribute13']);
  const g = (name) => geometry.getAttribute(name);
  assert.equal(g('position').array, mesh.positions, 'the stream\'s generic "position" leaves the positions alone');
  assert.equal(g('normal').normalized, true);
  assert.equal(g('normal').getX(0), 1);
  assert.equal(g('uv').normalized, true);
  assert.equal(g('uv').getY(0), 1);
  assert.equal(g('color').normalized, false);
  assert.equal(g('quality').normalized, false, 'generic integers stay integers');
  assert.equal(g('quality').array, mesh.attributes[11].values);
  assert.equal(g('uvw').itemSize, 3);
});
