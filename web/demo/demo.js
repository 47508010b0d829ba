// The demo page: decodes dist/demo.wfc (or a dropped file) with WFCLoader on
// a worker, shows it with three.js (shaded with the stream's normals and
// colours when it has them) and prints bytes, triangles, attributes and
// decode time. window.wfcDemo reports the state to the screenshot test.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { WFCLoader } from '../src/WFCLoader.js';

const stats = document.getElementById('stats');
const errorLine = document.getElementById('error');
const state = (window.wfcDemo = { ready: false, error: null, triangles: 0, frames: 0, attributes: [] });

const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.getElementById('view').appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2126);
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.01, 1000);
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444455, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(1, 2, 3);
scene.add(sun);
const kPlainColor = 0xd9a441;
const material = new THREE.MeshStandardMaterial({ color: kPlainColor, roughness: 0.45, metalness: 0.1, side: THREE.DoubleSide });
let shown = null;
let first = true;

const loader = new WFCLoader().setWorkerLimit(2);

function show(geometry, bytes, name, ms) {
  if (shown) {
    scene.remove(shown);
    shown.geometry.dispose();
  }
  if (!geometry.hasAttribute('normal')) geometry.computeVertexNormals();
  const colored = geometry.hasAttribute('color');
  if (material.vertexColors !== colored) {
    material.vertexColors = colored;
    material.needsUpdate = true;
  }
  material.color.set(colored ? 0xffffff : kPlainColor);
  geometry.computeBoundingSphere();
  const { center, radius } = geometry.boundingSphere;
  shown = new THREE.Mesh(geometry, material);
  scene.add(shown);
  controls.target.copy(center);
  camera.position.copy(center).add(new THREE.Vector3(0.9, 0.6, 1.6).multiplyScalar(radius * 1.6));
  camera.near = radius / 100;
  camera.far = radius * 100;
  camera.updateProjectionMatrix();
  controls.update();
  const { vertexCount, triangleCount, decodeMs, attributes } = geometry.userData.wfc;
  const listed = attributes.map((a) => `${a.attribute} (${a.kind}, ${a.components} x ${a.type})`).join(', ');
  stats.textContent = `${name}\n${bytes.toLocaleString('en')} bytes, ${vertexCount.toLocaleString('en')} vertices, ` +
    `${triangleCount.toLocaleString('en')} triangles\ndecode ${decodeMs.toFixed(1)} ms on a worker ` +
    `(${ms.toFixed(0)} ms from the bytes to the geometry${first ? ', starting the worker' : ''})` +
    `\nattributes: ${listed || 'none (normals computed here)'}`;
  first = false;
  errorLine.textContent = '';
  Object.assign(state, { ready: true, error: null, triangles: triangleCount, bytes, attributes: attributes.map((a) => a.attribute) });
}

async function decode(buffer, name) {
  const t0 = performance.now();
  try {
    const geometry = await loader.decodeGeometry(buffer);
    show(geometry, buffer.byteLength, name, performance.now() - t0);
  } catch (e) {
    errorLine.textContent = `${name}: ${e.message}`;
    state.error = e.code ?? String(e);
  }
}

const defaultUrl = new URL('../dist/demo.wfc', import.meta.url);
fetch(defaultUrl)
  .then((r) => { if (!r.ok) throw new Error(`HTTP ${r.status}`); return r.arrayBuffer(); })
  .then((buffer) => decode(buffer, 'demo.wfc: the codec\'s built-in trefoil knot'))
  .catch((e) => { errorLine.textContent = `demo.wfc: ${e.message}`; state.error = String(e); });

window.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragging'); });
window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
window.addEventListener('drop', async (e) => {
  e.preventDefault();
  document.body.classList.remove('dragging');
  const file = e.dataTransfer.files[0];
  if (file) decode(await file.arrayBuffer(), file.name);
});
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});
renderer.setAnimationLoop(() => {
  controls.update();
  renderer.render(scene, camera);
  if (state.ready) state.frames++;
});
