// Types of src/WFCLoader.js.
import { BufferGeometry, Loader, LoadingManager } from 'three';
import type { DecodedMesh, DecodeLimits, StreamInfo } from '../dist/wfc.mjs';

export class WFCLoader extends Loader<BufferGeometry> {
  constructor(manager?: LoadingManager);
  decoderPath: string;
  workerLimit: number;
  /** The folder with wfc.mjs, wfc.wasm and wfc_worker.mjs (default: the package's dist/). */
  setDecoderPath(path: string): this;
  setWorkerLimit(workerLimit: number): this;
  setDecodeLimits(limits: Partial<DecodeLimits> | undefined): this;
  load(url: string, onLoad: (geometry: BufferGeometry) => void, onProgress?: (event: ProgressEvent) => void,
       onError?: (error: unknown) => void): void;
  parse(buffer: ArrayBuffer, onLoad: (geometry: BufferGeometry) => void, onError?: (error: unknown) => void): void;
  decodeGeometry(buffer: ArrayBuffer | Uint8Array): Promise<BufferGeometry>;
  /** The decoder's result, decoded on the loader's worker pool. */
  decodeMesh(buffer: ArrayBuffer | Uint8Array): Promise<DecodedMesh>;
  /** What the stream's header says. */
  streamInfo(buffer: ArrayBuffer | Uint8Array): Promise<StreamInfo>;
  /** Terminates the decoder's workers. */
  dispose(): this;
}
