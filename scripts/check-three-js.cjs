#!/usr/bin/env node
// By-hand check, not part of CI (docs/arc-length.md, "Matching three.js"): the per-frame speed error of
// three.js's CatmullRomCurve3.getPointAt on a path's frame grid, beside flythrough's own parameters for
// `--arc-length chord-table:200:linear` on the same curve. Needs three from npm, outside the repo:
//
//   npm install --prefix /tmp/three-check three
//   build/src/app/flythrough sample PATH.json --arc-length chord-table:200:linear > /tmp/ours.csv
//   NODE_PATH=/tmp/three-check/node_modules node scripts/check-three-js.cjs PATH.json /tmp/ours.csv
//
// PATH.json must be uniform Catmull-Rom ("type": "catmull-rom", three's 'catmullrom' with tension 0.5:
// the same cubic, end points extrapolated the same way), arc-length timing with a linear ease, no
// tangents given. The reference arc length is independent of both: 16-point Gauss-Legendre on 1024
// pieces per segment of |dP/dt| by central differences (h = 1e-6, relative error ~1e-10).
'use strict';
const fs = require('fs');
const THREE = require('three');

const [pathFile, oursCsv] = process.argv.slice(2);
const spec = JSON.parse(fs.readFileSync(pathFile, 'utf8'));
const closed = !!spec.curve.closed;
const points = spec.curve.points.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
const curve = new THREE.CatmullRomCurve3(points, closed, 'catmullrom', 0.5);
const segments = points.length - (closed ? 0 : 1);
const fps = spec.fps || 30;

// Frames as flythrough's frame_times: k / fps for k = 0 .. floor(duration fps), a closed loop without
// its last frame when that falls on duration.
let count = Math.floor(spec.duration * fps + 1e-9) + 1;
if (closed && Math.abs((count - 1) / fps - spec.duration) <= 1e-9 * spec.duration) count -= 1;
const fractions = [];
for (let k = 0; k < count; k++) fractions.push(Math.min(k / fps, spec.duration) / spec.duration);

// Gauss-Legendre nodes on [-1, 1] by Newton on the Legendre recurrence.
function gaussLegendre(n) {
  const x = [], w = [];
  for (let i = 0; i < n; i++) {
    let z = Math.cos(Math.PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1, p1 = z;
      for (let k = 2; k <= n; k++) [p0, p1] = [p1, ((2 * k - 1) * z * p1 - (k - 1) * p0) / k];
      dp = n * (z * p1 - p0) / (z * z - 1);
      const dz = p1 / dp;
      z -= dz;
      if (Math.abs(dz) < 1e-16) break;
    }
    x.push(z);
    w.push(2 / ((1 - z * z) * dp * dp));
  }
  return [x, w];
}
const [gx, gw] = gaussLegendre(16);
const pieces = 1024;
const h = 1e-6 / segments;  // in three's t, one step of 1e-6 in the segment's own parameter
function speed(t) {
  const a = curve.getPoint(Math.max(0, t - h)), b = curve.getPoint(Math.min(1, t + h));
  return a.distanceTo(b) / (Math.min(1, t + h) - Math.max(0, t - h));
}
function integrate(t0, t1) {
  let sum = 0;
  const half = (t1 - t0) / 2, mid = (t0 + t1) / 2;
  for (let i = 0; i < gx.length; i++) sum += gw[i] * speed(mid + half * gx[i]);
  return sum * half;
}
// s_ref at a global t: whole pieces from a cumulative table, then the partial piece.
const step = 1 / (segments * pieces);
const cumulative = [0];
for (let j = 0; j < segments * pieces; j++) cumulative.push(cumulative[j] + integrate(j * step, (j + 1) * step));
const total = cumulative[cumulative.length - 1];
function sRef(t) {
  const j = Math.min(Math.floor(t / step), segments * pieces - 1);
  return cumulative[j] + integrate(j * step, t);
}

function worstSpeedError(ts) {
  const mean = total * (fractions[fractions.length - 1] - fractions[0]) / (fractions.length - 1);
  let worst = 0;
  for (let k = 0; k + 1 < ts.length; k++) {
    const intended = total * (fractions[k + 1] - fractions[k]);
    worst = Math.max(worst, Math.abs(sRef(ts[k + 1]) - sRef(ts[k]) - intended) / mean);
  }
  return worst;
}

const three = fractions.map((u) => curve.getUtoTmapping(u));
console.log(`three ${THREE.REVISION}: ${segments} segments, ${count} frames, L_ref ${total}`);
console.log(`three.js getPointAt: length ${curve.getLength()}, worst frame speed error ${worstSpeedError(three)}`);
if (oursCsv) {
  const rows = fs.readFileSync(oursCsv, 'utf8').trim().split('\n');
  const header = rows.shift().split(',');
  const column = header.indexOf('param');
  const ours = rows.map((r) => Number(r.split(',')[column]) / segments);  // flythrough's param in three's t
  let diff = 0;
  for (let k = 0; k < ours.length; k++) diff = Math.max(diff, Math.abs(ours[k] - three[k]) * segments);
  console.log(`flythrough sample:   ${ours.length} frames, worst frame speed error ${worstSpeedError(ours)}`);
  console.log(`max |param_flythrough - ${segments} t_three| over the frames: ${diff}`);
}
