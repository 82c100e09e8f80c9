// Framing the scene: the orbit target and distance that show every given point, for the
// camera's current yaw and pitch, field of view and aspect ratio. Pure numbers (z-up world,
// the orbit of orbitCamera.js); the sketch passes the keyframes and the dense path.
//
// For a camera at distance D from the target, looking along f with right r and up u, a
// point q (relative to the target) at x = q·r, y = q·u, z = −q·f (towards the camera) lies
// D − z in front of the eye, and is inside the picture when |x| ≤ (D − z)·tan(fovX/2) and
// |y| ≤ (D − z)·tan(fovY/2). The smallest such D over every point frames them all.

/** Share of the half-width and half-height the framed points may use (the rest is margin). */
export const FIT_FILL = 0.86;
/** World radius kept around every point: keyframe models reach about this far. */
export const FIT_PADDING = 0.8;

/**
 * The camera's forward, right and up unit vectors for an orbit's yaw and pitch (z up).
 * @param {number} yaw
 * @param {number} pitch
 * @returns {{ forward: number[], right: number[], up: number[] }}
 */
export function orbitAxes(yaw, pitch) {
  const cp = Math.cos(pitch);
  const forward = [-cp * Math.cos(yaw), -cp * Math.sin(yaw), -Math.sin(pitch)];
  // right = forward × z, normalised; up = right × forward.
  const rl = Math.hypot(forward[1], forward[0]);
  const right = [forward[1] / rl, -forward[0] / rl, 0];
  const up = [
    right[1] * forward[2] - right[2] * forward[1],
    right[2] * forward[0] - right[0] * forward[2],
    right[0] * forward[1] - right[1] * forward[0],
  ];
  return { forward, right, up };
}

/**
 * The { target, distance } that frames every point of `data` (flat x, y, z triples, `count`
 * points) for an orbit of `yaw`, `pitch`, a vertical field of view `fovY` (radians) and
 * `aspect` = width / height. `padding` is a world radius kept around each point, `fill` the
 * share of the picture they may use. Null when there is no point.
 * @param {ArrayLike<number>} data
 * @param {number} count
 * @param {{ yaw: number, pitch: number, fovY: number, aspect: number, padding?: number,
 *   fill?: number }} view
 * @returns {{ target: number[], distance: number } | null}
 */
export function fitOrbit(
  data,
  count,
  { yaw, pitch, fovY, aspect, padding = FIT_PADDING, fill = FIT_FILL },
) {
  if (!(count > 0)) return null;
  const { forward, right, up } = orbitAxes(yaw, pitch);
  // The box of the points in camera axes: its centre becomes the target.
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity; // prettier-ignore
  let minZ = Infinity, maxZ = -Infinity; // prettier-ignore
  for (let i = 0; i < count; i++) {
    const px = data[i * 3], py = data[i * 3 + 1], pz = data[i * 3 + 2]; // prettier-ignore
    const x = px * right[0] + py * right[1] + pz * right[2];
    const y = px * up[0] + py * up[1] + pz * up[2];
    const z = -(px * forward[0] + py * forward[1] + pz * forward[2]);
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  const cx = (minX + maxX) / 2, cy = (minY + maxY) / 2, cz = (minZ + maxZ) / 2; // prettier-ignore
  const target = [0, 1, 2].map((k) => cx * right[k] + cy * up[k] - cz * forward[k]);
  const tanY = Math.tan(fovY / 2) * fill;
  const tanX = tanY * aspect;
  let distance = 0;
  for (let i = 0; i < count; i++) {
    const qx = data[i * 3] - target[0];
    const qy = data[i * 3 + 1] - target[1];
    const qz = data[i * 3 + 2] - target[2];
    const x = Math.abs(qx * right[0] + qy * right[1] + qz * right[2]) + padding;
    const y = Math.abs(qx * up[0] + qy * up[1] + qz * up[2]) + padding;
    const z = -(qx * forward[0] + qy * forward[1] + qz * forward[2]) + padding;
    distance = Math.max(distance, z + x / tanX, z + y / tanY);
  }
  return { target, distance };
}
