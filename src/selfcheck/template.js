/** The code the panel starts with: the assignment's two functions, to be completed. */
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
`;
