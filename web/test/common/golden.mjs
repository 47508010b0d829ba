// Shared by the node and the browser tests (no node imports): the golden
// meshes' OFF format (tests/golden/README.md) and the comparison of a decode
// with one.

// Returns { positions: Float32Array, indices: Uint32Array }. Coordinates have
// 9 significant digits, which identify a float32: Math.fround of the nearest
// double is that float (the README's strtof).
export function parseOff(text) {
  const tokens = text.split(/\s+/).filter((t) => t.length > 0);
  if (tokens[0] !== 'OFF') throw new Error('not an OFF file');
  const vertexCount = Number(tokens[1]);
  const faceCount = Number(tokens[2]);
  let k = 4;
  const positions = new Float32Array(3 * vertexCount);
  for (let i = 0; i < 3 * vertexCount; ++i) positions[i] = Math.fround(Number(tokens[k++]));
  const indices = new Uint32Array(3 * faceCount);
  for (let f = 0; f < faceCount; ++f) {
    if (tokens[k++] !== '3') throw new Error(`face ${f} is not a triangle`);
    for (let j = 0; j < 3; ++j) indices[3 * f + j] = Number(tokens[k++]);
  }
  return { positions, indices };
}

// The error name a must-fail stream is named by: up to the first '-'.
export function expectedError(fileName) {
  return fileName.replace(/\.wfc$/, '').split('-')[0];
}

// null when mesh (a decode result) is exactly expected: the same vertex
// count, every coordinate bit for bit, the same faces in the same order with
// the same first corner; otherwise what differs.
export function meshDifference(mesh, expected) {
  if (!(mesh.positions instanceof Float32Array) || !(mesh.indices instanceof Uint32Array)) return 'wrong array types';
  if (mesh.positions.length !== expected.positions.length) {
    return `${mesh.positions.length / 3} vertices, expected ${expected.positions.length / 3}`;
  }
  if (mesh.indices.length !== expected.indices.length) {
    return `${mesh.indices.length / 3} triangles, expected ${expected.indices.length / 3}`;
  }
  if (mesh.vertexCount * 3 !== mesh.positions.length || mesh.triangleCount * 3 !== mesh.indices.length) return 'counts disagree with the arrays';
  const a = new Uint32Array(mesh.positions.buffer, mesh.positions.byteOffset, mesh.positions.length);
  const b = new Uint32Array(expected.positions.buffer, expected.positions.byteOffset, expected.positions.length);
  for (let i = 0; i < a.length; ++i) {
    if (a[i] !== b[i]) return `vertex ${Math.floor(i / 3)} coordinate ${i % 3}: ${mesh.positions[i]}, expected ${expected.positions[i]}`;
  }
  for (let i = 0; i < mesh.indices.length; ++i) {
    if (mesh.indices[i] !== expected.indices[i]) return `triangle ${Math.floor(i / 3)}: corner ${i % 3} is ${mesh.indices[i]}, expected ${expected.indices[i]}`;
  }
  return null;
}

// The typed array each attribute type decodes to.
const kArrayOfType = {
  float32: Float32Array, int8: Int8Array, uint8: Uint8Array, int16: Int16Array, uint16: Uint16Array,
  int32: Int32Array, uint32: Uint32Array,
};

// The golden text of a decode's attributes (tests/golden/README.md,
// NAME.attributes; tests/support/attribute_text.h writes the same): per
// attribute "attribute NAME KIND TYPE COMPONENTS", then one line per vertex of
// each component's bytes in hex, little-endian.
export function attributesText(mesh) {
  let s = '';
  for (const a of mesh.attributes) {
    s += `attribute ${a.name} ${a.kind} ${a.type} ${a.components}\n`;
    const bytes = new Uint8Array(a.values.buffer, a.values.byteOffset, a.values.byteLength);
    const size = a.values.BYTES_PER_ELEMENT;
    for (let v = 0; v < mesh.vertexCount; ++v) {
      const parts = [];
      for (let c = 0; c < a.components; ++c) {
        let hex = '';
        for (let b = 0; b < size; ++b) hex += bytes[(v * a.components + c) * size + b].toString(16).padStart(2, '0');
        parts.push(hex);
      }
      s += parts.join(' ') + '\n';
    }
  }
  return s;
}

// null when mesh's attributes (a decode result) are exactly those of the
// golden text expected ('' for a stream without attributes): typed arrays of
// their type, components values per vertex, the same bytes; otherwise what
// differs.
export function attributesDifference(mesh, expected) {
  if (!Array.isArray(mesh.attributes)) return 'no attributes array';
  for (const a of mesh.attributes) {
    const Values = kArrayOfType[a.type];
    if (!Values || !(a.values instanceof Values)) return `attribute ${a.name}: ${a.values?.constructor?.name} for type ${a.type}`;
    if (a.values.length !== mesh.vertexCount * a.components) {
      return `attribute ${a.name}: ${a.values.length} values for ${mesh.vertexCount} vertices of ${a.components}`;
    }
  }
  const got = attributesText(mesh).split('\n');
  const want = expected.split('\n');
  for (let i = 0; i < Math.max(got.length, want.length); ++i) {
    if (got[i] !== want[i]) return `line ${i + 1}: '${got[i] ?? '(end)'}', expected '${want[i] ?? '(end)'}'`;
  }
  return null;
}
