// WFCLoader for the node tests: its worker pool (browser only) replaced by
// decode (and info) functions, such as the node decoder's.
import { WFCLoader } from '../../src/WFCLoader.js';

export function loaderDecodingWith(decode, info = () => { throw new Error('no info in this test'); }) {
  const loader = new WFCLoader();
  loader._pool = Promise.resolve({ decode: async (bytes) => decode(bytes), info: async (bytes) => info(bytes), dispose() {} });
  return loader;
}
