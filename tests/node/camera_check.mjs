// Plays flightpath's glTF camera in three.js (GLTFLoader with the KHR_animation_pointer plugin,
// AnimationMixer, LoopOnce with clampWhenFinished so that the end time holds the last key) and
// checks at every sample time, against the JSON samples of the same plan, the camera's world
// position, its −Z axis toward the aim point, the aim node's position and the field of view, to
// float32 precision. Exits 1 on any mismatch.
// Usage: node camera_check.mjs FILE.glb SAMPLES.json [FILE.glb SAMPLES.json ...]
import fs from "node:fs";
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { GLTFAnimationPointerExtension } from "@needle-tools/three-animation-pointer";

// Ours is +Z up, glTF +Y up: (x, y, z) → (x, z, −y), as the writer turns it.
const yUp = (p) => new THREE.Vector3(p[0], p[2], -p[1]);

async function check(glbFile, jsonFile) {
  const bytes = fs.readFileSync(glbFile);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const loader = new GLTFLoader();
  loader.register((parser) => new GLTFAnimationPointerExtension(parser));
  const gltf = await new Promise((resolve, reject) => loader.parse(buffer, "", resolve, reject));
  const plan = JSON.parse(fs.readFileSync(jsonFile, "utf8"));
  const camera = gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName("flightpath camera"));
  const aimNode = gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName("flightpath aim"));
  if (!camera || !camera.isPerspectiveCamera) throw new Error("no perspective camera node");
  if (!aimNode) throw new Error("no aim node");
  if (gltf.animations.length !== 1) throw new Error("expected one animation");
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const worst = { position: 0, direction: 0, aim: 0, fov: 0 };
  let checked = 0, last = -Infinity;
  const world = new THREE.Vector3(), axis = new THREE.Vector3(), aimWorld = new THREE.Vector3();
  for (const s of plan.samples) {
    const t = Math.fround(s.time);
    if (!(t > last)) continue;  // The writer keeps one sample a float32 time.
    last = t;
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    camera.getWorldPosition(world);
    camera.getWorldDirection(axis);  // The world direction of the camera's local −Z.
    aimNode.getWorldPosition(aimWorld);
    const position = yUp(s.position), aim = yUp(s.aim);
    const scale = Math.max(1, position.length(), aim.length());
    worst.position = Math.max(worst.position, world.distanceTo(position) / scale);
    worst.aim = Math.max(worst.aim, aimWorld.distanceTo(aim) / scale);
    const toward = aim.clone().sub(position);
    if (toward.length() > 1e-3 * scale)
      worst.direction = Math.max(worst.direction, axis.angleTo(toward.normalize()));
    if (s.fov !== undefined) worst.fov = Math.max(worst.fov, Math.abs(camera.fov - s.fov) / s.fov);
    checked++;
  }
  // float32: positions to a few ulps of their size, the axis to a few 1e-7 rad (the rotation's
  // components are float32), the fov through radians in float32.
  const ok = checked > 10 && worst.position < 1e-6 && worst.aim < 1e-6 &&
             worst.direction < 1e-6 && worst.fov < 1e-6;
  console.log(`${glbFile}: ${checked} times; worst position ${worst.position.toExponential(2)}, ` +
              `axis ${worst.direction.toExponential(2)} rad, aim ${worst.aim.toExponential(2)}, ` +
              `fov ${worst.fov.toExponential(2)} (relative) ${ok ? "ok" : "MISMATCH"}`);
  return ok;
}

const args = process.argv.slice(2);
let failures = 0;
for (let i = 0; i + 1 < args.length; i += 2) if (!(await check(args[i], args[i + 1]))) failures++;
process.exit(failures || args.length < 2 ? 1 : 0);
