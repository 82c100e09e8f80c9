// Step-through: for any frame of the dense path, the pass of subdivision that inserted it (or,
// for the B-spline, moved it), its parents in the previous pass, their weights and values,
// the end rule where the stencil reaches past an open end, and the result, checked against
// the frame the sketch draws (`app.frames`). The wider rules are explained in
// stepThroughRules.js.
import {
  continuedRelativeLog,
  multiply,
  multiplyTransposeA,
  phiToR,
  RToPhiUnchecked,
} from '../../../math/rotation.js';
import { PHI_SCHEMES, RELATIVE_SCHEMES, SCHEMES } from '../../../math/path.js';
import { ruleOf } from '../../../math/schemes.js';
import { fourPointWeights, SIX_POINT_WEIGHTS } from '../../../math/rules.js';
import { FOUR_POINT_TENSION } from '../../../math/subdivision.js';
import { fmt, h, mt, replace, tableHead } from '../../dom.js';
import { MATRIX, matrixValues } from '../texTemplates.js';
import { readSettings } from '../../setup.js';
import { explainBSpline, explainSixPoint } from './stepThroughRules.js';

/**
 * A parent of an inserted frame: its index in the previous pass (a ghost's may be outside it),
 * time, weight, matrix, and what the rule combines of it (φ, or the relative log).
 * @typedef {{ index: number, t: number, weight: number, R: number[], phi?: number[],
 *   relative?: number[], through?: number, of?: number }} Parent
 */
/**
 * An inserted or moved frame, explained (see explainFrame).
 * @typedef {{ kind: 'inserted' | 'moved', pass: number, indexInPass: number, t: number,
 *   parents: Parent[], base?: string | number, combined: number[], position: number[],
 *   R: number[], keyframe?: number, rule?: string, end?: boolean }} Explained
 */
/** @typedef {{ kind: 'keyframe', keyframe: number }} KeyframeExplained */
/**
 * The frames of one pass, as the store's framesOf gives them.
 * @typedef {{ count: number, step: number, positions: ArrayLike<number>[],
 *   rotations: ArrayLike<number>[] }} PassFrames
 */
/** @typedef {{ scheme: string, levels: number, closed: boolean }} StepSettings */

const W = FOUR_POINT_TENSION;
const FOUR_POINT_WEIGHTS = fourPointWeights(W);

/** Number of times 2 divides i (i > 0). @param {number} i */
function twos(i) {
  let k = 0;
  while (i % 2 === 0) {
    i /= 2;
    k++;
  }
  return k;
}

/** log(R) as a plain array. */
const logOf = (/** @type {import('../../../math/types.js').Mat3} */ R) =>
  Array.from(RToPhiUnchecked(R, new Float64Array(3)));

/**
 * Explains frame `index` of the path with { scheme, levels, closed }; `framesAt(level)` gives
 * the frames of the same keyframes and scheme after `level` passes (the store's framesOf).
 * Returns { kind: 'keyframe', keyframe } for a keyframe, and otherwise { kind: 'inserted',
 * pass, indexInPass, t, parents: [{ index, t, weight, phi?, R, relative?, through?, of? }],
 * base?, combined, position, R } where `combined` is what the rule produced (φ for the
 * φ-schemes, the matrix for direct-R, the combined relative log for SLERP and the log-exp
 * rules) and R the resulting matrix. A parent with `through` is a ghost past an open end, the
 * reflection of frame `of` through frame `through`. The B-spline recomputes every frame at
 * every pass: its even frames are { kind: 'moved', rule: 'even', keyframe? (when at keyframe
 * k's time), end (an open end, which stays) … } and its odd ones { kind: 'inserted', rule:
 * 'odd', … }, both of the last pass.
 * @param {{ scheme: string, levels: number, closed?: boolean }} settings
 * @param {number} index
 * @param {(level: number) => any} framesAt
 * @returns {Explained | KeyframeExplained}
 */
export function explainFrame({ scheme, levels, closed = false }, index, framesAt) {
  const perKey = 2 ** levels;
  if (scheme === 'b-spline') {
    if (levels === 0) return { kind: 'keyframe', keyframe: index };
    const info = explainBSpline(framesAt(levels - 1), index, closed);
    return /** @type {Explained} */ ({
      kind: info.rule === 'even' ? 'moved' : 'inserted',
      pass: levels,
      indexInPass: index,
      t: index / perKey,
      ...(index % perKey === 0 ? { keyframe: index / perKey } : {}),
      ...info,
    });
  }
  if (index % perKey === 0) return { kind: 'keyframe', keyframe: index / perKey };
  const pass = levels - twos(index);
  const indexInPass = index / 2 ** (levels - pass);
  const previous = framesAt(pass - 1);
  const n = previous.count;
  const p = (indexInPass - 1) / 2;
  const rule = ruleOf(scheme).id;
  if (rule === 'six-point') {
    const info = explainSixPoint(scheme, previous, p, closed);
    return /** @type {Explained} */ ({ kind: 'inserted', pass, indexInPass, t: index / perKey, ...info }); // prettier-ignore
  }
  const at = (/** @type {number} */ q) => (closed ? (q + n) % n : Math.min(n - 1, Math.max(0, q)));
  const twoPoint = rule === 'linear';
  const indices = twoPoint ? [p, p + 1].map(at) : [p - 1, p, p + 1, p + 2].map(at);
  const weights = twoPoint ? [0.5, 0.5] : FOUR_POINT_WEIGHTS;
  const positionWeights = twoPoint ? [0, 0.5, 0.5, 0] : FOUR_POINT_WEIGHTS;
  const positionParents = [p - 1, p, p + 1, p + 2].map(at);
  const position = [0, 1, 2].map((c) =>
    positionParents.reduce((s, q, k) => s + positionWeights[k] * previous.positions[q][c], 0),
  );
  const step = previous.step;
  const parents = indices.map(
    (q, k) =>
      /** @type {Parent} */ ({
        index: q,
        t: q * step,
        weight: weights[k],
        R: Array.from(previous.rotations[q]),
      }),
  );

  /** @type {number[]} */
  let combined;
  /** @type {number[]} */
  let R;
  /** @type {string | number | undefined} */
  let base;
  if (scheme === 'linear' || scheme === 'four-point') {
    for (const parent of parents) parent.phi = logOf(previous.rotations[parent.index]);
    combined = [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * (q.phi ?? [])[c], 0)); // prettier-ignore
    R = Array.from(phiToR(combined));
  } else if (scheme === 'direct-r') {
    combined = Array.from({ length: 9 }, (_, e) =>
      parents.reduce((s, q) => s + q.weight * q.R[e], 0),
    );
    R = combined;
  } else if (scheme === 'log-exp') {
    // Log-exp: relative rotations from M, the SLERP midpoint of R_p and R_{p+1} (the same
    // seen from either, so reversed keyframes give the reversed path); the outer parents on
    // the branch continuing the arcs through the inner ones (src/math/rules.js).
    const [outerLeft, left, right, outerRight] = parents;
    const M = multiply(
      left.R,
      phiToR(logOf(multiplyTransposeA(left.R, right.R)).map((c) => c / 2)),
    );
    base = 'M';
    left.relative = logOf(multiplyTransposeA(M, left.R));
    right.relative = logOf(multiplyTransposeA(M, right.R));
    const outer = (/** @type {Parent} */ q, /** @type {Parent} */ inner) =>
      q.index === inner.index ? inner.relative : Array.from(continuedRelativeLog(M, inner.R, q.R));
    outerLeft.relative = outer(outerLeft, left);
    outerRight.relative = outer(outerRight, right);
    combined = [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * (q.relative ?? [])[c], 0)); // prettier-ignore
    R = Array.from(multiply(M, phiToR(combined)));
  } else {
    // SLERP: relative rotations log(R_pᵀ R_j) from the left parent p.
    base = p;
    const Rb = previous.rotations[at(p)];
    for (const parent of parents) {
      parent.relative = logOf(multiplyTransposeA(Rb, previous.rotations[parent.index]));
    }
    combined = [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * (q.relative ?? [])[c], 0)); // prettier-ignore
    R = Array.from(multiply(Rb, phiToR(combined)));
  }
  return /** @type {Explained} */ ({
    kind: 'inserted',
    pass,
    indexInPass,
    t: index / perKey,
    parents,
    base,
    combined,
    position,
    R,
  });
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
/** The weights as fractions: the 4-point rule's sixteenths, the 6-point rule's 256ths. */
const FRACTIONS = new Map(
  /** @type {[number, string][]} */ ([
    [-W, '−1/16'],
    [0.5 + W, '9/16'],
    [0.5, '1/2'],
    [1 / 8, '1/8'],
    [6 / 8, '6/8'],
    ...SIX_POINT_WEIGHTS.map((w) => [w, `${Math.round(w * 256)}/256`.replace('-', '−')]),
  ]),
);
const weightText = (/** @type {number} */ w) => FRACTIONS.get(w) ?? fmt(w, 4).replace('-', '−');

/** The schemes the step-through explains: every scheme of the page. */
export const STEPPED = SCHEMES.map((s) => s.id);

/**
 * The step-through panel. Returns { element, update(app), followFrame(i) }.
 * @param {any} app the store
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
    h(
      'div',
      { class: 'control-row' },
      h('label', { for: 'step-frame' }, 'Frame'),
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

/** The schemes whose step combines relative rotations log(baseᵀ R_j). */
const RELATIVE = new Set(RELATIVE_SCHEMES);
/** The schemes whose step combines φ = RToPhi(R). */
const PHI = new Set(PHI_SCHEMES);

/** What each scheme's step does, in words (the B-spline's by its even or odd rule). */
/** @param {string} scheme @param {{ rule?: string }} info */
function ruleText(scheme, info) {
  switch (scheme) {
    case 'linear':
      return 'the linear rule (2) on φ';
    case 'four-point':
      return 'the 4-point rule (4) on φ';
    case 'direct-r':
      return 'the 4-point rule (6) on the entries of R';
    case 'slerp':
      return 'SLERP: half of the relative rotation to the next frame';
    case 'log-exp':
      return (
        'log-exp: the 4-point weights on the rotations relative to M, the SLERP midpoint ' +
        'of the two middle parents (the outer ones on the branch that continues the ' +
        'arcs, past π when they add up past π)'
      );
    case 'six-point':
      return 'the 6-point rule (3, −25, 150, 150, −25, 3)/256 on φ, as the assignment’s 4-point rule on φ';
    case 'log-exp-6':
      return (
        'log-exp 6-point: the 6-point weights (3, −25, 150, 150, −25, 3)/256 on the rotations ' +
        'relative to M, the SLERP midpoint of the two middle parents (the outer ones continued ' +
        'along the arcs)'
      );
    default:
      return info.rule === 'even'
        ? 'the B-spline’s even rule (1, 6, 1)/8: a geodesic average about the old frame, R_i exp(Σ w·log(R_iᵀ R_j))'
        : 'the B-spline’s odd rule (1, 1)/2: the midpoint of two old frames, for rotations the SLERP midpoint';
  }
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
function introText(info, settings, index, count, miss) {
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
  const every =
    settings.scheme === 'b-spline'
      ? ' (the B-spline recomputes every frame at every pass, so each frame comes from the last one)'
      : '';
  return `${head} was inserted by pass ${info.pass} of ${settings.levels}, as frame ${info.indexInPass} of that pass${every}, with ${rule}. ${from}`;
}

/** How the stencil met the ends, or null when it stayed inside the path. */
/** @param {Explained} info @param {StepSettings} settings */
function endText(info, settings) {
  const ghosts = info.parents.filter((q) => q.through !== undefined);
  if (ghosts.length) {
    const list = ghosts.map((q) => `${minus(q.index)} = the reflection of frame ${minus(q.of)} through frame ${q.through}`).join('; '); // prettier-ignore
    const how = PHI.has(settings.scheme)
      ? 'for φ and positions 2x_e − x_k'
      : 'for positions 2x_e − x_k, for rotations along the geodesic, R_eᵀ R_ghost = (R_eᵀ R_k)⁻¹';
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
  const relative = RELATIVE.has(scheme);
  const valueHead =
    scheme === 'direct-r'
      ? 'R (entries combined)'
      : relative
        ? `log(${baseName(info.base)}ᵀ R_j)`
        : 'φ = RToPhi(R)';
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
      h('td', {}, weightText(q.weight)),
      h(
        'td',
        {},
        scheme === 'direct-r' ? matrixMath(q.R) : vec((relative ? q.relative : q.phi) ?? []),
      ),
    ),
  );
  const resultLine =
    scheme === 'direct-r'
      ? ['R = Σ w·R = ', matrixMath(info.R)]
      : relative
        ? [
            `Σ w·log = ${vec(info.combined)}, R = ${baseName(info.base)} · exp(Σ w·log) = `,
            matrixMath(info.R),
          ]
        : [`φ = Σ w·φ = ${vec(info.combined)}, R = phiToR(φ) = `, matrixMath(info.R)];
  const ends = endText(info, settings);
  return [
    h('p', {}, introText(info, settings, index, count, miss)),
    h(
      'table',
      { class: 'numbers' },
      tableHead(`frame of pass ${prevPass}`, 'weight', valueHead),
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
