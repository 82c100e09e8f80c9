// The object whose pose is interpolated: a small plane (nose along its x axis, wings along y,
// fin up z) carrying its own axis triad (x red, y green, z blue), so yaw, pitch and roll are
// all visible. Its triangles are built here once (buildPoseMesh) and drawn by meshLayer.js in
// any body colour. Not with p5's buildGeometry: that was a long task of a phone-class CPU's
// start-up (docs/benchmarks.json: longTasks.paused.longest), for five boxes, three cylinders
// and three cones.
import { AXIS_COLORS } from './lineWriters.js';
import { VERTEX_FLOATS } from './meshLayer.js';

/** Size of the drawn plane relative to its model (about 1 unit long). */
export const MODEL_SCALE = 1.3;
/** Length of the triad arrows in model units. */
export const TRIAD_LENGTH = 0.75;

/**
 * The plane's boxes in model units: centre, size, and whether it is drawn in the body's colour
 * or its trim's. The sketch draws them (buildPoseMesh) and the glTF export writes them.
 * @type {readonly { centre: number[], size: number[], part: 'body' | 'trim' }[]}
 */
export const PLANE_BOXES = [
  { centre: [0, 0, 0], size: [0.9, 0.13, 0.13], part: 'body' }, // fuselage
  { centre: [0.46, 0, 0], size: [0.06, 0.1, 0.1], part: 'trim' }, // nose
  { centre: [0.05, 0, 0.02], size: [0.26, 1.1, 0.03], part: 'body' }, // wings
  { centre: [-0.38, 0, 0.03], size: [0.14, 0.42, 0.025], part: 'body' }, // tail plane
  { centre: [-0.38, 0, 0.15], size: [0.14, 0.025, 0.22], part: 'trim' }, // fin (up = +z)
];

/** Sides of the triad's cylinders and cones. */
const CYLINDER_SIDES = 8;
const CONE_SIDES = 10;
/** The triad's shafts and heads, in model units. */
const SHAFT_RADIUS = 0.022;
const HEAD_RADIUS = 0.055;
const HEAD_LENGTH = 0.13;
/** The gap between a shaft's end and its head's middle. */
const HEAD_GAP = 0.06;

/** Tints of meshLayer.js: the fixed colour, the body's, the trim's. */
const TINT = { own: 0, body: 1, trim: 2 };

/**
 * The plane with its triad, as meshLayer.js draws it: per vertex its position, outward normal,
 * fixed colour (the axes') and tint (TINT).
 * @returns {import('./meshLayer.js').Mesh}
 */
export function buildPoseMesh() {
  /** @type {number[]} */
  const vertices = [];
  /** @type {number[]} */
  const indices = [];
  /** @param {number[]} p @param {number[]} n @param {number[]} color @param {number} tint */
  const vertex = (p, n, color, tint) => {
    vertices.push(p[0], p[1], p[2], n[0], n[1], n[2], color[0], color[1], color[2], tint);
    return vertices.length / VERTEX_FLOATS - 1;
  };
  const black = [0, 0, 0];
  for (const { centre, size, part } of PLANE_BOXES) {
    // Each face: its normal along axis a, its corners spanned by the two other axes.
    for (let a = 0; a < 3; a++) {
      for (const sign of [-1, 1]) {
        const [b, c] = [(a + 1) % 3, (a + 2) % 3];
        const n = [0, 0, 0];
        n[a] = sign;
        const first = vertices.length / VERTEX_FLOATS;
        for (const [sb, sc] of [
          [-1, -1],
          [1, -1],
          [1, 1],
          [-1, 1],
        ]) {
          const p = [...centre];
          p[a] += (sign * size[a]) / 2;
          p[b] += (sb * size[b]) / 2;
          p[c] += (sc * size[c]) / 2;
          vertex(p, n, black, TINT[part]);
        }
        indices.push(first, first + 1, first + 2, first, first + 2, first + 3);
      }
    }
  }
  AXIS_COLORS.forEach((color, axis) => {
    const along = [0, 0, 0];
    along[axis] = 1;
    const u = [0, 0, 0];
    u[(axis + 1) % 3] = 1;
    const v = [0, 0, 0];
    v[(axis + 2) % 3] = 1;
    /** The point `s` along the axis and `r` out at angle `phi`, and the unit radial direction. */
    const at = (/** @type {number} */ s, /** @type {number} */ r, /** @type {number} */ phi) => {
      const radial = [0, 1, 2].map((k) => Math.cos(phi) * u[k] + Math.sin(phi) * v[k]);
      return { p: radial.map((x, k) => s * along[k] + r * x), radial };
    };
    /** A disc at `s` facing `normal` (±along). */
    const disc = (
      /** @type {number} */ s,
      /** @type {number} */ r,
      /** @type {number} */ sides,
      /** @type {number[]} */ normal,
    ) => {
      // prettier-ignore
      const centre = vertex(at(s, 0, 0).p, normal, color, TINT.own);
      for (let k = 0; k < sides; k++) {
        const a = vertex(at(s, r, (2 * Math.PI * k) / sides).p, normal, color, TINT.own);
        const b = vertex(at(s, r, (2 * Math.PI * (k + 1)) / sides).p, normal, color, TINT.own);
        indices.push(centre, a, b);
      }
    };
    const back = along.map((x) => -x);
    // The shaft: a cylinder from the origin to TRIAD_LENGTH, with its ends closed.
    for (let k = 0; k < CYLINDER_SIDES; k++) {
      const corners = [k, k + 1].flatMap((j) => {
        const { p, radial } = at(0, SHAFT_RADIUS, (2 * Math.PI * j) / CYLINDER_SIDES);
        const top = p.map((x, i) => x + TRIAD_LENGTH * along[i]);
        return [vertex(p, radial, color, TINT.own), vertex(top, radial, color, TINT.own)];
      });
      indices.push(corners[0], corners[2], corners[3], corners[0], corners[3], corners[1]);
    }
    disc(0, SHAFT_RADIUS, CYLINDER_SIDES, back);
    disc(TRIAD_LENGTH, SHAFT_RADIUS, CYLINDER_SIDES, along);
    // The head: a cone centred HEAD_GAP past the shaft's end, its tip outward, its base closed.
    const base = TRIAD_LENGTH + HEAD_GAP - HEAD_LENGTH / 2;
    const slant = Math.atan2(HEAD_RADIUS, HEAD_LENGTH);
    const sideNormal = (/** @type {number[]} */ radial) =>
      radial.map((x, k) => x * Math.cos(slant) + along[k] * Math.sin(slant));
    for (let k = 0; k < CONE_SIDES; k++) {
      const a = at(base, HEAD_RADIUS, (2 * Math.PI * k) / CONE_SIDES);
      const b = at(base, HEAD_RADIUS, (2 * Math.PI * (k + 1)) / CONE_SIDES);
      const middle = at(base, HEAD_RADIUS, (2 * Math.PI * (k + 0.5)) / CONE_SIDES);
      const tip = at(base + HEAD_LENGTH, 0, 0).p;
      indices.push(
        vertex(a.p, sideNormal(a.radial), color, TINT.own),
        vertex(b.p, sideNormal(b.radial), color, TINT.own),
        vertex(tip, sideNormal(middle.radial), color, TINT.own),
      );
    }
    disc(base, HEAD_RADIUS, CONE_SIDES, back);
  });
  const Index = vertices.length / VERTEX_FLOATS > 65535 ? Uint32Array : Uint16Array;
  return { vertices: Float32Array.from(vertices), indices: Index.from(indices) };
}
