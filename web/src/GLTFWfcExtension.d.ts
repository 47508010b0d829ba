// Types of src/GLTFWfcExtension.js.
import type { GLTFLoaderPlugin, GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { WFCLoader } from './WFCLoader.js';

export const WFC_MESH_COMPRESSION: 'WFC_mesh_compression';

/** An error of one compressed primitive; code: the wfc error name, or 'invalid_gltf'. */
export class WfcGltfError extends Error {
  code: string;
}

/** GLTFLoader plugin: new GLTFLoader().register((parser) => new GLTFWfcExtension(parser, wfcLoader)). */
export class GLTFWfcExtension implements GLTFLoaderPlugin {
  constructor(parser: GLTFParser, wfcLoader: WFCLoader);
  readonly name: 'WFC_mesh_compression';
  beforeRoot(): Promise<void>;
  loadBufferView(index: number): Promise<ArrayBuffer> | null;
}
