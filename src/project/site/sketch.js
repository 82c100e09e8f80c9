// @ts-nocheck -- a p5 sketch in global mode (as in the p5.js web editor): setup, draw and the
// p5 functions are globals that TypeScript does not know.
/* global KEYFRAMES, LEVELS, CLOSED, SPEED, p5, createCanvas, WEBGL, windowWidth, background,
   orbitControl, ambientLight, directionalLight, push, pop, translate, scale, applyMatrix,
   box, stroke, strokeWeight, noStroke, noFill, fill, line, beginShape, endShape, vertex,
   camera, millis, key, drawingContext, resizeCanvas, phiToR, RTophi, subdivide, subdivideLinear,
   subdivideDirect */
/* exported setup, draw, keyPressed, windowResized, showMode */

// Project 2: interpolation of position and orientation.
// The keyframes (orange) come from keyframes.js; my phiToR and RTophi (and subdivide, if I
// wrote it) are in student.js. Keys 1, 2 and 3 (or the buttons) choose the path:
//   1: linear (eqs. 1, 2), 2: 4-point (eqs. 3-5), 3: the entries of R directly (eq. 6).
// Drag to orbit, scroll to zoom. window.path is the path drawn now.

// p5's friendly errors are for beginners' typos; they are off here (they would slow draw()).
p5.disableFriendlyErrors = true;

let mode = 'four-point';
let pathError = '';
let unit = 60; // pixels per world unit, set from the keyframes in setup()
let centre = [0, 0, 0];

function setup() {
  createCanvas(Math.min(windowWidth - 32, 960), 540, WEBGL);
  document.getElementById('sketch').append(drawingContext.canvas);
  frameSizing();
  showMode(mode);
}

function draw() {
  background(250);
  orbitControl();
  ambientLight(120);
  directionalLight(255, 255, 255, 0.3, 0.6, -1);
  scale(unit);
  translate(-centre[0], -centre[1], -centre[2]);

  drawPath(window.path);
  for (const k of KEYFRAMES) drawPose(k.x, k.R, [253, 125, 20]);
  const frames = window.path.positions.length;
  if (frames > 0) {
    // SPEED keyframe intervals a second, 2^LEVELS frames an interval.
    const perSecond = SPEED * 2 ** LEVELS;
    const i = Math.floor((millis() / 1000) * perSecond) % frames;
    drawPose(window.path.positions[i], window.path.rotations[i], [168, 204, 242]);
  }
}

function keyPressed() {
  if (key === '1') showMode('linear');
  if (key === '2') showMode('four-point');
  if (key === '3') showMode('direct-r');
}

function windowResized() {
  resizeCanvas(Math.min(windowWidth - 32, 960), 540);
}

/** Computes the path of `next` and shows which one is drawn. */
function showMode(next) {
  mode = next;
  pathError = '';
  try {
    window.path = densify(mode);
  } catch (error) {
    pathError = error.message;
    window.path = { positions: [], rotations: [] };
  }
  window.pathMode = mode;
  for (const button of document.querySelectorAll('[data-mode]')) {
    button.setAttribute('aria-pressed', String(button.dataset.mode === mode));
  }
  const status = document.getElementById('sketch-status');
  if (status) status.textContent = pathError || `${modeText(mode)}, ${LEVELS} levels.`;
}

const NAMES = { linear: 'Linear', 'four-point': '4-point', 'direct-r': 'Direct R' };
const OWN_NAMES = {
  linear: 'subdivideLinear',
  'four-point': 'subdivide',
  'direct-r': 'subdivideDirect',
};
let fellBack = '';

function modeText(m) {
  if (fellBack)
    return `${NAMES[m]}: the rule in sketch.js, as my ${OWN_NAMES[m]} failed (${fellBack})`;
  return ownSubdivide(m) ? `${NAMES[m]}: my ${OWN_NAMES[m]}` : `${NAMES[m]}: the rule in sketch.js`;
}

// ---- the path ----

/** The student's own subdivide function for `m` in student.js, or null (open paths only). */
function ownSubdivide(m) {
  if (CLOSED) return null;
  if (m === 'linear') return typeof subdivideLinear === 'function' ? subdivideLinear : null;
  if (m === 'direct-r') return typeof subdivideDirect === 'function' ? subdivideDirect : null;
  return typeof subdivide === 'function' ? subdivide : null;
}

/** The path of mode `m`: my subdivide applied LEVELS times, or the sketch's rule if it fails. */
function densify(m) {
  fellBack = '';
  const own = ownSubdivide(m);
  if (own) {
    try {
      return subdivideTimes(m, own);
    } catch (error) {
      fellBack = error.message;
    }
  }
  return subdivideTimes(m, null);
}

/** The keyframes subdivided LEVELS times by `own`, or by the rule of mode `m` in this file. */
function subdivideTimes(m, own) {
  let positions = KEYFRAMES.map((k) => k.x);
  let rotations = KEYFRAMES.map((k) => k.R);
  for (let level = 0; level < LEVELS; level++) {
    let next;
    if (own) next = own(positions, rotations);
    else if (m === 'direct-r') {
      next = { positions: insert(positions, m), rotations: insertMatrices(rotations) };
    } else {
      next = { positions: insert(positions, m), rotations: insertRotations(rotations, m) };
    }
    const count = 2 * positions.length - (CLOSED ? 0 : 1);
    if (!next || next.positions?.length !== count || next.rotations?.length !== count) {
      throw new Error(`level ${level + 1} did not give one new frame between each two`);
    }
    positions = next.positions;
    rotations = next.rotations;
  }
  return { positions, rotations };
}

/** The value at index i, the ends repeated (open) or wrapped (closed). */
function at(list, i) {
  const n = list.length;
  if (CLOSED) return list[(i + n) % n];
  return list[Math.max(0, Math.min(n - 1, i))];
}

/** The new value between list[i] and list[i + 1]: eq. 1 (linear) or eq. 3 (4-point). */
function between(list, i, m) {
  const a = at(list, i - 1),
    b = at(list, i),
    c = at(list, i + 1),
    d = at(list, i + 2);
  return b.map((_, k) =>
    m === 'linear' ? 0.5 * (b[k] + c[k]) : -(1 / 16) * (a[k] + d[k]) + (9 / 16) * (b[k] + c[k]),
  );
}

/** Each value, with the new one after it (not after the last of an open path). */
function insert(list, m) {
  const out = [];
  for (let i = 0; i < list.length; i++) {
    out.push(list[i]);
    if (CLOSED || i < list.length - 1) out.push(between(list, i, m));
  }
  return out;
}

/** Eqs. 2 and 4: the rule on phi = RTophi(R), back with phiToR; the old R are kept. */
function insertRotations(rotations, m) {
  const phis = rotations.map((R) => checkPhi(RTophi(R)));
  return insert(phis, m).map((phi, k) => (k % 2 === 0 ? rotations[k / 2] : checkR(phiToR(phi))));
}

/** Eq. 6: the 4-point rule on the nine entries of R (the result is not a rotation). */
function insertMatrices(rotations) {
  const flat = rotations.map((R) => [...R[0], ...R[1], ...R[2]]);
  return insert(flat, 'four-point').map((e) => [e.slice(0, 3), e.slice(3, 6), e.slice(6, 9)]);
}

function checkPhi(phi) {
  if (!Array.isArray(phi) || phi.length !== 3) throw new Error('RTophi must return 3 numbers.');
  return phi;
}

function checkR(R) {
  if (
    !Array.isArray(R) ||
    R.length !== 3 ||
    !R.every((row) => Array.isArray(row) && row.length === 3)
  ) {
    throw new Error('phiToR must return 3 rows of 3 numbers.');
  }
  return R;
}

// ---- drawing ----

/** Scales the scene so that every keyframe is in view, around their centre. */
function frameSizing() {
  const xs = KEYFRAMES.map((k) => k.x);
  centre = [0, 1, 2].map((a) => xs.reduce((s, x) => s + x[a], 0) / xs.length);
  const radius = Math.max(
    1,
    ...xs.map((x) => Math.hypot(x[0] - centre[0], x[1] - centre[1], x[2] - centre[2])),
  );
  unit = 280 / radius;
  // The page's z axis is up: look from the front, a little above.
  camera(0, 700, 300, 0, 0, 0, 0, 0, -1);
}

function drawPath(path) {
  noFill();
  stroke(34, 139, 230);
  strokeWeight(2);
  beginShape();
  for (const p of path.positions) vertex(p[0], p[1], p[2]);
  if (CLOSED && path.positions.length > 0) vertex(...path.positions[0]);
  endShape();
}

/** A small plane at x turned by R (rows): nose along its x axis, wings along y, fin up z. */
function drawPose(x, R, color) {
  push();
  translate(x[0], x[1], x[2]);
  // applyMatrix takes 16 numbers column by column.
  applyMatrix(
    R[0][0],
    R[1][0],
    R[2][0],
    0,
    R[0][1],
    R[1][1],
    R[2][1],
    0,
    R[0][2],
    R[1][2],
    R[2][2],
    0,
    0,
    0,
    0,
    1,
  );
  noStroke();
  fill(...color);
  box(0.9, 0.13, 0.13);
  push();
  translate(0.05, 0, 0.02);
  box(0.26, 1.1, 0.03);
  pop();
  push();
  translate(-0.38, 0, 0.12);
  box(0.14, 0.025, 0.22);
  pop();
  strokeWeight(2);
  stroke(230, 50, 50);
  line(0, 0, 0, 0.75, 0, 0);
  stroke(40, 170, 60);
  line(0, 0, 0, 0, 0.75, 0);
  stroke(40, 90, 230);
  line(0, 0, 0, 0, 0, 0.75);
  pop();
}
