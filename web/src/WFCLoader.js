// A three.js loader for wfc streams, used like DRACOLoader:
//
//   const loader = new WFCLoader().setDecoderPath('/wfc/dist/').setWorkerLimit(4);
//   loader.load('mesh.wfc', (geometry) => scene.add(new THREE.Mesh(geometry, material)));
//   loader.dispose();  // when done: terminates the workers
//
// Decoding runs on the DecoderPool of dist/wfc.mjs (module workers); the
// geometry has an index and a 'position' attribute (Float32, 3 per vertex),
// in the native decoder's order.
//
// TODO(attributes issue): once the codec carries attributes, add them to the
// geometry here (normals, uvs, colors under their three.js names), and add a
// GLTFLoader plugin for the wfc glTF extension of that issue
// (GLTFLoader.register((parser) => new GLTFWfcExtension(parser, this))),
// as DRACOLoader serves KHR_draco_mesh_compression. Neither exists yet.
import { BufferAttribute, BufferGeometry, FileLoader, Loader } from 'three';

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

  // Resolves to a BufferGeometry; rejects with the decoder's WfcError.
  async decodeGeometry(buffer) {
    const pool = await this._getPool();
    const mesh = await pool.decode(buffer, { limits: this.decodeLimits });
    const geometry = new BufferGeometry();
    geometry.setIndex(new BufferAttribute(mesh.indices, 1));
    geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
    geometry.userData.wfc = { vertexCount: mesh.vertexCount, triangleCount: mesh.triangleCount, decodeMs: mesh.decodeMs };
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
