// Student subdivide functions, as the source text a student would paste into the panel (after
// their phiToR and RTophi). Shared by the unit tests and the browser tests. Each broken one
// is the correct one with one mistake.
import { CORRECT } from './students.js';

/** The 4-point rule on x and φ (eqs. 3–5), ends repeated, in the assignment's shapes. */
export const SUBDIVIDE = `
function subdivide(positions, rotations) {
  const n = positions.length - 1;
  const phis = rotations.map((R) => RTophi(R));
  const at = (list, i) => list[Math.min(Math.max(i, 0), n)];
  const rule = (a, b, c, d) => a.map((_, k) => (-a[k] + 9 * b[k] + 9 * c[k] - d[k]) / 16);
  const x = [];
  const R = [];
  for (let i = 0; i <= n; i++) {
    x.push(positions[i]);
    R.push(rotations[i]);
    if (i === n) break;
    x.push(rule(at(positions, i - 1), positions[i], positions[i + 1], at(positions, i + 2)));
    R.push(phiToR(rule(at(phis, i - 1), phis[i], phis[i + 1], at(phis, i + 2))));
  }
  return { positions: x, rotations: R };
}
`;

/** The linear rule on x and φ (eqs. 1, 2). */
export const SUBDIVIDE_LINEAR = `
function subdivideLinear(positions, rotations) {
  const n = positions.length - 1;
  const phis = rotations.map((R) => RTophi(R));
  const mid = (a, b) => a.map((v, k) => (v + b[k]) / 2);
  const x = [];
  const R = [];
  for (let i = 0; i <= n; i++) {
    x.push(positions[i]);
    R.push(rotations[i]);
    if (i === n) break;
    x.push(mid(positions[i], positions[i + 1]));
    R.push(phiToR(mid(phis[i], phis[i + 1])));
  }
  return { positions: x, rotations: R };
}
`;

/** The 4-point rule on x and on the nine entries of R (eq. 6), without any conversion. */
export const SUBDIVIDE_DIRECT = `
function subdivideDirect(positions, rotations) {
  const n = positions.length - 1;
  const at = (list, i) => list[Math.min(Math.max(i, 0), n)];
  const rule = (a, b, c, d) => a.map((_, k) => (-a[k] + 9 * b[k] + 9 * c[k] - d[k]) / 16);
  const x = [];
  const R = [];
  for (let i = 0; i <= n; i++) {
    x.push(positions[i]);
    R.push(rotations[i]);
    if (i === n) break;
    x.push(rule(at(positions, i - 1), positions[i], positions[i + 1], at(positions, i + 2)));
    const [A, B, C, D] = [at(rotations, i - 1), rotations[i], rotations[i + 1], at(rotations, i + 2)];
    R.push([0, 1, 2].map((r) => rule(A[r], B[r], C[r], D[r])));
  }
  return { positions: x, rotations: R };
}
`;

/** Everything written and right. */
export const ALL_CORRECT = CORRECT + SUBDIVIDE + SUBDIVIDE_LINEAR + SUBDIVIDE_DIRECT;

function replaced(source, from, to) {
  if (!source.includes(from)) throw new Error(`not in the source: ${from}`);
  return source.split(from).join(to);
}

/** Reads the assignment's x(n+1) as an entry past the end, 0 (as a longer Processing array). */
export const SUBDIVIDE_TYPO = replaced(
  replaced(SUBDIVIDE, 'at(positions, i + 2)', '(i + 2 > n ? [0, 0, 0] : positions[i + 2])'),
  'at(phis, i + 2)',
  '(i + 2 > n ? [0, 0, 0] : phis[i + 2])',
);

/** Reads x(n+1) as x(0), wrapping around as for a closed loop. */
export const SUBDIVIDE_TYPO_WRAP = replaced(
  replaced(SUBDIVIDE, 'at(positions, i + 2)', 'positions[(i + 2) % (n + 1)]'),
  'at(phis, i + 2)',
  'phis[(i + 2) % (n + 1)]',
);

/** Writes x(n+1) literally: undefined, and undefined[0] throws at the last interval. */
export const SUBDIVIDE_PAST_END = replaced(SUBDIVIDE, 'at(positions, i + 2)', 'positions[i + 2]');

/** Keeps the assignment's n = 3 (four keyframes): right for one pass, wrong once the list grows. */
export const SUBDIVIDE_FIXED_N = replaced(
  SUBDIVIDE,
  'const n = positions.length - 1;',
  'const n = 3; // the last index, as in the assignment',
);

/** Returns 2n + 2 frames: the loop runs one interval too far (clamped, so it does not throw). */
export const SUBDIVIDE_ONE_TOO_MANY = replaced(
  replaced(SUBDIVIDE, 'if (i === n) break;', ''),
  'positions[i + 1], at(positions',
  'at(positions, i + 1), at(positions',
).replace('phis[i + 1], at(phis', 'at(phis, i + 1), at(phis');

/** Writes the result into the arrays it was given. */
export const SUBDIVIDE_IN_PLACE = replaced(
  SUBDIVIDE,
  'return { positions: x, rotations: R };',
  'positions.splice(0, positions.length, ...x);\n  rotations.splice(0, rotations.length, ...R);\n  return { positions, rotations };',
);

/** Keeps the φ of its last result when it is given that result again, instead of RTophi(R). */
function keepingPhi(source, name) {
  return replaced(
    replaced(
      replaced(
        source,
        'const phis = rotations.map((R) => RTophi(R));',
        'const same = kept && kept.positions.length === positions.length &&\n' +
          '    kept.positions.every((p, i) => p.every((v, k) => v === positions[i][k]));\n' +
          '  const phis = same ? kept.phis : rotations.map((R) => RTophi(R));\n' +
          '  const newPhis = [];',
      ),
      '    R.push(rotations[i]);\n',
      '    R.push(rotations[i]);\n    newPhis.push(phis[i]);\n',
    ),
    'return { positions: x, rotations: R };',
    'kept = { positions: x, phis: newPhis };\n  return { positions: x, rotations: R };',
  )
    .replace(
      /R\.push\(phiToR\((.*)\)\);/,
      'newPhis.push($1);\n    R.push(phiToR(newPhis[newPhis.length - 1]));',
    ) // prettier-ignore
    .replace(`function ${name}(`, `let kept = null;\nfunction ${name}(`);
}

/** The 4-point subdivide, keeping φ between passes. */
export const SUBDIVIDE_PHI_KEPT = keepingPhi(SUBDIVIDE, 'subdivide');

/** The linear subdivide, keeping φ between passes. */
export const SUBDIVIDE_LINEAR_PHI_KEPT = keepingPhi(SUBDIVIDE_LINEAR, 'subdivideLinear');

/** The linear subdivide reading φ(min(i + 1, 3)): right for four keyframes, wrong past them. */
export const SUBDIVIDE_LINEAR_FIXED_PHI = replaced(
  SUBDIVIDE_LINEAR,
  'mid(phis[i], phis[i + 1])',
  'mid(phis[i], phis[Math.min(i + 1, 3)])',
);

/** subdivideDirect written as the 4-point rule on φ: its frames are rotations. */
export const SUBDIVIDE_DIRECT_AS_PHI = replaced(SUBDIVIDE, 'function subdivide(', 'function subdivideDirect('); // prettier-ignore
