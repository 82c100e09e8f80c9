// Step-through: for any frame of the dense path, the pass of subdivision that inserted it (or,
// for an approximating rule, moved it), its parents in the previous pass, their weights and
// values, the end rule where the stencil reaches past an open end, and the result, checked
// against the frame the sketch draws (`app.frames`). What each step did is the scheme's rule's
// own explanation (src/math/explain.js, named by RULES in src/math/schemes.js), and what the
// panel says of it the scheme's and its averages' texts there.
import { averagesOf, ruleOf, schemeOf } from '../../../math/schemes.js';
import { FOUR_POINT_TENSION } from '../../../math/subdivision.js';
import { controlRow, fmt, h, mt, replace, tableHead } from '../../dom.js';
import { MATRIX, matrixValues } from '../texTemplates.js';
import { readSettings } from '../../setup.js';
import { frameAt } from './playback.js';

/**
 * @typedef {import('../../../math/explain.js').Parent} Parent
 * @typedef {import('../../../math/explain.js').Pass} Pass
 */
/**
 * An inserted or moved frame, explained (see explainFrame).
 * @typedef {import('../../../math/explain.js').Explanation & { kind: 'inserted' | 'moved',
 *   pass: number, indexInPass: number, t: number, keyframe?: number }} Explained
 */
/** @typedef {{ kind: 'keyframe', keyframe: number }} KeyframeExplained */
/** @typedef {{ scheme: string, levels: number, closed: boolean }} StepSettings */

/** Number of times 2 divides i (i > 0). @param {number} i */
function twos(i) {
  let k = 0;
  while (i % 2 === 0) {
    i /= 2;
    k++;
  }
  return k;
}

/**
 * Returns the scheme with id `id`; throws for an unknown one, which has no explanation.
 * @param {string} id
 */
function knownScheme(id) {
  const s = schemeOf(id);
  if (!s) throw new RangeError(`the step-through knows no scheme "${id}"`);
  return s;
}

/**
 * Explains frame `index` of the path with { scheme, levels, closed, tension? }; `framesAt(level)`
 * gives the frames of the same keyframes and scheme after `level` passes (the store's framesOf).
 * Returns { kind: 'keyframe', keyframe } for a keyframe, and otherwise { kind: 'inserted',
 * pass, indexInPass, t, parents: [{ index, t, weight, phi?, R, relative?, through?, of? }],
 * base?, combined, position, R } (the rule's explanation, src/math/explain.js) where
 * `combined` is what the rule produced (φ, the nine entries or the combined relative log) and
 * R the resulting matrix. A parent with `through` is a ghost past an open end, the reflection
 * of frame `of` through frame `through`. An approximating rule (the B-spline) recomputes every
 * frame at every pass: its even frames are { kind: 'moved', rule: 'even', keyframe? (when at
 * keyframe k's time), end (an open end, which stays) … } and its odd ones { kind: 'inserted',
 * rule: 'odd', … }, both of the last pass. Throws for an unknown scheme.
 * @param {{ scheme: string, levels: number, closed?: boolean, tension?: number }} settings
 * @param {number} index
 * @param {(level: number) => Pass} framesAt
 * @returns {Explained | KeyframeExplained}
 */
export function explainFrame(
  { scheme, levels, closed = false, tension = FOUR_POINT_TENSION },
  index,
  framesAt,
) {
  // prettier-ignore
  const { averages } = knownScheme(scheme);
  const rule = ruleOf(scheme);
  const perKey = 2 ** levels;
  const t = index / perKey;
  if (!rule.interpolating) {
    if (levels === 0) return { kind: 'keyframe', keyframe: index };
    const info = rule.explain(averages, framesAt(levels - 1), index, closed, tension);
    return {
      kind: info.rule === 'even' ? 'moved' : 'inserted',
      pass: levels,
      indexInPass: index,
      t,
      ...(index % perKey === 0 ? { keyframe: index / perKey } : {}),
      ...info,
    };
  }
  if (index % perKey === 0) return { kind: 'keyframe', keyframe: index / perKey };
  const pass = levels - twos(index);
  const indexInPass = index / 2 ** (levels - pass);
  const info = rule.explain(averages, framesAt(pass - 1), indexInPass, closed, tension);
  return { kind: 'inserted', pass, indexInPass, t, ...info };
}

/**
 * Largest |entry| difference of two 9-arrays.
 * @param {ArrayLike<number>} A
 * @param {ArrayLike<number>} B
 */
export function largestDifference(A, B) {
  let d = 0;
  for (let e = 0; e < 9; e++) d = Math.max(d, Math.abs(A[e] - B[e]));
  return d;
}

const vec = (/** @type {ArrayLike<number>} */ v) =>
  `(${Array.from(v, (x) => fmt(x, 4)).join(', ')})`;
/** The matrix R (column-major) typeset, three decimals. */
const matrixMath = (/** @type {ArrayLike<number>} */ R) => mt(MATRIX, matrixValues(R, (x) => fmt(x, 3))); // prettier-ignore
/**
 * A weight as a fraction over the rule's denominator (−1/16, 150/256, 6/8), or as a decimal
 * where it is none (another tension).
 * @param {number} w
 * @param {number} denominator
 */
function weightText(w, denominator) {
  const numerator = w * denominator;
  const text = Number.isInteger(numerator) ? `${numerator}/${denominator}` : fmt(w, 4);
  return text.replace('-', '−');
}

/**
 * The step-through panel. Returns { element, update(app), followFrame(i) }.
 * @param {import('../../../app.js').PoseApp} app the store
 */
export function createStepThrough(app) {
  const range = h('input', {
    id: 'step-frame',
    type: 'range',
    min: '0',
    max: '0',
    value: '0',
    step: '1',
  });
  const number = h('input', {
    id: 'step-frame-number',
    type: 'number',
    min: '0',
    max: '0',
    value: '0',
    step: '1',
    'aria-label': 'Frame number',
  });
  const follow = h('input', { id: 'step-follow', type: 'checkbox' });
  const output = h('div', { class: 'step-output', 'aria-live': 'polite' });
  const element = h(
    'div',
    { class: 'step-through', id: 'step-through' },
    controlRow(
      'Frame',
      'step-frame',
      range,
      number,
      h('label', { class: 'inline' }, follow, ' follow the animation'),
    ),
    output,
  );

  /** @type {number | null} */
  let current = null;
  /**
   * Shows frame `index`; `typed`: it comes from the number field (else a refresh shows it).
   * @param {number} index
   */
  const show = (index, typed = false) => {
    const frames = app.frames;
    const count = frames.rotations.length;
    current = Math.max(0, Math.min(count - 1, Math.round(index)));
    range.value = String(current);
    // A refresh of the live views leaves alone a number the reader is still typing.
    if (typed || document.activeElement !== number) number.value = String(current);
    const settings = readSettings(app);
    const info = explainFrame(settings, current, (level) => app.framesOf(settings.scheme, level));
    if (info.kind === 'keyframe') {
      replace(
        output,
        h(
          'p',
          {},
          `Frame ${current} of ${count - 1} is keyframe ${info.keyframe + 1} (t = ${info.keyframe}). `,
          'Subdivision keeps it exactly as given: every pass copies it to an even index.',
        ),
      );
      output.dataset.kind = 'keyframe';
      return info;
    }
    const drawn = frames.rotations[current];
    const difference = largestDifference(info.R, drawn);
    output.dataset.kind = info.kind;
    output.dataset.difference = String(difference);
    // At a keyframe's time, the B-spline's miss of that keyframe, as the sketch draws it.
    const miss =
      info.keyframe !== undefined && !info.end
        ? (app.keyframeDistances?.misses[info.keyframe] ?? null)
        : null;
    replace(output, describe(info, settings, current, count, difference, miss));
    return info;
  };

  range.addEventListener('input', () => show(Number(range.value)));
  number.addEventListener('change', () => show(Number(number.value), true));

  return {
    element,
    update() {
      const count = app.frames.rotations.length;
      range.max = String(count - 1);
      number.max = String(count - 1);
      // First shown: the frame the first pass inserts between keyframes 1 and 2.
      if (current === null) current = 2 ** Math.max(0, app.levels - 1);
      show(Math.min(current, count - 1));
      range.setAttribute('aria-valuetext', `frame ${current} of ${count - 1}`);
    },
    followFrame(/** @type {number} */ i) {
      if (follow.checked && i !== current) show(i);
    },
    show,
  };
}

/** The name of the rotation the relative rotations start from: R_p, or M (log-exp). */
const baseName = (/** @type {string | number | undefined} */ base) =>
  base === 'M' ? 'M' : `R_${base}`;

/** A number as text with a true minus sign. */
const minus = (/** @type {unknown} */ x) => String(x).replace('-', '−');

/**
 * What the scheme's step does, in words (an approximating rule's by its moved or new frames).
 * @param {string} scheme
 * @param {{ kind: string }} info
 */
function ruleText(scheme, info) {
  const { explain } = knownScheme(scheme);
  return info.kind === 'moved' && explain.moved ? explain.moved : explain.step;
}

/** How far a frame is from the keyframe at its time, or '' (no miss known). */
const missText = (/** @type {{ distance: number, angle: number } | null} */ miss) =>
  miss
    ? ` (it is ${miss.distance.toFixed(3)} away from it and turned by ${((miss.angle * 180) / Math.PI).toFixed(1)}°, the grape line in the sketch)`
    : '';

/** The first sentence: which pass made the frame, how, and from what. */
/**
 * @param {Explained} info
 * @param {StepSettings} settings
 * @param {number} index
 * @param {number} count
 * @param {{ distance: number, angle: number } | null} miss
 */
export function introText(info, settings, index, count, miss) {
  const prevPass = info.pass - 1;
  const from = `Its parents are frames of pass ${prevPass}${prevPass === 0 ? ' (the keyframes)' : ''}:`;
  const rule = ruleText(settings.scheme, info);
  const head = `Frame ${index} of ${count - 1} (t = ${fmt(info.t, 6)})`;
  if (info.kind === 'moved') {
    const i = index / 2;
    const at =
      info.keyframe === undefined
        ? ''
        : info.end
          ? ` It is keyframe ${info.keyframe + 1}, at an open end: the even rule reads a ghost past the end, the reflection of the frame on the other side, and the three average to the end frame itself, so the path starts and ends at the end keyframes.`
          : ` It sits at keyframe ${info.keyframe + 1}’s time (t = ${info.keyframe}) but is not keyframe ${info.keyframe + 1}${missText(miss)}: the B-spline moves every old frame at every pass, the price of a C² path with no overshoot.`;
    return `${head} is frame ${i} of pass ${prevPass}, moved by pass ${info.pass} of ${settings.levels} with ${rule}.${at} ${from}`;
  }
  const every = !ruleOf(settings.scheme).interpolating
    ? ' (the B-spline recomputes every frame at every pass, so each frame comes from the last one)'
    : '';
  return `${head} was inserted by pass ${info.pass} of ${settings.levels}, as frame ${info.indexInPass} of that pass${every}, with ${rule}. ${from}`;
}

/** How the stencil met the ends, or null when it stayed inside the path. */
/** @param {Explained} info @param {StepSettings} settings */
export function endText(info, settings) {
  const ghosts = info.parents.filter((q) => q.through !== undefined);
  if (ghosts.length) {
    const list = ghosts.map((q) => `${minus(q.index)} = the reflection of frame ${minus(q.of)} through frame ${q.through}`).join('; '); // prettier-ignore
    const how = averagesOf(knownScheme(settings.scheme).averages).ghosts;
    return `The stencil reaches past the open end, where the end rule reads ghosts (${how}): ${list}. Ghosts continue a straight line and a uniform turn, so lines stay lines up to the ends.`;
  }
  const indices = info.parents.map((q) => q.index);
  if (!settings.closed && new Set(indices).size < indices.length) {
    return 'The stencil reaches past the open end, where the end frame is read again in place of the missing one (the assignment’s clamped end, eq. 3).';
  }
  if (settings.closed && indices.some((j, k) => k > 0 && j < indices[k - 1])) {
    return 'The path is a closed loop: the stencil wraps around from the last frame to the first.';
  }
  return null;
}

/** The explanation of an inserted (or moved) frame as page elements. */
/**
 * @param {Explained} info
 * @param {StepSettings} settings
 * @param {number} index
 * @param {number} count
 * @param {number} difference
 * @param {{ distance: number, angle: number } | null} miss
 */
function describe(info, settings, index, count, difference, miss) {
  const { scheme } = settings;
  const prevPass = info.pass - 1;
  const averages = averagesOf(knownScheme(scheme).averages);
  const rule = ruleOf(scheme);
  const stencil = info.kind === 'moved' && rule.moved ? rule.moved : rule.stencil;
  const base = baseName(info.base);
  const key = averages.parentValue;
  const rows = info.parents.map((q) =>
    h(
      'tr',
      q.through === undefined ? {} : { class: 'ghost' },
      h(
        'td',
        {},
        `${minus(q.index)} (t = ${minus(fmt(q.t, 5))})`,
        q.through === undefined ? '' : `, ghost of ${minus(q.of)}`,
      ),
      h('td', {}, weightText(q.weight, stencil.denominator)),
      h('td', {}, key === 'R' ? matrixMath(q.R) : vec(q[key] ?? [])),
    ),
  );
  const combined = averages.rotations ? vec(info.combined) : '';
  const resultLine = [averages.result(combined, base), matrixMath(info.R)];
  const ends = endText(info, settings);
  return [
    h('p', {}, introText(info, settings, index, count, miss)),
    h(
      'table',
      { class: 'numbers' },
      tableHead(`frame of pass ${prevPass}`, 'weight', averages.value(base)),
      h('tbody', {}, rows),
    ),
    ends && h('p', { class: 'step-ends' }, ends),
    h('p', { class: 'step-result' }, ...resultLine),
    h(
      'p',
      {},
      `Position: ${vec(info.position)}. `,
      `Largest difference from the frame the sketch draws: ${fmt(difference, 3)}`,
      difference < 1e-12 ? ' (rounding only).' : '.',
    ),
  ];
}

/** @type {import('../slots.js').MakeFigure} */
export const stepThroughFigure = ({ app }) => {
  const step = createStepThrough(app);
  return {
    element: step.element,
    update: () => step.update(),
    setTime: (t) => step.followFrame(frameAt(app, t)),
  };
};
