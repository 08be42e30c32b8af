// Renders every job of /files/jobs.json with three.js and posts the pixels back to render.mjs.
// Each job: { name, model, env, clip, time, width, height, exposure_ev, clear: [r, g, b] (linear),
// camera: { position, quaternion (xyzw, camera-to-world), fov_y_deg, near, far }, probes: [[x, y, z]],
// tone_mapping: 'neutral' | 'none' (a control: the look a wrong tone map gives) }.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { HDRLoader } from 'three/addons/loaders/HDRLoader.js';

const post = (path, body) => fetch(path, { method: 'POST', body });

async function renderJob(job) {
  const canvas = document.createElement('canvas');
  canvas.width = job.width;
  canvas.height = job.height;
  document.body.appendChild(canvas);
  // MSAA as sinew's default (4x); preserveDrawingBuffer so readPixels sees the frame.
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, alpha: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(job.width, job.height, false);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = job.tone_mapping === 'none' ? THREE.NoToneMapping : THREE.NeutralToneMapping;
  renderer.toneMappingExposure = Math.pow(2, job.exposure_ev);
  const clear = new THREE.Color().setRGB(job.clear[0], job.clear[1], job.clear[2], THREE.LinearSRGBColorSpace);
  renderer.setClearColor(clear, 1);

  const scene = new THREE.Scene();
  const hdr = await new HDRLoader().loadAsync('/files/' + job.env);
  hdr.mapping = THREE.EquirectangularReflectionMapping;
  const pmrem = new THREE.PMREMGenerator(renderer);
  const envRT = pmrem.fromEquirectangular(hdr);
  scene.environment = envRT.texture;
  scene.background = null; // sinew --background none: the clear colour

  const gltf = await new GLTFLoader().loadAsync('/files/' + job.model);
  scene.add(gltf.scene);
  if (job.clip !== null && gltf.animations.length > job.clip) {
    const mixer = new THREE.AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[job.clip]).play();
    mixer.setTime(job.time);
  }
  const c = job.camera;
  const camera = new THREE.PerspectiveCamera(c.fov_y_deg, job.width / job.height, c.near, c.far);
  camera.position.fromArray(c.position);
  camera.quaternion.fromArray(c.quaternion);
  camera.updateMatrixWorld(true);
  scene.updateMatrixWorld(true);

  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const px = new Uint8Array(job.width * job.height * 4);
  gl.readPixels(0, 0, job.width, job.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
  // GL rows run bottom-up; the image goes top-down.
  const rowBytes = job.width * 4;
  const flipped = new Uint8Array(px.length);
  for (let y = 0; y < job.height; y++) flipped.set(px.subarray((job.height - 1 - y) * rowBytes, (job.height - y) * rowBytes), y * rowBytes);
  // The probes' pixels through three's own camera, to check the camera mapping.
  const probes = (job.probes || []).map((p) => {
    const v = new THREE.Vector3().fromArray(p).project(camera);
    return [(v.x + 1) * 0.5 * job.width, (1 - v.y) * 0.5 * job.height];
  });
  const info = {
    name: job.name, probes, three: THREE.REVISION,
    renderer: gl.getParameter(gl.VERSION), samples: gl.getParameter(gl.SAMPLES),
    vendor: (() => { const e = gl.getExtension('WEBGL_debug_renderer_info'); return e ? gl.getParameter(e.UNMASKED_RENDERER_WEBGL) : ''; })(),
  };
  await post('/pixels?name=' + encodeURIComponent(job.name), flipped);
  await post('/info?name=' + encodeURIComponent(job.name), JSON.stringify(info));
  pmrem.dispose();
  renderer.dispose();
  canvas.remove();
}

try {
  const jobs = await (await fetch('/files/jobs.json')).json();
  for (const job of jobs) await renderJob(job);
  await post('/done', '');
} catch (e) {
  await post('/error', String(e && e.stack || e));
}
