// three-vrm's spring bones (@pixiv/three-vrm-springbone 3.5.5 on three 0.187.0) driven the way
// tests/springs.rs drives sinew's, for the comparison there:
//   node oracle.mjs FILE.vrm CLIP FRAMES STEP NODES OUT.json
// Load with GLTFLoader + VRMSpringBoneLoaderPlugin; setInitState() at rest; the clip at t = 0
// and reset(); then for frame k = 1..FRAMES: the clip at t = k·STEP (played once, held at its
// end), scene.updateMatrixWorld(true), manager.update(STEP), and the world positions of NODES
// (comma-separated glTF node indices) written out: {"frames": [[x, y, z, x, y, z, ...], ...]}.
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { VRMSpringBoneLoaderPlugin } from '@pixiv/three-vrm-springbone';

// GLTFLoader's data-URI path builds ProgressEvents, which node lacks.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};

const [file, clipName, framesArg, stepArg, nodesArg, out] = process.argv.slice(2);
const frames = Number(framesArg), step = Number(stepArg);
const nodeIndices = nodesArg.split(',').map(Number);
const bytes = fs.readFileSync(file);
const loader = new GLTFLoader();
loader.register((parser) => new VRMSpringBoneLoaderPlugin(parser));
const gltf = await loader.parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '');
const manager = gltf.userData.vrmSpringBoneManager;
if (!manager) throw new Error('no VRMC_springBone manager: the plugin did not read the file');
const nodes = await Promise.all(nodeIndices.map((i) => gltf.parser.getDependency('node', i)));
const clip = gltf.animations.find((a) => a.name === clipName);
if (!clip) throw new Error(`no clip ${clipName}`);
const scene = gltf.scene;
scene.updateMatrixWorld(true);
manager.setInitState();
const mixer = new THREE.AnimationMixer(scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();
mixer.setTime(0);
scene.updateMatrixWorld(true);
manager.reset();
const result = [];
for (let k = 1; k <= frames; k++) {
  mixer.setTime(k * step);
  scene.updateMatrixWorld(true);
  manager.update(step);
  const row = [];
  for (const n of nodes) {
    const e = n.matrixWorld.elements;
    row.push(e[12], e[13], e[14]);
  }
  result.push(row);
}
fs.writeFileSync(out, JSON.stringify({ joints: manager.joints.size, frames: result }));
