// npm run bench: what a drag of one keyframe costs the math core. For each scheme, at 20, 24
// and 32 keyframes × 8 levels (DRAG_SETUPS), a move and a turn of keyframe 10 (the middle, the worst case) by
// densifyUpdate beside the full densify of the same keyframes, timed in the same run (median
// CPU time), after checking that both give the same frames bit for bit.
import { densify, densifyUpdate, SCHEMES } from '../src/math/path.js';
import { phiToR } from '../src/math/rotation.js';
import { cpuTime } from './cpuTime.js';
import { DRAG_SETUPS } from './figures.js';
import { recordFigures } from './record.js';

const LEVELS = 8;
const INDEX = 10;

const time = (fn) => cpuTime(fn, 400, 20);

const setup = (n) =>
  Array.from({ length: n }, (_, i) => ({
    position: [i, Math.sin(i), Math.cos(0.7 * i)],
    rotation: phiToR([Math.sin(i) * 1.4, Math.cos(1.3 * i) * 1.1, 0.15 * i - 1]),
  }));

/** Keyframe INDEX moved (and, with `turn`, turned) a little, differently for each k. */
function edited(keyframes, k, turn) {
  const next = keyframes.slice();
  const base = keyframes[INDEX];
  const t = 1e-3 * (k % 100);
  next[INDEX] = {
    position: [base.position[0] + t, base.position[1], base.position[2]],
    rotation: turn ? phiToR([0.2 + t, -0.4, 1.1]) : base.rotation,
  };
  return next;
}

const sameBits = (a, b) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));

const rows = [];
/** @type {Record<string, [number, number]>} */
const figures = {};
for (const n of DRAG_SETUPS) {
  const keyframes = setup(n);
  for (const { id } of SCHEMES) {
    const options = { scheme: id, levels: LEVELS };
    for (const turn of [false, true]) {
      let frames = densify(keyframes, { ...options, keep: true });
      const check = densifyUpdate(frames, edited(keyframes, 7, turn), options);
      const full = densify(edited(keyframes, 7, turn), options);
      if (!sameBits(check.positionData, full.positionData) || !sameBits(check.rotationData, full.rotationData)) {
        throw new Error(`${id}: the local update differs from densify`);
      } // prettier-ignore
      frames = check;
      const local = time((k) => {
        frames = densifyUpdate(frames, edited(keyframes, k, turn), options);
      });
      const whole = time((k) => densify(edited(keyframes, k, turn), { ...options, keep: true }));
      figures[`${n}x${LEVELS}.${id}.${turn ? 'turn' : 'move'}`] = [local, whole];
      const changed = frames.changed.reduce((sum, [a, b]) => sum + b - a + 1, 0);
      rows.push({
        setup: `${n} × ${LEVELS}`,
        scheme: id,
        drag: turn ? 'move + turn' : 'move',
        'frames changed': changed,
        'update ms': local.toFixed(3),
        'full ms': whole.toFixed(3),
        ratio: `${(local / whole).toFixed(2)}×`,
      });
    }
  }
}
console.log(
  `A drag of keyframe ${INDEX}: densifyUpdate beside densify (keep) of the same keyframes, median CPU ms\n`,
);
console.table(rows);
await recordFigures('update', figures);
