// The race's page: wfc's module and Draco's (draco3d's decoder glue, given
// its wasm bytes), in one page, on the same meshes. Both timed over the same
// span: input bytes to JS typed arrays of positions and indices (copies out
// of the wasm heap), Draco as three's DRACOLoader does it (a Decoder per
// decode, DecodeArrayToMesh, GetTrianglesUInt32Array,
// GetAttributeDataArrayForAllPoints). Module instantiation is timed apart.
import { createDecoder } from '/dist/wfc.mjs';

async function loadDraco() {
  const wasmBinary = await (await fetch('/draco3d/draco_decoder.wasm')).arrayBuffer();
  return new Promise((resolve) => {
    // eslint-disable-next-line no-undef
    DracoDecoderModule({ wasmBinary, onModuleLoaded: (draco) => resolve(draco) });
  });
}

function dracoDecode(draco, bytes) {
  const decoder = new draco.Decoder();
  const mesh = new draco.Mesh();
  try {
    const status = decoder.DecodeArrayToMesh(bytes, bytes.byteLength, mesh);
    if (!status.ok() || mesh.ptr === 0) throw new Error(`Draco: ${status.error_msg()}`);
    const indexCount = mesh.num_faces() * 3;
    const ip = draco._malloc(indexCount * 4);
    decoder.GetTrianglesUInt32Array(mesh, indexCount * 4, ip);
    const indices = new Uint32Array(draco.HEAPF32.buffer, ip, indexCount).slice();
    draco._free(ip);
    const attribute = decoder.GetAttribute(mesh, decoder.GetAttributeId(mesh, draco.POSITION));
    const valueCount = mesh.num_points() * 3;
    const pp = draco._malloc(valueCount * 4);
    decoder.GetAttributeDataArrayForAllPoints(mesh, attribute, draco.DT_FLOAT32, valueCount * 4, pp);
    const positions = new Float32Array(draco.HEAPF32.buffer, pp, valueCount).slice();
    draco._free(pp);
    return { positions, indices };
  } finally {
    draco.destroy(mesh);
    draco.destroy(decoder);
  }
}

const fetchBytes = async (url) => new Uint8Array(await (await fetch(url)).arrayBuffer());

window.race = {
  async setup() {
    let t = performance.now();
    const wfc = await createDecoder();
    const wfcMs = performance.now() - t;
    t = performance.now();
    const draco = await loadDraco();
    const dracoMs = performance.now() - t;
    this.codecs = {
      wfc: (bytes) => { const m = wfc.decode(bytes); return { positions: m.positions, indices: m.indices }; },
      draco: (bytes) => dracoDecode(draco, bytes),
    };
    return { wfcInstantiateMs: wfcMs, dracoInstantiateMs: dracoMs, isolated: self.crossOriginIsolated, agent: navigator.userAgent };
  },

  // One mesh: check both decode, warm up, then samples alternating between the
  // codecs; a sample times a batch of decodes (at least minBatchMs) and
  // counts its mean. Returns per-decode milliseconds.
  async run(mesh, { samples = 15, minBatchMs = 40, budgetMs = 3000 } = {}) {
    const inputs = { wfc: await fetchBytes(mesh.wfc), draco: await fetchBytes(mesh.draco) };
    const out = { bytes: {}, triangles: {}, vertices: {}, batch: {}, times: { wfc: [], draco: [] } };
    for (const name of ['wfc', 'draco']) {
      const r = this.codecs[name](inputs[name]);
      out.bytes[name] = inputs[name].byteLength;
      out.triangles[name] = r.indices.length / 3;
      out.vertices[name] = r.positions.length / 3;
      // Warm-up: at least 3 decodes and 200 ms, which also sizes the batch.
      let n = 0;
      const t0 = performance.now();
      while (n < 3 || performance.now() - t0 < 200) { this.codecs[name](inputs[name]); ++n; }
      const each = (performance.now() - t0) / n;
      out.batch[name] = Math.max(1, Math.ceil(minBatchMs / each));
      out.each = Math.max(out.each ?? 0, each * out.batch[name]);
    }
    const rounds = Math.max(5, Math.min(samples, Math.floor(budgetMs / (2 * out.each))));
    for (let s = 0; s < rounds; ++s) {
      for (const name of s % 2 ? ['draco', 'wfc'] : ['wfc', 'draco']) {
        const n = out.batch[name];
        const t0 = performance.now();
        for (let i = 0; i < n; ++i) this.codecs[name](inputs[name]);
        out.times[name].push((performance.now() - t0) / n);
      }
    }
    delete out.each;
    return out;
  },
};
window.raceReady = true;
