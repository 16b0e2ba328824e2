// The peer: three.js CatmullRomCurve3 (centripetal) through the same keyframes, N points equally
// spaced in arc length as getSpacedPoints spaces them, written as JSON with each point's curve
// parameter u (in our convention: segment index + local t) so that the spacing can be checked.
// Usage: node threejs_spaced.mjs KEYS.json N OUT.json [arcLengthDivisions] [stream|array]
//   stream (default): getSpacedPoints' own body inlined, each point written as it is made.
//   array: getSpacedPoints itself (an array of N Vector3), then u recovered by getUtoTmapping.
import fs from "node:fs";
import * as THREE from "three";

const [keysFile, nText, outFile, divisionsText, mode = "stream"] = process.argv.slice(2);
const keys = JSON.parse(fs.readFileSync(keysFile, "utf8")).keyframes;
const curve = new THREE.CatmullRomCurve3(keys.map((p) => new THREE.Vector3(p[0], p[1], p[2])),
                                         false, "centripetal");
if (divisionsText && divisionsText !== "default") curve.arcLengthDivisions = Number(divisionsText);
const n = Number(nText);
const segments = keys.length - 1;
const t0 = performance.now();
const fd = fs.openSync(outFile, "w");
let chunk = "{\"samples\":[";
const emit = (i, t, p) => {
  chunk += (i ? ",\n" : "\n") + `{"u":${t * segments},"position":[${p.x},${p.y},${p.z}]}`;
  if (chunk.length > 65536) {
    fs.writeSync(fd, chunk);
    chunk = "";
  }
};
if (mode === "array") {
  const points = curve.getSpacedPoints(n - 1);
  for (let i = 0; i < n; i++) emit(i, curve.getUtoTmapping(i / (n - 1)), points[i]);
} else {
  // getSpacedPoints(n - 1) is `for d in 0..n-1: getPointAt(d / (n - 1))`, and getPointAt(u) is
  // getPoint(getUtoTmapping(u)): the same calls, with t kept for the spacing check.
  for (let i = 0; i < n; i++) {
    const t = curve.getUtoTmapping(i / (n - 1));
    emit(i, t, curve.getPoint(t));
  }
}
fs.writeSync(fd, chunk + "]}\n");
fs.closeSync(fd);
console.error(`three.js (${mode}): ${n} points in ${((performance.now() - t0) / 1000).toFixed(3)} s`);
