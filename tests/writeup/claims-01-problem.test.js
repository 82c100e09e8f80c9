// Section 1, "The problem": each sentence that states a fact about rotations, computed.
import { describe, expect } from 'vitest';
import { angularVelocities, slerp } from '../../src/math/geodesic.js';
import {
  angleBetween,
  apply,
  det,
  multiply,
  orthogonalityError,
  phiToR,
  RToPhi,
  transpose,
} from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/01-problem.md');
const R = phiToR([0.3, -0.8, 0.5]);
const G = phiToR([0, 0, Math.PI / 2]);

describe('section 1: the problem', () => {
  claim(
    'A rotation matrix must keep two promises, $\\mathbf{R}^\\mathsf{T}\\mathbf{R} = \\mathbf{I}$ (lengths and angles are kept) and $\\det \\mathbf{R} = 1$ (no mirror image).',
    () => {
      expect(orthogonalityError(R)).toBeLessThan(1e-15);
      expectClose(det(R), 1, 1e-15);
    },
  );
  claim(
    'an average of points on a curved set falls off it, as the midpoint of two points on a circle lies inside the circle.',
    () => {
      // The entrywise average of two rotations 60° apart: not orthogonal, det below 1.
      const A = phiToR([0, 0, Math.PI / 6]);
      const B = phiToR([0, 0, -Math.PI / 6]);
      const mean = A.map((x, e) => (x + B[e]) / 2);
      expectClose(det(mean), Math.cos(Math.PI / 6) ** 2, 1e-15);
      expect(orthogonalityError(mean)).toBeGreaterThan(0.1);
    },
  );
  claim(
    'the first column is where its nose points, the third where its top points.',
    () => {
      expectClose(apply(R, [1, 0, 0]), [R[0], R[1], R[2]], 0);
      expectClose(apply(R, [0, 0, 1]), [R[6], R[7], R[8]], 0);
    },
  );
  claim(
    'Multiplying on the left, $\\mathbf{G}\\mathbf{R}$, turns the object by $\\mathbf{G}$ about the world’s axes; on the right, $\\mathbf{R}\\mathbf{G}$, about its own axes.',
    () => {
      // G R: each of the object's axes (the columns) turned by G in world coordinates.
      const left = multiply(G, R);
      for (let c = 0; c < 3; c++) {
        expectClose(left.slice(3 * c, 3 * c + 3), apply(G, R.slice(3 * c, 3 * c + 3)), 1e-15);
      }
      // R G: turning about the object's own z axis keeps that axis (its top) where it was.
      expectClose(multiply(R, G).slice(6, 9), R.slice(6, 9), 1e-15);
      // The two orders differ: world axes are not the object's own.
      expect(angleBetween(multiply(G, R), multiply(R, G))).toBeGreaterThan(0.1);
    },
  );
  claim(
    '$\\mathbf{R}_j = \\mathbf{R}_i\\,(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_j)$',
    () => {
      const Rj = phiToR([1, 2, -0.5]);
      expectClose(multiply(R, multiply(transpose(R), Rj)), Rj, 1e-15);
    },
  );
  claim(
    'the natural motion turns at a constant angular velocity $\\boldsymbol\\omega$ (one fixed axis, one steady rate) along the shortest arc, the geodesic',
    () => {
      const Rj = phiToR([1, 2, -0.5]);
      const frames = Array.from({ length: 17 }, (_, k) => slerp(R, Rj, k / 16));
      const omega = angularVelocities(frames, 1 / 16);
      for (let k = 1; k < 16; k++) expectClose(omega.slice(3 * k, 3 * k + 3), omega.slice(0, 3), 1e-12); // prettier-ignore
      // The shortest arc: its length is the angle between the two, below π.
      const speed = Math.hypot(omega[0], omega[1], omega[2]);
      expectClose(speed, angleBetween(R, Rj), 1e-12);
    },
  );
  claim(
    'A straight line from $\\vec\\phi_i$ to $\\vec\\phi_{i+1}$ is a geodesic only when the two are parallel (the same axis through $\\mathbf{I}$).',
    () => {
      const lineMidpoint = (a, b) => phiToR(a.map((x, k) => (x + b[k]) / 2));
      const parallel = [
        [0.2, 0.4, -0.2],
        [0.6, 1.2, -0.6],
      ];
      const tilted = [
        [1.2, 0, 0],
        [0, 1.2, 0],
      ];
      const gap = ([a, b]) => angleBetween(lineMidpoint(a, b), slerp(phiToR(a), phiToR(b), 0.5));
      expect(gap(parallel)).toBeLessThan(1e-15);
      expect(gap(tilted)).toBeGreaterThan(0.05);
      expectClose(RToPhi(phiToR(parallel[1])), parallel[1], 1e-15);
    },
  );
  everyNumberQuoted();
});
