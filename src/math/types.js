// The JSDoc types shared by the math core and the state (no code). Matrices are gl-matrix's
// mat3 layout, 9 numbers column-major (R[col * 3 + row]); results are Float64Array.

/**
 * @typedef {Float64Array | number[]} Mat3 a 3×3 matrix, 9 numbers, R[col * 3 + row]
 * @typedef {Float64Array | number[]} Vec3 3 numbers
 * @typedef {{ position: Vec3, rotation: Mat3 }} Keyframe a pose: position and rotation matrix
 * @typedef {{ position: ArrayLike<number>, rotation: ArrayLike<number> }} KeyframeLike a pose
 *   as read from a caller: any 3 and 9 numbers (column-major)
 */

export {};
