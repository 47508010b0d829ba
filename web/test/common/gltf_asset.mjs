// glTF assets with WFC_mesh_compression primitives (format-spec/gltf-extension.md),
// written byte by byte for the node and browser tests of GLTFWfcExtension.
const WFC_MESH_COMPRESSION = 'WFC_mesh_compression';

// A GLB (glTF 2.0 binary): 12-byte header, a JSON chunk padded with spaces,
// a BIN chunk padded with zeros.
export function glb(json, bin) {
  const pad = (n) => (4 - (n % 4)) % 4;
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = text.length + pad(text.length), binLength = bin.length + pad(bin.length);
  const out = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);  // 'glTF'
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);  // 'JSON'
  out.set(text, 20);
  out.fill(0x20, 20 + text.length, 20 + jsonLength);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true);  // 'BIN\0'
  out.set(bin, 28 + jsonLength);
  return out.buffer;
}

// glTF's name and accessor of each attribute of the golden attributes-q14
// (normal, texcoord, color, label, weight: tests/golden/README.md).
export const kGoldenAttributes = [
  ['NORMAL', 'VEC3', 5126, false],
  ['TEXCOORD_0', 'VEC2', 5126, false],
  ['COLOR_0', 'VEC4', 5121, true],
  ['_LABEL', 'SCALAR', 5122, false],
  ['_WEIGHT', 'SCALAR', 5126, false],
];

// The GLB of one compressed primitive over `stream` (whose decoded mesh is
// `mesh`), without a fallback; edit(json) may change it before it is written.
export function compressedAsset(mesh, stream, { attributes = kGoldenAttributes, indexType = 5125, edit = () => {}, bin = stream } = {}) {
  const accessors = [
    { count: 3 * mesh.triangleCount, componentType: indexType, type: 'SCALAR' },
    { count: mesh.vertexCount, componentType: 5126, type: 'VEC3', min: [-1, -1, -1], max: [1, 1, 1] },
  ];
  const primitiveAttributes = { POSITION: 1 }, map = {};
  attributes.forEach(([semantic, type, componentType, normalized], i) => {
    primitiveAttributes[semantic] = accessors.length;
    map[semantic] = i;
    accessors.push({ count: mesh.vertexCount, componentType, type, ...(normalized ? { normalized } : {}) });
  });
  const json = {
    asset: { version: '2.0' },
    extensionsUsed: [WFC_MESH_COMPRESSION],
    extensionsRequired: [WFC_MESH_COMPRESSION],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: stream.length }],
    accessors,
    meshes: [{ primitives: [{
      attributes: primitiveAttributes, indices: 0,
      extensions: { [WFC_MESH_COMPRESSION]: { bufferView: 0, attributes: map } },
    }] }],
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
    scene: 0,
  };
  edit(json);
  return glb(json, bin);
}

