// The object whose pose is interpolated: a small plane (nose along its x axis, wings along y,
// fin up z) carrying its own axis triad (x red, y green, z blue), so yaw, pitch and roll are
// all visible. Built once with buildGeometry and drawn by meshLayer.js in any body colour.
import { AXIS_COLORS } from './lineWriters.js';
import { BODY_MARKER, TRIM_MARKER } from './meshLayer.js';

/** Size of the drawn plane relative to its model (about 1 unit long). */
export const MODEL_SCALE = 1.3;
/** Length of the triad arrows in model units. */
export const TRIAD_LENGTH = 0.75;

/** @typedef {import('p5').default} P5 */

/**
 * 0..1 → 0..255.
 * @param {number[]} c [r, g, b]
 * @returns {[number, number, number]}
 */
const rgb = (c) => [Math.round(c[0] * 255), Math.round(c[1] * 255), Math.round(c[2] * 255)];

/**
 * @param {P5} p
 * @param {number} axis 0, 1, 2
 * @param {number[]} color [r, g, b] in 0..1
 */
function arrow(p, axis, color) {
  // p5's cylinder and cone stand along +y; turn them onto the wanted axis.
  p.push();
  if (axis === 0) p.rotateZ(-Math.PI / 2);
  if (axis === 2) p.rotateX(Math.PI / 2);
  p.fill(...rgb(color));
  p.translate(0, TRIAD_LENGTH / 2, 0);
  p.cylinder(0.022, TRIAD_LENGTH, 8, 1);
  p.translate(0, TRIAD_LENGTH / 2 + 0.06, 0);
  p.cone(0.055, 0.13, 10, 1);
  p.pop();
}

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

/**
 * @param {P5} p
 * @param {[number, number, number]} body [r, g, b] in 0..255
 * @param {[number, number, number]} trim [r, g, b] in 0..255
 */
function plane(p, body, trim) {
  for (const { centre, size, part } of PLANE_BOXES) {
    p.push();
    p.translate(centre[0], centre[1], centre[2]);
    p.fill(...(part === 'body' ? body : trim));
    p.box(size[0], size[1], size[2]);
    p.pop();
  }
}

/**
 * The plane with its triad as one p5.Geometry whose body and trim carry meshLayer.js's marker
 * colours, so that one mesh serves every body colour (meshFromGeometry reads it back).
 * @param {P5} p
 * @returns {import('./meshLayer.js').GeometryData}
 */
export function buildPoseMesh(p) {
  const geometry = p.buildGeometry(() => {
    p.noStroke();
    plane(p, BODY_MARKER, TRIM_MARKER);
    AXIS_COLORS.forEach((c, axis) => arrow(p, axis, c));
  });
  // p5 2.4's types leave vertexColors out of p5.Geometry and type the rest as any.
  return /** @type {import('./meshLayer.js').GeometryData} */ (/** @type {unknown} */ (geometry));
}
