// Types of dist/wfc.mjs (web/src/wfc_api.js).

/** DecodeLimits of the codec (wfc/wfc.h), as JS numbers (exact up to 2^53). */
export interface DecodeLimits {
  maxVertices: number;
  maxTriangles: number;
  maxEdges: number;
  /** Decompressed bytes of all streams together. */
  maxMemoryBytes: number;
  /** Caps the codec's default candidate limit (4 * edges + 1024); 0: that default alone. */
  maxCandidates: number;
  /** Steps of the 3-cycle listing and of the link rule; 0: the codec's default. */
  maxWork: number;
}

/** The wasm decoder's defaults, sized for its 2 GiB heap (web/README.md, "Memory"). */
export const defaultLimits: Readonly<DecodeLimits>;

/** What a vertex attribute is (format-spec 16.1; wfc::attributeKindName). */
export type AttributeKind = 'normal' | 'texcoord' | 'color' | 'generic';
/** The type of each component (wfc::attributeTypeName); decode returns the same type. */
export type AttributeType = 'float32' | 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32';
/** The typed array of each AttributeType. */
export type AttributeArray = Float32Array | Int8Array | Uint8Array | Int16Array | Uint16Array | Int32Array | Uint32Array;

export interface AttributeDescriptor {
  /** Free text of the stream ('normal', 'texcoord', 'texcoord1', 'color', a file's property name). */
  name: string;
  kind: AttributeKind;
  type: AttributeType;
  /** 1 to 4 per vertex. */
  components: number;
}

/** A decoded vertex attribute. */
export interface VertexAttribute extends AttributeDescriptor {
  /** components values per vertex, vertex after vertex, in the positions' vertex order. */
  values: AttributeArray;
}

/** An attribute as the header describes it. */
export interface AttributeInfo extends AttributeDescriptor {
  coding: 'raw' | 'grid' | 'integer' | 'octahedral';
  /** grid and octahedral: quantization bits; otherwise 0. */
  bits: number;
  /** Its stream's bytes in the file. */
  bytes: number;
}

/** A decoded mesh. The arrays are copies owned by JS, never views into the wasm heap. */
export interface DecodedMesh {
  /** x y z per vertex. */
  positions: Float32Array;
  /** Three vertex indices per triangle, in winding order; the native decoder's order. */
  indices: Uint32Array;
  vertexCount: number;
  triangleCount: number;
  /** The vertex attributes, in stream order (empty when the stream has none). */
  attributes: VertexAttribute[];
}

export interface StreamSize {
  name: string;
  storedBytes: number;
  rawBytes: number;
}

/** What a stream's header says (wfc::StreamInfo). */
export interface StreamInfo {
  formatVersion: number;
  keepOrder: boolean;
  losslessPositions: boolean;
  quantizationBits: number;
  reconstruction: 'paper' | 'propagate';
  vertexCount: number;
  triangleCount: number;
  edgeCount: number;
  correctionCount: number;
  gridOrigin: [number, number, number];
  gridStep: number;
  headerBytes: number;
  totalBytes: number;
  streams: StreamSize[];
  /** The vertex attributes, in stream order; headerBytes + the streams' and these bytes = totalBytes. */
  attributes: AttributeInfo[];
}

/** Stable error names: wfc::errorName's, plus 'runtime_error' when the wasm instance failed. */
export type WfcErrorCode =
  | 'invalid_argument' | 'invalid_mesh' | 'unrepresentable' | 'truncated' | 'bad_magic'
  | 'unsupported_version' | 'reserved_bits_set' | 'checksum_mismatch' | 'corrupt_stream'
  | 'trailing_bytes' | 'limit_exceeded' | 'runtime_error';

export class WfcError extends Error {
  readonly name: 'WfcError';
  readonly code: WfcErrorCode | string;
  /** The decoder's where and why, without the code. */
  readonly detail: string;
  constructor(code: string, message: string);
}

export type Bytes = Uint8Array | ArrayBuffer | ArrayBufferView;

export interface WasmSource {
  /** An already compiled decoder (e.g. decoder.wasmModule). */
  wasmModule?: WebAssembly.Module;
  /** The bytes of wfc.wasm. */
  wasmBinary?: BufferSource;
  /** Where wfc.wasm is; default: next to wfc.mjs. */
  wasmUrl?: string | URL;
}

export interface DecoderOptions extends WasmSource {
  limits?: Partial<DecodeLimits>;
}

export interface DecodeOptions {
  /** Overrides of the decoder's limits for this call. */
  limits?: Partial<DecodeLimits>;
}

export interface Decoder {
  readonly wasmModule: WebAssembly.Module;
  readonly limits: Readonly<DecodeLimits>;
  /** Throws WfcError. */
  decode(bytes: Bytes, options?: DecodeOptions): DecodedMesh;
  /** The header only (wfc::readInfo). Throws WfcError. */
  info(bytes: Bytes): StreamInfo;
  /** Bytes malloc holds in the wasm heap (the leak check's counter). */
  heapBytes(): number;
  /** Size of the wasm memory; it grows on demand and never shrinks. */
  memoryBytes(): number;
}

export function compileWasm(source?: WasmSource): Promise<WebAssembly.Module>;
export function createDecoder(options?: DecoderOptions): Promise<Decoder>;

export interface DecoderPoolOptions extends WasmSource {
  /** Most workers at once (default 4). */
  workerLimit?: number;
  /** Where wfc_worker.mjs is; default: next to wfc.mjs. */
  workerUrl?: string | URL;
  limits?: Partial<DecodeLimits>;
}

export interface PoolDecodeOptions extends DecodeOptions {
  /** Transfer the input's buffer to the worker instead of copying it (it is then detached). */
  transferInput?: boolean;
}

/** Decoding on Web Workers, like DRACOLoader's pool (browser only). */
export class DecoderPool {
  constructor(options?: DecoderPoolOptions);
  workerLimit: number;
  setWorkerLimit(workerLimit: number): this;
  /** Rejects with WfcError. The result's arrays are transferred from the worker;
   *  decodeMs is the decode's time in the worker. */
  decode(bytes: Bytes, options?: PoolDecodeOptions): Promise<DecodedMesh & { decodeMs: number }>;
  info(bytes: Bytes): Promise<StreamInfo>;
  /** Terminates the workers; pending tasks are rejected. */
  dispose(): this;
}
