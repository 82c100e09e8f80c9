// The current motion as a glTF 2.0 binary (.glb), for three.js, Blender, model-viewer and
// other tools: the moving object's mesh (the plane of src/sketch/poseModel.js, as boxes) on a
// node animated by one animation whose translation and rotation channels hold every dense
// frame, the keyframes as small marker nodes, and the path as a line strip. Written with
// @gltf-transform/core, which the page loads only when the download is asked for.
//
// Times are seconds at the page's playback speed (trajectory.js's frameTimes); a closed path
// repeats its first frame at the end, so the loop closes. glTF's quaternions are x, y, z, w
// (src/math's are w, x, y, z; trajectory.js converts), made sign-continuous from frame to
// frame so that a viewer's SLERP between samples takes the short way. glTF's up axis is +y
// and the page's is +z: a root node turns the scene upright, and every node below it keeps
// the page's own coordinates, so the channels are the dense frames themselves.
import { Document, WebIO } from '@gltf-transform/core';
import { KEYFRAME_COLOR, OBJECT_COLOR } from '../../sketch/poseLayer.js';
import { MODEL_SCALE, PLANE_BOXES } from '../../sketch/poseModel.js';
import { frameTimes, quaternionXYZW } from '../../state/trajectory.js';

/** The trim's colour (nose and fin). */
const TRIM_COLOR = [0.2, 0.25, 0.35];

/** Edge of a keyframe marker cube, in world units. */
const MARKER_SIZE = 0.25;

/** The rotation x, y, z, w of the root node: −90° about x, so the page's +z is glTF's +y. */
const Z_UP_TO_Y_UP = [-Math.SQRT1_2, 0, 0, Math.SQRT1_2];

/**
 * @typedef {import('../../state/trajectory.js').DenseFrames} DenseFrames
 * @typedef {import('../../math/types.js').KeyframeLike} KeyframeLike
 */

/**
 * Vertices, normals and triangle indices of axis-aligned boxes, 24 vertices a box (each face
 * its own four, for flat normals), counter-clockwise seen from outside.
 * @param {{ centre: number[], size: number[] }[]} boxes
 * @param {number} scale
 * @returns {{ positions: Float32Array, normals: Float32Array, indices: Uint16Array }}
 */
export function boxesMesh(boxes, scale) {
  const positions = [];
  const normals = [];
  const indices = [];
  for (const { centre, size } of boxes) {
    for (let axis = 0; axis < 3; axis++) {
      for (const sign of [1, -1]) {
        // u, v span the face so that u × v points along the outward normal.
        const u = (axis + (sign > 0 ? 1 : 2)) % 3;
        const v = (axis + (sign > 0 ? 2 : 1)) % 3;
        const base = positions.length / 3;
        for (const [a, b] of [
          [-1, -1],
          [1, -1],
          [1, 1],
          [-1, 1],
        ]) {
          // prettier-ignore
          const p = [0, 0, 0];
          p[axis] = sign;
          p[u] = a;
          p[v] = b;
          for (let k = 0; k < 3; k++) positions.push((centre[k] + (p[k] * size[k]) / 2) * scale);
          const n = [0, 0, 0];
          n[axis] = sign;
          normals.push(...n);
        }
        indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
      }
    }
  }
  return {
    positions: new Float32Array(positions),
    normals: new Float32Array(normals),
    indices: new Uint16Array(indices),
  };
}

/**
 * The rotation of each frame as x, y, z, w, each quaternion on the side of the previous one
 * (q and −q are the same rotation), flat.
 * @param {ArrayLike<ArrayLike<number>>} rotations
 * @returns {Float32Array}
 */
export function continuousQuaternions(rotations) {
  const out = new Float32Array(rotations.length * 4);
  let previous = null;
  for (let i = 0; i < rotations.length; i++) {
    let q = quaternionXYZW(rotations[i]);
    if (
      previous &&
      q[0] * previous[0] + q[1] * previous[1] + q[2] * previous[2] + q[3] * previous[3] < 0
    ) {
      // prettier-ignore
      q = q.map((c) => -c);
    }
    out.set(q, 4 * i);
    previous = q;
  }
  return out;
}

/**
 * The .glb bytes of the motion: `frames` (the page's dense frames, rotations column-major)
 * at `speed` keyframe intervals a second, with `keyframes` as markers; `closed` repeats the
 * first frame at the end.
 * @param {DenseFrames} frames
 * @param {{ speed: number, keyframes: KeyframeLike[], closed?: boolean, scheme?: string }} options
 * @returns {Promise<Uint8Array>}
 */
export async function motionToGlb(frames, { speed, keyframes, closed = false, scheme = '' }) {
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'pose-interpolation';
  const buffer = doc.createBuffer();
  const accessor = (
    /** @type {import('@gltf-transform/core').GLTF.AccessorType} */ type,
    /** @type {Float32Array | Uint16Array} */ array,
  ) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const material = (/** @type {string} */ name, /** @type {number[]} */ rgb) =>
    doc.createMaterial(name).setBaseColorFactor([rgb[0], rgb[1], rgb[2], 1]).setRoughnessFactor(0.7).setMetallicFactor(0); // prettier-ignore
  const solid = (
    /** @type {string} */ name,
    /** @type {{ centre: number[], size: number[] }[]} */ boxes,
    /** @type {import('@gltf-transform/core').Material} */ mat,
  ) => {
    const mesh = boxesMesh(boxes, 1);
    return doc
      .createPrimitive()
      .setAttribute('POSITION', accessor('VEC3', mesh.positions))
      .setAttribute('NORMAL', accessor('VEC3', mesh.normals))
      .setIndices(accessor('SCALAR', mesh.indices))
      .setMaterial(mat)
      .setName(name);
  };

  const scaled = (/** @type {string} */ part) =>
    PLANE_BOXES.filter((b) => b.part === part).map((b) => ({
      centre: b.centre.map((c) => c * MODEL_SCALE),
      size: b.size.map((s) => s * MODEL_SCALE),
    }));
  const planeMesh = doc
    .createMesh('plane')
    .addPrimitive(solid('body', scaled('body'), material('body', OBJECT_COLOR)))
    .addPrimitive(solid('trim', scaled('trim'), material('trim', TRIM_COLOR)));
  const object = doc.createNode('object').setMesh(planeMesh);

  const markerMesh = doc
    .createMesh('keyframe marker')
    .addPrimitive(
      solid(
        'marker',
        [{ centre: [0, 0, 0], size: [MARKER_SIZE, MARKER_SIZE, MARKER_SIZE] }],
        material('keyframe', KEYFRAME_COLOR),
      ),
    );
  const markers = keyframes.map((kf, i) =>
    doc
      .createNode(`keyframe ${i + 1}`)
      .setMesh(markerMesh)
      .setTranslation([kf.position[0], kf.position[1], kf.position[2]])
      .setRotation(/** @type {[number, number, number, number]} */ (quaternionXYZW(kf.rotation))),
  );

  const count = frames.positions.length;
  const sampled = closed ? count + 1 : count;
  const frameAt = (/** @type {number} */ i) => (i < count ? i : 0);
  const times = frameTimes(frames, speed);
  if (closed) times.push((count * frames.step) / speed);
  const translations = new Float32Array(sampled * 3);
  const rotations = [];
  for (let i = 0; i < sampled; i++) {
    const p = frames.positions[frameAt(i)];
    translations.set([p[0], p[1], p[2]], 3 * i);
    rotations.push(frames.rotations[frameAt(i)]);
  }
  const input = accessor('SCALAR', new Float32Array(times));
  const sampler = (/** @type {import('@gltf-transform/core').Accessor} */ output) =>
    doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation('LINEAR');
  const move = sampler(accessor('VEC3', translations));
  const turn = sampler(accessor('VEC4', continuousQuaternions(rotations)));
  doc
    .createAnimation(scheme ? `motion (${scheme})` : 'motion')
    .addSampler(move)
    .addSampler(turn)
    .addChannel(
      doc.createAnimationChannel().setTargetNode(object).setTargetPath('translation').setSampler(move), // prettier-ignore
    )
    .addChannel(
      doc.createAnimationChannel().setTargetNode(object).setTargetPath('rotation').setSampler(turn), // prettier-ignore
    );
  object.setTranslation([translations[0], translations[1], translations[2]]);
  object.setRotation(/** @type {[number, number, number, number]} */ (Array.from(continuousQuaternions([rotations[0]])))); // prettier-ignore

  const pathPositions = new Float32Array(sampled * 3);
  pathPositions.set(translations);
  const pathMesh = doc.createMesh('path').addPrimitive(
    doc
      .createPrimitive()
      .setMode(3) // LINE_STRIP
      .setAttribute('POSITION', accessor('VEC3', pathPositions))
      .setMaterial(material('path', [0.13, 0.55, 0.9]))
      .setName('path'),
  );

  const root = doc
    .createNode('page axes (z up)')
    .setRotation(/** @type {[number, number, number, number]} */ (Z_UP_TO_Y_UP))
    .addChild(object)
    .addChild(doc.createNode('path').setMesh(pathMesh));
  markers.forEach((m) => root.addChild(m));
  doc.createScene('motion').addChild(root);
  doc.getRoot().setDefaultScene(doc.getRoot().listScenes()[0]);
  return new WebIO().writeBinary(doc);
}
