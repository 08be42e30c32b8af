// Renders every job of /files/jobs.json with three.js and posts the pixels back to render.mjs.
// Each job: { name, model, env, clip, time, width, height, exposure_ev, clear: [r, g, b] (linear),
// camera: { position, quaternion (xyzw, camera-to-world), fov_y_deg, near, far }, probes: [[x, y, z]],
// tone_mapping: 'neutral' | 'none' (a control: the look a wrong tone map gives),
// variants: a list of diagnostic changes to three.js, each to measure one cause of a difference:
//   'single_scatter': no multiple-scattering energy compensation (glTF Appendix B's BRDF is single scattering),
//   'sh_diffuse': diffuse light from the SH9 irradiance of the source map (as sinew) instead of the
//                 roughest PMREM level,
//   'rgbe_256': RGBE decoded as b·2^(e−136) (the image crate) instead of three's b/255·2^(e−128) }.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { HDRLoader } from 'three/addons/loaders/HDRLoader.js';

const post = (path, body) => fetch(path, { method: 'POST', body });

const pristine = { ...THREE.ShaderChunk };

function patch(chunk, from, to) {
  const src = THREE.ShaderChunk[chunk];
  const out = src.replace(from, to);
  if (out === src) throw new Error(`variant patch did not apply to ${chunk}`);
  THREE.ShaderChunk[chunk] = out;
}

// Irradiance SH9 of an equirect map (rows top-down, three's direction convention), convolved
// with the clamped cosine and divided by π: diffuse = albedo · Σ c_i Y_i(n) (sinew's contract).
function irradianceSH(data, w, h, stride) {
  const c = Array.from({ length: 9 }, () => [0, 0, 0]);
  const A = [1, 2 / 3, 2 / 3, 2 / 3, 1 / 4, 1 / 4, 1 / 4, 1 / 4, 1 / 4];
  for (let y = 0; y < h; y++) {
    const lat = (0.5 - (y + 0.5) / h) * Math.PI;
    const dOmega = (2 * Math.PI / w) * (Math.PI / h) * Math.cos(lat);
    for (let x = 0; x < w; x++) {
      const phi = ((x + 0.5) / w - 0.5) * 2 * Math.PI;
      const dx = Math.cos(lat) * Math.cos(phi), dy = Math.sin(lat), dz = Math.cos(lat) * Math.sin(phi);
      const Y = [0.282095, 0.488603 * dy, 0.488603 * dz, 0.488603 * dx, 1.092548 * dx * dy, 1.092548 * dy * dz,
        0.315392 * (3 * dz * dz - 1), 1.092548 * dx * dz, 0.546274 * (dx * dx - dy * dy)];
      // HDRLoader flips rows (flipY): row y of the file is image row y here, top first.
      const i = (y * w + x) * stride;
      for (let k = 0; k < 9; k++) for (let ch = 0; ch < 3; ch++) c[k][ch] += data[i + ch] * Y[k] * dOmega * A[k];
    }
  }
  return c;
}

function shGlsl(c) {
  const v = (k) => `vec3(${c[k].map((x) => x.toExponential(7)).join(', ')})`;
  return `vec3 d = worldNormal;
			vec3 e = ${v(0)} * 0.282095 + ${v(1)} * (0.488603 * d.y) + ${v(2)} * (0.488603 * d.z) + ${v(3)} * (0.488603 * d.x)
				+ ${v(4)} * (1.092548 * d.x * d.y) + ${v(5)} * (1.092548 * d.y * d.z) + ${v(6)} * (0.315392 * (3.0 * d.z * d.z - 1.0))
				+ ${v(7)} * (1.092548 * d.x * d.z) + ${v(8)} * (0.546274 * (d.x * d.x - d.y * d.y));
			return PI * max(e, vec3(0.0)) * envMapIntensity;`;
}

async function renderJob(job) {
  Object.assign(THREE.ShaderChunk, pristine);
  const variants = job.variants || [];
  if (variants.includes('single_scatter')) patch('lights_physical_pars_fragment', /multiScatter \+= Fms \* Ems;/, 'multiScatter += vec3( 0.0 );');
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
  // Float data (the default is half floats) so the SH of the 'sh_diffuse' variant sees what PMREM sees.
  const hdr = await new HDRLoader().setDataType(THREE.FloatType).loadAsync('/files/' + job.env);
  if (variants.includes('sh_diffuse')) {
    const img = hdr.image;
    patch('envmap_physical_pars_fragment', /vec4 envMapColor = textureLod\( envMap, envMapRotation \* worldNormal, ENVMAP_MAX_LOD \);\s*return PI \* envMapColor\.rgb \* envMapIntensity;/,
      shGlsl(irradianceSH(img.data, img.width, img.height, 4)));
  }
  hdr.mapping = THREE.EquirectangularReflectionMapping;
  const pmrem = new THREE.PMREMGenerator(renderer);
  const envRT = pmrem.fromEquirectangular(hdr);
  scene.environment = envRT.texture;
  if (variants.includes('rgbe_256')) scene.environmentIntensity = 255 / 256;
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
