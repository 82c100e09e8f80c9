/**
 * The page's one seeded random generator (mulberry32) and the random rotations drawn with it,
 * so that the self-check's "random" rotations and the write-up's random sets are the same on
 * every run, and a failure can be reproduced from the input shown.
 */

/**
 * Returns a function that yields uniform numbers in [0, 1) from the 32-bit seed (mulberry32).
 * @param {number} seed
 * @returns {() => number}
 */
export function seededRandom(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * Returns a uniformly distributed unit 3-vector drawn with `random`.
 * @param {() => number} random
 * @returns {number[]}
 */
export function randomAxis(random) {
  for (;;) {
    const x = 2 * random() - 1;
    const y = 2 * random() - 1;
    const z = 2 * random() - 1;
    const n = Math.hypot(x, y, z);
    // Rejection from the cube keeps the direction uniform; tiny n would amplify rounding.
    if (n > 1e-3 && n <= 1) return [x / n, y / n, z / n];
  }
}

/**
 * Returns a rotation vector with a uniform axis and an angle uniform in [minAngle, maxAngle).
 * @param {() => number} random
 * @param {number} minAngle
 * @param {number} maxAngle
 * @returns {number[]}
 */
export function randomPhi(random, minAngle, maxAngle) {
  const u = randomAxis(random);
  const theta = minAngle + (maxAngle - minAngle) * random();
  return [theta * u[0], theta * u[1], theta * u[2]];
}
