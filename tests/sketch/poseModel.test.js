import { describe, expect, it } from 'vitest';
import { AXIS_COLORS } from '../../src/sketch/lineWriters.js';
import { VERTEX_FLOATS } from '../../src/sketch/meshLayer.js';
import { buildPoseMesh, PLANE_BOXES, TRIAD_LENGTH } from '../../src/sketch/poseModel.js';

/** The mesh's vertices as { p, n, color, tint }. */
function verticesOf(mesh) {
  const out = [];
  for (let o = 0; o < mesh.vertices.length; o += VERTEX_FLOATS) {
    const v = mesh.vertices.subarray(o, o + VERTEX_FLOATS);
    out.push({ p: [...v.subarray(0, 3)], n: [...v.subarray(3, 6)], color: [...v.subarray(6, 9)], tint: v[9] }); // prettier-ignore
  }
  return out;
}
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const close = (a, b) => a.every((x, k) => Math.abs(x - b[k]) < 1e-6);

describe('buildPoseMesh', () => {
  const mesh = buildPoseMesh();
  const vertices = verticesOf(mesh);

  it('holds five boxes (24 corners each) and three arrows, in whole triangles', () => {
    expect(vertices.filter((v) => v.tint !== 0)).toHaveLength(5 * 24);
    // An arrow: a shaft of 8 sides (4 corners a side) and its two ends (a centre and 8 edges
    // of 2 corners each), a head of 10 sides (3 corners a side) and its base.
    expect(vertices.filter((v) => v.tint === 0)).toHaveLength(3 * (32 + 2 * 17 + 30 + 21));
    expect(mesh.indices.length % 3).toBe(0);
    expect(Math.max(...mesh.indices)).toBeLessThan(vertices.length);
  });

  it('gives every vertex a unit normal', () => {
    for (const { n } of vertices) expect(Math.hypot(...n)).toBeCloseTo(1, 6); // stored as float32
  });

  it('builds each box of PLANE_BOXES with its tint, and faces pointing out of it', () => {
    const boxes = vertices.filter((v) => v.tint !== 0);
    PLANE_BOXES.forEach(({ centre, size, part }, b) => {
      const corners = boxes.slice(b * 24, b * 24 + 24);
      for (const { p, n, tint } of corners) {
        expect(tint).toBe(part === 'body' ? 1 : 2);
        const a = n.findIndex((x) => x !== 0);
        // On its face (half the size out along the normal), inside the box along the others.
        expect(dot(n, p) - dot(n, centre)).toBeCloseTo(size[a] / 2, 6);
        for (let k = 0; k < 3; k++) {
          expect(Math.abs(p[k] - centre[k])).toBeLessThanOrEqual(size[k] / 2 + 1e-6);
        }
      }
    });
  });

  it('points each arrow along its axis in its axis colour, from the origin past TRIAD_LENGTH', () => {
    AXIS_COLORS.forEach((color, axis) => {
      const arrow = vertices.filter((v) => v.tint === 0 && close(v.color, color));
      expect(arrow).toHaveLength(32 + 2 * 17 + 30 + 21);
      const along = arrow.map(({ p }) => p[axis]);
      expect(Math.min(...along)).toBeCloseTo(0, 6);
      // The head: 0.13 long, centred 0.06 past the shaft's end.
      expect(Math.max(...along)).toBeCloseTo(TRIAD_LENGTH + 0.06 + 0.065, 6);
      const radius = arrow.map(({ p }) => Math.hypot(...p.filter((_, k) => k !== axis)));
      expect(Math.max(...radius)).toBeCloseTo(0.055, 6);
      // Lit from outside: a normal never points towards the axis.
      for (const { p, n } of arrow) {
        const radial = p.map((x, k) => (k === axis ? 0 : x));
        expect(dot(n, radial)).toBeGreaterThanOrEqual(-1e-6);
      }
    });
  });
});
