// The JavaScript API of the wfc decoder. web/build.sh appends this file to
// emscripten's glue (--extern-post-js), so createWfcModule (the glue's module
// factory) is in scope and dist/wfc.mjs is one ES module:
//
//   const decoder = await createDecoder();
//   const mesh = decoder.decode(bytes);   // { positions: Float32Array, indices: Uint32Array, attributes, ... }
//
// The arrays are copies owned by JS, never views into the wasm heap. Errors
// are WfcError, whose code is the codec's stable error name (wfc::errorName).

// Default DecodeLimits of the wasm decoder, below the native ones: the heap
// can grow to 2 GiB (MAXIMUM_MEMORY in web/build.sh), and a stream that asks
// for more than these is refused with limit_exceeded before the decoder
// allocates for it, instead of running the heap out (which would abort the
// instance). They take closed meshes up to about 5.5M triangles (8.4M
// edges); the measured heap at these limits is in web/README.md ("Memory").
// A caller that knows its streams may raise them, up to the 2 GiB heap.
export const defaultLimits = Object.freeze({
  maxVertices: 2 ** 22,       // 4.19M
  maxTriangles: 2 ** 23,      // 8.39M
  maxEdges: 2 ** 23,          // 8.39M
  maxMemoryBytes: 2 ** 30,    // working memory the header's counts may ask for (format-spec 13); half the heap
  // 3-cycles listed (real meshes: about one per triangle). Unlike the native
  // field it caps the codec's relative default (4 * edges + 1024) rather than
  // replacing it; 0: that default alone.
  maxCandidates: 2 ** 23,
  maxWork: 0,                 // 0: the codec's default, relative to the edge count
});

const kLimitKeys = ['maxVertices', 'maxTriangles', 'maxEdges', 'maxMemoryBytes', 'maxCandidates', 'maxWork'];

// The typed array of each attribute type, by wfc::attributeTypeName.
const kAttributeArrays = {
  float32: Float32Array, int8: Int8Array, uint8: Uint8Array, int16: Int16Array, uint16: Uint16Array,
  int32: Int32Array, uint32: Uint32Array,
};

// Field order of wfc_info_fields's output (web/src/wfc_wasm.cpp).
const kInfoScalars = ['formatVersion', 'keepOrder', 'losslessPositions', 'quantizationBits', 'reconstruction',
  'vertexCount', 'triangleCount', 'edgeCount', 'correctionCount'];

export class WfcError extends Error {
  constructor(code, message) {
    super(`${message} (${code})`);
    this.name = 'WfcError';
    this.detail = message;  // the codec's where and why, without the code
    // Stable name: 'checksum_mismatch', 'limit_exceeded', ... (the codec's
    // errorName), or 'runtime_error' when the wasm instance itself failed.
    this.code = code;
  }
}

function resolveLimits(base, override) {
  const out = { ...base };
  if (override) {
    for (const key of Object.keys(override)) {
      if (!kLimitKeys.includes(key)) throw new TypeError(`unknown decode limit '${key}'`);
      const v = override[key];
      if (typeof v !== 'number' || !(v >= 0)) throw new TypeError(`decode limit ${key} must be a number >= 0`);
      out[key] = v;
    }
  }
  return out;
}

function asBytes(bytes) {
  if (bytes instanceof Uint8Array) return bytes;
  if (bytes instanceof ArrayBuffer) return new Uint8Array(bytes);
  if (ArrayBuffer.isView(bytes)) return new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  throw new TypeError('expected a Uint8Array, an ArrayBuffer or an ArrayBufferView');
}

const isNode = typeof process === 'object' && typeof process.versions === 'object' && !!process.versions.node;

// The compiled decoder (a WebAssembly.Module, which can be posted to workers).
// source: { wasmModule } | { wasmBinary } | { wasmUrl } (default: wfc.wasm next to this module).
export async function compileWasm(source = {}) {
  if (source.wasmModule) return source.wasmModule;
  if (source.wasmBinary) return WebAssembly.compile(source.wasmBinary);
  const url = new URL(source.wasmUrl ?? 'wfc.wasm', import.meta.url);
  if (isNode && url.protocol === 'file:') {
    const fsName = 'node:fs/promises';  // (a variable: bundlers for the browser leave it alone)
    const { readFile } = await import(fsName);
    return WebAssembly.compile(await readFile(url));
  }
  if (typeof WebAssembly.compileStreaming === 'function') {
    try {
      return await WebAssembly.compileStreaming(fetch(url));
    } catch (e) {
      // A server that does not send application/wasm: compile from the bytes below.
    }
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`wfc: cannot fetch ${url}: HTTP ${response.status}`);
  return WebAssembly.compile(await response.arrayBuffer());
}

function cString(heap, ptr) {
  let end = ptr;
  while (heap[end] !== 0) ++end;
  return new TextDecoder().decode(heap.subarray(ptr, end));
}

// An attribute's name: free text of the stream (format-spec 16.2), UTF-8 by
// convention; bytes that are not UTF-8 become U+FFFD.
function nameString(heap, ptr, length) {
  return new TextDecoder().decode(heap.subarray(ptr, ptr + length));
}

// The head of an attribute descriptor written by wfc_result_attribute or
// wfc_info_attribute: { name, kind, type, components }.
function attributeHead(m, v) {
  return {
    name: nameString(m.HEAPU8, v[3], v[4]),
    kind: cString(m.HEAPU8, v[0]),
    type: cString(m.HEAPU8, v[1]),
    components: v[2],
  };
}

// Calls fn(ptr, view) with room for count doubles in the heap, then frees it.
function withDoubles(m, count, fn) {
  const ptr = m._malloc(8 * count);
  if (!ptr) throw new WfcError('limit_exceeded', 'wfc: no room for result fields in the wasm heap');
  try {
    return fn(ptr, () => m.HEAPF64.subarray(ptr >>> 3, (ptr >>> 3) + count));
  } finally {
    m._free(ptr);
  }
}

class Decoder {
  constructor(instance, wasmModule, limits) {
    this._m = instance;
    this._broken = null;
    this.wasmModule = wasmModule;
    this.limits = Object.freeze(limits);
  }

  // Calls into the instance; a trap or an abort leaves it unusable, and every
  // later call says so (the worker pool replaces such a worker).
  _call(fn) {
    if (this._broken) throw new WfcError('runtime_error', `wfc: the decoder instance failed earlier (${this._broken})`);
    try {
      return fn(this._m);
    } catch (e) {
      if (e instanceof WfcError || e instanceof TypeError) throw e;
      this._broken = String(e && e.message ? e.message : e);
      throw new WfcError('runtime_error', `wfc: the decoder instance failed: ${this._broken}`);
    }
  }

  // Copies bytes into the wasm heap, runs fn(ptr, size), frees them.
  _withInput(bytes, fn) {
    const u8 = asBytes(bytes);
    return this._call((m) => {
      const ptr = m._malloc(Math.max(u8.length, 1));
      if (!ptr) throw new WfcError('limit_exceeded', `wfc: no room for ${u8.length} input bytes in the wasm heap`);
      try {
        m.HEAPU8.set(u8, ptr);
        return fn(m, ptr, u8.length);
      } finally {
        m._free(ptr);
      }
    });
  }

  // Decodes a whole stream. options.limits overrides some of this decoder's
  // limits for this call. Returns { positions, indices, vertexCount,
  // triangleCount, attributes }: positions x y z per vertex, indices three per
  // triangle, in the native decoder's order; attributes in stream order, each
  // { name, kind, type, components, values } with values a typed array of the
  // type, components per vertex.
  decode(bytes, options = {}) {
    const l = resolveLimits(this.limits, options.limits);
    return this._withInput(bytes, (m, ptr, size) => {
      const r = m._wfc_decode(ptr, size, l.maxVertices, l.maxTriangles, l.maxEdges, l.maxMemoryBytes,
        l.maxCandidates, l.maxWork);
      if (!r) throw new WfcError('limit_exceeded', 'wfc: no room for a decode result in the wasm heap');
      try {
        const code = m._wfc_result_code(r);
        if (code !== 0) {
          throw new WfcError(cString(m.HEAPU8, m._wfc_error_name(code)), cString(m.HEAPU8, m._wfc_result_message(r)));
        }
        const vertexCount = m._wfc_result_vertex_count(r);
        const triangleCount = m._wfc_result_triangle_count(r);
        // slice(): copies out of the heap (m.HEAPF32 is re-read: the heap may have grown).
        const p = m._wfc_result_positions(r) >>> 2;
        const t = m._wfc_result_indices(r) >>> 2;
        const positions = m.HEAPF32.slice(p, p + 3 * vertexCount);
        const indices = m.HEAPU32.slice(t, t + 3 * triangleCount);
        const attributes = [];
        const count = m._wfc_result_attribute_count(r);
        if (count > 0) {
          withDoubles(m, 7, (out, view) => {
            for (let i = 0; i < count; ++i) {
              m._wfc_result_attribute(r, i, out);
              const v = view();
              const a = attributeHead(m, v);
              const Values = kAttributeArrays[a.type];
              if (!Values) throw new WfcError('runtime_error', `wfc: attribute type '${a.type}' is unknown to wfc_api.js`);
              // A byte copy (slice) viewed as the type: no alignment asked of the heap.
              a.values = new Values(m.HEAPU8.slice(v[5], v[5] + v[6]).buffer);
              attributes.push(a);
            }
          });
        }
        return { positions, indices, vertexCount, triangleCount, attributes };
      } finally {
        m._wfc_result_free(r);
      }
    });
  }

  // The header of a stream (wfc::readInfo), without decoding it; attributes
  // as in decode, without values, with their coding, bits and stream bytes.
  info(bytes) {
    return this._withInput(bytes, (m, ptr, size) => {
      const r = m._wfc_info(ptr, size);
      if (!r) throw new WfcError('limit_exceeded', 'wfc: no room for the header fields in the wasm heap');
      try {
        const code = m._wfc_info_code(r);
        if (code !== 0) throw new WfcError(cString(m.HEAPU8, m._wfc_error_name(code)), cString(m.HEAPU8, m._wfc_info_message(r)));
        const streams = m._wfc_info_stream_count();
        const fields = kInfoScalars.length + 6 + 2 * streams;
        const info = {};
        withDoubles(m, fields, (out, view) => {
          m._wfc_info_fields(r, out);
          const v = view();
          kInfoScalars.forEach((key, i) => { info[key] = v[i]; });
          info.keepOrder = !!info.keepOrder;
          info.losslessPositions = !!info.losslessPositions;
          info.reconstruction = info.reconstruction === 1 ? 'propagate' : 'paper';
          let k = kInfoScalars.length;
          info.gridOrigin = [v[k], v[k + 1], v[k + 2]];
          info.gridStep = v[k + 3];
          info.headerBytes = v[k + 4];
          info.totalBytes = v[k + 5];
          k += 6;
          info.streams = [];
          for (let s = 0; s < streams; ++s) {
            info.streams.push({ name: cString(m.HEAPU8, m._wfc_info_stream_name(s)), storedBytes: v[k + s], rawBytes: v[k + streams + s] });
          }
        });
        info.attributes = [];
        const count = m._wfc_info_attribute_count(r);
        if (count > 0) {
          withDoubles(m, 8, (out, view) => {
            for (let i = 0; i < count; ++i) {
              m._wfc_info_attribute(r, i, out);
              const v = view();
              info.attributes.push({ ...attributeHead(m, v), coding: cString(m.HEAPU8, v[5]), bits: v[6], bytes: v[7] });
            }
          });
        }
        return info;
      } finally {
        m._wfc_info_free(r);
      }
    });
  }

  // Bytes malloc holds in the wasm heap now (the leak check's counter).
  heapBytes() { return this._call((m) => m._wfc_heap_bytes()); }

  // Size of the wasm memory (it grows on demand and never shrinks).
  memoryBytes() { return this._m.HEAPU8.length; }
}

// Instantiates a decoder. options: wasmModule | wasmBinary | wasmUrl (where
// the wasm comes from, see compileWasm), limits (overrides of defaultLimits).
export async function createDecoder(options = {}) {
  const limits = resolveLimits(defaultLimits, options.limits);
  const wasmModule = await compileWasm(options);
  let fail;
  const failed = new Promise((resolve, reject) => { fail = reject; });
  const instance = await Promise.race([failed, createWfcModule({
    instantiateWasm(imports, receiveInstance) {
      WebAssembly.instantiate(wasmModule, imports).then((inst) => receiveInstance(inst, wasmModule), fail);
      return {};
    },
    printErr: () => {},
  })]);
  return new Decoder(instance, wasmModule, limits);
}

// Decodes on Web Workers (dist/wfc_worker.mjs), like three's DRACOLoader: up
// to workerLimit workers, each task to the least loaded one, results
// transferred (not copied) back. The wasm is compiled once and posted to the
// workers. Browser only (module workers).
export class DecoderPool {
  constructor(options = {}) {
    this.workerLimit = options.workerLimit ?? 4;
    this.workerUrl = new URL(options.workerUrl ?? 'wfc_worker.mjs', import.meta.url);
    this.wasmSource = { wasmModule: options.wasmModule, wasmBinary: options.wasmBinary, wasmUrl: options.wasmUrl };
    this.limits = resolveLimits(defaultLimits, options.limits);
    this._workers = [];
    this._module = null;
    this._nextId = 1;
  }

  setWorkerLimit(workerLimit) {
    this.workerLimit = workerLimit;
    return this;
  }

  // Resolves to decode()'s result. options.limits as in Decoder.decode;
  // options.transferInput: transfer bytes' buffer to the worker instead of
  // copying it (the caller's buffer is then detached).
  decode(bytes, options = {}) {
    const u8 = asBytes(bytes);
    const limits = resolveLimits(this.limits, options.limits);
    const payload = options.transferInput ? u8 : u8.slice();
    const transfer = options.transferInput ? [u8.buffer] : [payload.buffer];
    return this._run({ type: 'decode', bytes: payload, limits }, transfer, payload.byteLength);
  }

  info(bytes) {
    const payload = asBytes(bytes).slice();
    return this._run({ type: 'info', bytes: payload }, [payload.buffer], 0);
  }

  async _run(message, transfer, cost) {
    const worker = await this._worker();
    const id = this._nextId++;
    worker.load += cost;
    return new Promise((resolve, reject) => {
      worker.tasks.set(id, { resolve, reject, cost });
      worker.worker.postMessage({ ...message, id }, transfer);
    });
  }

  async _worker() {
    if (!this._module) this._module = compileWasm(this.wasmSource);
    const wasmModule = await this._module;
    if (this._workers.length < this.workerLimit) {
      const entry = { worker: new Worker(this.workerUrl, { type: 'module' }), load: 0, tasks: new Map() };
      entry.worker.onmessage = (e) => this._settle(entry, e.data);
      entry.worker.onerror = (e) => this._fail(entry, new WfcError('runtime_error', `wfc worker: ${e.message}`));
      entry.worker.postMessage({ type: 'init', wasmModule, limits: this.limits });
      this._workers.push(entry);
      return entry;
    }
    return this._workers.reduce((a, b) => (b.load < a.load ? b : a));
  }

  _settle(entry, data) {
    const task = entry.tasks.get(data.id);
    if (!task) return;
    entry.tasks.delete(data.id);
    entry.load -= task.cost;
    if (data.error) {
      task.reject(new WfcError(data.error.code, data.error.message));
      // An instance that failed is of no further use: retire its worker.
      if (data.error.code === 'runtime_error') this._fail(entry, new WfcError('runtime_error', data.error.message));
    } else {
      task.resolve(data.result);
    }
  }

  _fail(entry, error) {
    entry.worker.terminate();
    this._workers = this._workers.filter((w) => w !== entry);
    for (const task of entry.tasks.values()) task.reject(error);
    entry.tasks.clear();
  }

  // Terminates every worker; pending tasks are rejected.
  dispose() {
    for (const entry of [...this._workers]) this._fail(entry, new Error('wfc: DecoderPool disposed'));
    this._workers = [];
    return this;
  }
}
