/**
 * The code the panel starts with: the assignment's two functions, to be completed, and the
 * subdivide functions in a comment, to be uncommented when the student gets to them.
 */
export const TEMPLATE = `// Complete the two functions of the assignment, in JavaScript.
// phi is an array of 3 numbers, phi = theta * u; phiToR is Rodrigues' formula (eq. 6.2).
// R is a 3×3 array of rows: R[i][j] is row i, column j.

function phiToR(phi) {
  const R = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  // …
  return R;
}

function RTophi(R) {
  const phi = [0, 0, 0];
  // θ from eq. (5.8), the axis u from eq. (6.8), then phi = θu.
  // …
  return phi;
}

// When you get to subdivide(), write it here too (each one is optional, and each is checked
// on its own). positions is a list of [x, y, z], rotations a list of R (3 rows of 3); n + 1
// frames in, 2n + 1 out: the given ones at the even indices, a new one between each two.
// Remove the /* and */ around a function to have it checked.
/*
function subdivide(positions, rotations) {
  // The 4-point rule on x and on phi (eqs. 3-5), with your phiToR and RTophi.
  const n = positions.length - 1;
  const phis = rotations.map((R) => RTophi(R));
  const newPositions = [];
  const newRotations = [];
  for (let i = 0; i <= n; i++) {
    newPositions.push(positions[i]);
    newRotations.push(rotations[i]);
    if (i === n) break;
    // At the ends, a missing neighbour is the end value itself (x(-1) = x(0), x(n+1) = x(n)).
    const x = [0, 0, 0]; // … eq. (3)
    const phi = [0, 0, 0]; // … eq. (4)
    newPositions.push(x);
    newRotations.push(phiToR(phi));
  }
  return { positions: newPositions, rotations: newRotations };
}

function subdivideLinear(positions, rotations) {
  // Extra credit: the linear rule, eqs. (1) and (2).
}

function subdivideDirect(positions, rotations) {
  // The second copy of the assignment: eq. (6) on the nine entries of R, no phi.
}
*/
`;
