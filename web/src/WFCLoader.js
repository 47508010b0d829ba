// A three.js loader for wfc streams, used like DRACOLoader:
//
//   const loader = new WFCLoader().setDecoderPath('/wfc/dist/').setWorkerLimit(4);
//   loader.load('mesh.wfc', (geometry) => scene.add(new THREE.Mesh(geometry, material)));
//   loader.dispose();  // when done: terminates the workers
//
// Decoding runs on the DecoderPool of dist/wfc.mjs (module workers); the
// geometry has an index and a 'position' attribute (Float32, 3 per vertex),
// in the native decoder's order, and the stream's vertex attributes under
// three.js's names (geometryAttributes below; web/README.md).
//
// For glTF with WFC_mesh_compression primitives, GLTFWfcExtension.js is
// the GLTFLoader plugin, decoding on this loader's pool.
import { BufferAttribute, BufferGeometry, FileLoader, Loader, REVISION } from 'three';

// three.js's texture coordinate sets: 'uv', then 'uv1' .. 'uv3' since r151
// (three.js PR 25943; 'uv2' was the second set before).
const kUvNames = Number.parseInt(REVISION, 10) >= 151 ? ['uv', 'uv1', 'uv2', 'uv3'] : ['uv', 'uv2'];
// Names three.js gives a meaning to: an attribute of the stream is put under
// one of these only by its kind, never by its name.
const kReservedNames = new Set(['position', 'normal', 'color', 'tangent', 'skinIndex', 'skinWeight',
  'uv', 'uv1', 'uv2', 'uv3']);

// [geometry name, BufferAttribute] per decoded attribute, in stream order:
// the first 3-component normal -> 'normal', 2-component texture coordinates
// -> 'uv', 'uv1', ..., the first 3- or 4-component colour -> 'color'; any
// other under its own name, or 'attribute<i>' (i: its stream index) when
// that name is empty, one of three's or taken. Integer normals, texture
// coordinates and colours are normalized (a uint8 colour's 255 is 1.0), as
// in glTF; generic integers stay integers.
function geometryAttributes(attributes) {
  const taken = new Set(['position']);
  let uvSets = 0;
  const named = attributes.map((a) => {
    let name = null;
    if (a.kind === 'normal' && a.components === 3 && !taken.has('normal')) name = 'normal';
    else if (a.kind === 'texcoord' && a.components === 2 && uvSets < kUvNames.length) name = kUvNames[uvSets++];
    else if (a.kind === 'color' && (a.components === 3 || a.components === 4) && !taken.has('color')) name = 'color';
    if (name) taken.add(name);
    return name;
  });
  return attributes.map((a, i) => {
    let name = named[i];
    if (!name) {
      name = a.name && !kReservedNames.has(a.name) && !taken.has(a.name) ? a.name : `attribute${i}`;
      while (taken.has(name)) name += '_';
      taken.add(name);
    }
    const normalized = a.type !== 'float32' && a.kind !== 'generic';
    return [name, new BufferAttribute(a.values, a.components, normalized)];
  });
}

export class WFCLoader extends Loader {
  constructor(manager) {
    super(manager);
    // The folder holding wfc.mjs, wfc.wasm and wfc_worker.mjs; by default the
    // package's dist/ beside this file's src/.
    this.decoderPath = new URL('../dist/', import.meta.url).href;
    this.workerLimit = 4;
    this.decodeLimits = undefined;
    this._pool = null;
  }

  setDecoderPath(path) {
    this.decoderPath = path;
    return this;
  }

  setWorkerLimit(workerLimit) {
    this.workerLimit = workerLimit;
    if (this._pool) this._pool.then((pool) => pool.setWorkerLimit(workerLimit));
    return this;
  }

  // Overrides of the decoder's default limits (dist/wfc.d.ts, DecodeLimits).
  setDecodeLimits(limits) {
    this.decodeLimits = limits;
    return this;
  }

  load(url, onLoad, onProgress, onError) {
    const loader = new FileLoader(this.manager);
    loader.setPath(this.path);
    loader.setResponseType('arraybuffer');
    loader.setRequestHeader(this.requestHeader);
    loader.setWithCredentials(this.withCredentials);
    loader.load(url, (buffer) => {
      this.decodeGeometry(buffer).then(onLoad).catch((e) => {
        if (onError) onError(e);
        else console.error(e);
        this.manager.itemError(url);
      });
    }, onProgress, onError);
  }

  // parse(buffer, onLoad, onError), as DRACOLoader.
  parse(buffer, onLoad, onError = () => {}) {
    this.decodeGeometry(buffer).then(onLoad).catch(onError);
  }

  // Resolves to the decoder's result (dist/wfc.d.mts, DecodedMesh), decoded
  // on the pool; rejects with the decoder's WfcError.
  async decodeMesh(buffer) {
    const pool = await this._getPool();
    return pool.decode(buffer, { limits: this.decodeLimits });
  }

  // Resolves to what the stream's header says (StreamInfo).
  async streamInfo(buffer) {
    const pool = await this._getPool();
    return pool.info(buffer);
  }

  // Resolves to a BufferGeometry; rejects with the decoder's WfcError.
  async decodeGeometry(buffer) {
    const mesh = await this.decodeMesh(buffer);
    const geometry = new BufferGeometry();
    geometry.setIndex(new BufferAttribute(mesh.indices, 1));
    geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
    const attributes = geometryAttributes(mesh.attributes);
    for (const [name, attribute] of attributes) geometry.setAttribute(name, attribute);
    geometry.userData.wfc = {
      vertexCount: mesh.vertexCount, triangleCount: mesh.triangleCount, decodeMs: mesh.decodeMs,
      // What the stream had and where it went: { name, kind, type, components, attribute }.
      attributes: mesh.attributes.map((a, i) => ({ name: a.name, kind: a.kind, type: a.type, components: a.components,
        attribute: attributes[i][0] })),
    };
    return geometry;
  }

  _getPool() {
    if (!this._pool) {
      const base = new URL(this.decoderPath, globalThis.location?.href ?? import.meta.url);
      this._pool = import(new URL('wfc.mjs', base).href).then(({ DecoderPool }) => new DecoderPool({
        workerLimit: this.workerLimit,
        workerUrl: new URL('wfc_worker.mjs', base),
        wasmUrl: new URL('wfc.wasm', base),
      }));
    }
    return this._pool;
  }

  dispose() {
    if (this._pool) this._pool.then((pool) => pool.dispose());
    this._pool = null;
    return this;
  }
}
