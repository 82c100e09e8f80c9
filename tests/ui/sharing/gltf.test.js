// The .glb export, checked by the Khronos glTF Validator and decoded back with
// @gltf-transform/core: its channels are the dense frames to float32 rounding.
import { describe, expect, it } from 'vitest';
import { WebIO } from '@gltf-transform/core';
import validator from 'gltf-validator';
import { densify } from '../../../src/math/path.js';
import { phiToR } from '../../../src/math/rotation.js';
import { rotationOfXYZW } from '../../../src/state/trajectory.js';
import { boxesMesh, continuousQuaternions, motionToGlb } from '../../../src/ui/sharing/gltf.js';
import { defaultKeyframes } from '../../helpers/app.js';
import { expectClose } from '../../helpers/close.js';

/** Float32 rounding of numbers of size up to `scale`, twice over (a product of two roundings). */
const f32 = (scale) => 2 * scale * 2 ** -23;

async function exportAndRead(keyframes, options) {
  const frames = densify(keyframes, { levels: options.levels, scheme: options.scheme, closed: options.closed }); // prettier-ignore
  const glb = await motionToGlb(frames, { ...options, keyframes });
  const report = await validator.validateBytes(glb);
  const doc = await new WebIO().readBinary(glb);
  return { frames, glb, report, doc };
}

function channelsOf(doc) {
  const animation = doc.getRoot().listAnimations()[0];
  const byPath = Object.fromEntries(animation.listChannels().map((c) => [c.getTargetPath(), c]));
  return {
    animation,
    node: byPath.rotation.getTargetNode(),
    times: byPath.translation.getSampler().getInput().getArray(),
    translations: byPath.translation.getSampler().getOutput().getArray(),
    quaternions: byPath.rotation.getSampler().getOutput().getArray(),
  };
}

describe('motionToGlb', () => {
  it('passes the glTF Validator with no error, warning or info, on an open path', async () => {
    const { report } = await exportAndRead(defaultKeyframes(), { speed: 0.5, levels: 4, scheme: 'four-point' }); // prettier-ignore
    expect(report.issues.numErrors).toBe(0);
    expect(report.issues.numWarnings).toBe(0);
    expect(report.issues.messages).toEqual([]);
  });

  it('passes the validator on a closed path and at the keyframe and level limits', async () => {
    const ring = Array.from({ length: 32 }, (_, i) => {
      const a = (2 * Math.PI * i) / 32;
      return { position: [5 * Math.cos(a), 5 * Math.sin(a), 0], rotation: Array.from(phiToR([0, 0, a + 3])) }; // prettier-ignore
    });
    const { report, doc } = await exportAndRead(ring, { speed: 8, levels: 8, scheme: 'slerp', closed: true }); // prettier-ignore
    expect(report.issues.numErrors).toBe(0);
    expect(report.issues.numWarnings).toBe(0);
    expect(channelsOf(doc).times.length).toBe(32 * 256 + 1);
  });

  it('samples every dense frame, at i · step / speed seconds', async () => {
    const { frames, doc } = await exportAndRead(defaultKeyframes(), { speed: 0.5, levels: 4, scheme: 'four-point' }); // prettier-ignore
    const { times, translations } = channelsOf(doc);
    expect(times.length).toBe(frames.positions.length);
    expect(times[16]).toBe(2);
    expect(times.at(-1)).toBe(6);
    frames.positions.forEach((p, i) => expectClose(translations.subarray(3 * i, 3 * i + 3), p, f32(4))); // prettier-ignore
  });

  it('decodes to the dense rotations to float32 rounding, quaternions in x, y, z, w order', async () => {
    const keyframes = defaultKeyframes();
    const { frames, doc } = await exportAndRead(keyframes, { speed: 1, levels: 3, scheme: 'log-exp' }); // prettier-ignore
    const { quaternions } = channelsOf(doc);
    frames.rotations.forEach((R, i) => {
      expectClose(rotationOfXYZW(quaternions.subarray(4 * i, 4 * i + 4)), R, 4 * f32(1));
    });
    // A quarter turn about z has x = y = 0 and z = w = √½ in glTF's order.
    const quarter = [
      { position: [0, 0, 0], rotation: Array.from(phiToR([0, 0, Math.PI / 2])) },
      { position: [1, 0, 0], rotation: Array.from(phiToR([0, 0, Math.PI / 2])) },
    ];
    const q = channelsOf((await exportAndRead(quarter, { speed: 1, levels: 0, scheme: 'linear' })).doc).quaternions; // prettier-ignore
    expectClose(q.subarray(0, 4), [0, 0, Math.SQRT1_2, Math.SQRT1_2], f32(1));
  });

  it('keeps consecutive quaternions on the same side, through a full turn', async () => {
    const turn = Array.from({ length: 5 }, (_, i) => ({ position: [i, 0, 0], rotation: Array.from(phiToR([0, 0, (i * Math.PI) / 2])) })); // prettier-ignore
    const { doc } = await exportAndRead(turn, { speed: 1, levels: 2, scheme: 'slerp' });
    const { quaternions } = channelsOf(doc);
    for (let i = 4; i < quaternions.length; i += 4) {
      let dot = 0;
      for (let k = 0; k < 4; k++) dot += quaternions[i + k] * quaternions[i - 4 + k];
      expect(dot).toBeGreaterThan(0.9);
    }
    // The last frame is a full turn: the same rotation as the first, with −q.
    expect(quaternions.at(-1)).toBeCloseTo(-1, 6);
  });

  it('repeats the first frame at the end of a closed path, one interval later', async () => {
    const loop = defaultKeyframes();
    const { frames, doc } = await exportAndRead(loop, { speed: 2, levels: 2, scheme: 'four-point', closed: true }); // prettier-ignore
    const { times, translations } = channelsOf(doc);
    expect(times.length).toBe(frames.positions.length + 1);
    expect(times.at(-1)).toBe(loop.length / 2);
    expectClose(translations.subarray(-3), frames.positions[0], f32(4));
  });

  it('puts a marker node at each keyframe and turns the page’s z-up scene upright', async () => {
    const keyframes = defaultKeyframes();
    const { doc } = await exportAndRead(keyframes, { speed: 1, levels: 2, scheme: 'linear' });
    const root = doc.getRoot().listScenes()[0].listChildren()[0];
    expectClose(root.getRotation(), [-Math.SQRT1_2, 0, 0, Math.SQRT1_2], 1e-7);
    const markers = root.listChildren().filter((n) => n.getName().startsWith('keyframe'));
    expect(markers.map((n) => n.getName())).toEqual(keyframes.map((_, i) => `keyframe ${i + 1}`));
    markers.forEach((n, i) => {
      expectClose(n.getTranslation(), keyframes[i].position, 0);
      expectClose(rotationOfXYZW(n.getRotation()), keyframes[i].rotation, 1e-12);
    });
  });
});

describe('boxesMesh', () => {
  it('makes 24 vertices and 12 outward-facing triangles a box', () => {
    const { positions, normals, indices } = boxesMesh([{ centre: [1, 2, 3], size: [2, 4, 6] }], 1);
    expect(positions.length).toBe(72);
    expect(indices.length).toBe(36);
    for (let t = 0; t < 36; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => Array.from(positions.subarray(3 * indices[t + k], 3 * indices[t + k] + 3))); // prettier-ignore
      const e1 = a.map((x, k) => b[k] - x);
      const e2 = a.map((x, k) => c[k] - x);
      const cross = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]; // prettier-ignore
      const n = Array.from(normals.subarray(3 * indices[t], 3 * indices[t] + 3));
      expect(cross[0] * n[0] + cross[1] * n[1] + cross[2] * n[2]).toBeGreaterThan(0);
    }
    expect(Math.min(...positions.filter((_, i) => i % 3 === 2))).toBe(0);
    expect(Math.max(...positions.filter((_, i) => i % 3 === 2))).toBe(6);
  });
});

describe('continuousQuaternions', () => {
  it('flips a quaternion that would jump to the other side', () => {
    const q = continuousQuaternions([phiToR([0, 0, 3]), phiToR([0, 0, -3])]);
    expect(q[3] * q[7] + q[2] * q[6]).toBeGreaterThan(0);
  });
});
