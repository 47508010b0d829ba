// A worker of DecoderPool (wfc.mjs): one decoder instance, built from the
// WebAssembly.Module the pool compiled, decoding one task at a time. Results
// go back transferred: the arrays are the worker's copies, never wasm views.
import { createDecoder } from './wfc.mjs';

let decoder = null;
let pending = [];

function run(msg) {
  try {
    if (msg.type === 'decode') {
      const t0 = performance.now();
      const result = decoder.decode(msg.bytes, { limits: msg.limits });
      result.decodeMs = performance.now() - t0;  // in the worker: bytes in to arrays out
      const transfer = [result.positions.buffer, result.indices.buffer, ...result.attributes.map((a) => a.values.buffer)];
      self.postMessage({ id: msg.id, result }, transfer);
    } else if (msg.type === 'info') {
      self.postMessage({ id: msg.id, result: decoder.info(msg.bytes) });
    }
  } catch (e) {
    self.postMessage({ id: msg.id, error: { code: e.code ?? 'runtime_error', message: e.detail ?? String(e.message ?? e) } });
  }
}

self.onmessage = async (e) => {
  const msg = e.data;
  if (msg.type === 'init') {
    try {
      decoder = await createDecoder({ wasmModule: msg.wasmModule, limits: msg.limits });
    } catch (err) {
      for (const m of pending) self.postMessage({ id: m.id, error: { code: 'runtime_error', message: String(err.message ?? err) } });
      pending = [];
      throw err;
    }
    const queued = pending;
    pending = [];
    queued.forEach(run);
    return;
  }
  if (!decoder) pending.push(msg);
  else run(msg);
};
