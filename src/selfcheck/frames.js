/**
 * Frames `{ positions, rotations }` (arrays of Float64Array(3) and Float64Array(9)) packed
 * into two flat Float64Arrays, so that a worker can hand thousands of them to the page in
 * one transfer, and unpacked again with every number checked.
 */

/**
 * Returns `{ count, positions: Float64Array(3n), rotations: Float64Array(9n) }`.
 * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} frames
 */
export function packFrames({ positions, rotations }) {
  const count = positions.length;
  const flatPositions = new Float64Array(3 * count);
  const flatRotations = new Float64Array(9 * count);
  for (let i = 0; i < count; i++) {
    flatPositions.set(positions[i], 3 * i);
    flatRotations.set(rotations[i], 9 * i);
  }
  return { count, positions: flatPositions, rotations: flatRotations };
}

/**
 * Returns `{ positions, rotations }` from packed frames, the arrays views into the packed
 * buffers. Throws a RangeError when the sizes disagree or a number is not finite, so that a
 * broken result never reaches the sketch.
 * @param {unknown} packed as the worker sent it
 */
export function unpackFrames(packed) {
  /** @type {{ count?: unknown, positions?: unknown, rotations?: unknown }} */
  const { count, positions, rotations } = packed ?? {};
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 1) {
    throw new RangeError('frames: no frame count');
  }
  if (!(positions instanceof Float64Array) || positions.length !== 3 * count) {
    throw new RangeError(`frames: expected ${3 * count} position numbers`);
  }
  if (!(rotations instanceof Float64Array) || rotations.length !== 9 * count) {
    throw new RangeError(`frames: expected ${9 * count} rotation numbers`);
  }
  for (const array of [positions, rotations]) {
    for (let k = 0; k < array.length; k++) {
      if (!Number.isFinite(array[k])) throw new RangeError(`frames: non-finite number at ${k}`);
    }
  }
  return {
    positions: Array.from({ length: count }, (_, i) => positions.subarray(3 * i, 3 * i + 3)),
    rotations: Array.from({ length: count }, (_, i) => rotations.subarray(9 * i, 9 * i + 9)),
  };
}
