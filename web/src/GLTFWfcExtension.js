// A GLTFLoader plugin for WFC_mesh_compression (format-spec/gltf-extension.md),
// the wfc counterpart of three's built-in KHR_draco_mesh_compression support:
//
//   const wfcLoader = new WFCLoader().setDecoderPath('/wfc/dist/');
//   const gltfLoader = new GLTFLoader().register((parser) => new GLTFWfcExtension(parser, wfcLoader));
//   gltfLoader.load('scene.glb', (gltf) => scene.add(gltf.scene));
//
// GLTFLoader has no per-primitive hook for plugins (Draco's support is built
// into it), so the plugin works one step earlier: before the scene is built
// (beforeRoot) it decodes every compressed primitive on the WFCLoader's
// worker pool and points the primitive's accessors at buffer views of its
// own, which it then serves (loadBufferView). Everything after that is
// GLTFLoader's ordinary path: accessors, normalized integers, materials,
// skins, morph targets, caching. Side effect: parser.json gets those buffer
// views appended and the compressed primitives' accessors re-pointed (their
// fallback buffer views, if any, are then never read, as section 3 asks).

export const WFC_MESH_COMPRESSION = 'WFC_mesh_compression';

// glTF componentType per wfc attribute type (gltf-extension.md 3.4); int32
// and uint32 have none.
const kComponentType = { float32: 5126, int8: 5120, uint8: 5121, int16: 5122, uint16: 5123 };
const kComponents = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
const kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126, kTriangles = 4;

// An error of one primitive; code is the wfc error name when the decoder
// gave one, else 'invalid_gltf'.
export class WfcGltfError extends Error {
  constructor(where, message, code = 'invalid_gltf', cause = undefined) {
    super(`${WFC_MESH_COMPRESSION}: ${where}: ${message}`, cause ? { cause } : undefined);
    this.name = 'WfcGltfError';
    this.code = code;
  }
}

export class GLTFWfcExtension {
  constructor(parser, wfcLoader) {
    this.parser = parser;
    this.name = WFC_MESH_COMPRESSION;
    this.wfcLoader = wfcLoader;
    this._views = new Map();  // buffer view index -> ArrayBuffer, the decoded data
  }

  async beforeRoot() {
    const json = this.parser.json;
    if (!(json.extensionsUsed || []).includes(this.name)) return;
    const jobs = [];
    (json.meshes || []).forEach((mesh, m) => (mesh.primitives || []).forEach((primitive, p) => {
      const extension = primitive.extensions && primitive.extensions[this.name];
      if (extension) jobs.push(this._decodePrimitive(primitive, extension, `mesh ${m} primitive ${p}`));
    }));
    // Each primitive is checked before any accessor is re-pointed; then all
    // at once, so a failure leaves parser.json as it was.
    const plans = await Promise.all(jobs);
    const claimed = new Set();
    for (const plan of plans)
      for (const [accessor] of plan) {
        if (claimed.has(accessor))
          throw new WfcGltfError(`accessor ${json.accessors.indexOf(accessor)}`, 'used by two compressed primitives (section 3.5)');
        claimed.add(accessor);
      }
    for (const plan of plans) for (const [accessor, data] of plan) this._serve(accessor, data);
  }

  loadBufferView(index) {
    const data = this._views.get(index);
    return data ? Promise.resolve(data) : null;
  }

  // Decodes one primitive and returns [accessor definition, ArrayBuffer]
  // pairs: what each of its accessors will read.
  async _decodePrimitive(primitive, extension, where) {
    const json = this.parser.json;
    const fail = (message) => { throw new WfcGltfError(where, message); };
    const accessorOf = (index, what) => {
      const accessor = Number.isInteger(index) && json.accessors ? json.accessors[index] : undefined;
      if (!accessor) fail(`${what}: accessor ${index} does not exist`);
      if (accessor.sparse !== undefined) fail(`${what}: a sparse accessor (section 3)`);
      return accessor;
    };
    if (primitive.mode !== undefined && primitive.mode !== kTriangles) fail(`mode ${primitive.mode}, not TRIANGLES`);
    if (!Number.isInteger(extension.bufferView)) fail('bufferView is not an index');
    const map = extension.attributes;
    if (typeof map !== 'object' || map === null || Array.isArray(map)) fail('attributes is not an object');
    const attributes = primitive.attributes || {};
    for (const semantic of Object.keys(attributes))
      if (semantic !== 'POSITION' && !(semantic in map)) fail(`attribute ${semantic} is not in the extension's map`);
    for (const semantic of Object.keys(map))
      if (!(semantic in attributes)) fail(`the map names ${semantic}, which the primitive does not have`);

    const bytes = await this.parser.getDependency('bufferView', extension.bufferView);
    let mesh;
    try {
      mesh = await this.wfcLoader.decodeMesh(bytes);
      if (primitive.targets && primitive.targets.length > 0) {
        const info = await this.wfcLoader.streamInfo(bytes);
        if (!info.keepOrder) fail('morph targets, but the stream does not keep the vertex order (section 3.6)');
      }
    } catch (e) {
      if (e instanceof WfcGltfError) throw e;
      throw new WfcGltfError(where, e.message, e.code || 'runtime_error', e);
    }

    const plan = [];
    const indices = accessorOf(primitive.indices, 'indices');
    if (indices.type !== 'SCALAR' || (indices.componentType !== kUnsignedShort && indices.componentType !== kUnsignedInt))
      fail('indices must be SCALAR unsigned short or unsigned int');
    if (indices.count !== 3 * mesh.triangleCount)
      fail(`indices count ${indices.count}, the stream has ${mesh.triangleCount} triangles`);
    if (indices.componentType === kUnsignedShort) {
      if (mesh.vertexCount > 65536) fail(`unsigned short indices for ${mesh.vertexCount} vertices`);
      plan.push([indices, Uint16Array.from(mesh.indices).buffer]);
    } else {
      plan.push([indices, ownBuffer(mesh.indices)]);
    }

    const position = accessorOf(attributes.POSITION, 'POSITION');
    if (position.type !== 'VEC3' || position.componentType !== kFloat || position.normalized)
      fail('POSITION must be VEC3 float');
    if (position.count !== mesh.vertexCount) fail(`POSITION count ${position.count}, the stream has ${mesh.vertexCount} vertices`);
    plan.push([position, ownBuffer(mesh.positions)]);

    const used = new Set();
    for (const [semantic, index] of Object.entries(map)) {
      if (!Number.isInteger(index) || index < 0 || index >= mesh.attributes.length)
        fail(`${semantic}: stream attribute ${index} does not exist (the stream has ${mesh.attributes.length})`);
      if (used.has(index)) fail(`stream attribute ${index} is mapped twice`);
      used.add(index);
      const a = mesh.attributes[index];
      const accessor = accessorOf(attributes[semantic], semantic);
      if (kComponents[accessor.type] !== a.components || kComponentType[a.type] !== accessor.componentType)
        fail(`${semantic}: accessor ${accessor.type} of componentType ${accessor.componentType}, ` +
             `stream attribute ${index} is ${a.components} x ${a.type}`);
      if (accessor.count !== mesh.vertexCount) fail(`${semantic} count ${accessor.count}, the stream has ${mesh.vertexCount} vertices`);
      plan.push([accessor, ownBuffer(a.values)]);
    }
    return plan;
  }

  _serve(accessor, data) {
    const json = this.parser.json;
    if (!json.bufferViews) json.bufferViews = [];
    const index = json.bufferViews.length;
    // A buffer view of no buffer: only this plugin serves it.
    json.bufferViews.push({ buffer: -1, byteLength: data.byteLength, name: WFC_MESH_COMPRESSION });
    accessor.bufferView = index;
    delete accessor.byteOffset;
    this._views.set(index, data);
  }
}

// The typed array's own ArrayBuffer, exactly its bytes.
function ownBuffer(array) {
  const { buffer, byteOffset, byteLength } = array;
  return byteOffset === 0 && byteLength === buffer.byteLength ? buffer : buffer.slice(byteOffset, byteOffset + byteLength);
}
