// Step-through: for any frame of the dense path, the pass of subdivision that inserted it, its
// parents in the previous pass, their weights and values, and the result, checked against
// the frame the sketch draws (`app.frames`).
import {
  continuedRelativeLog,
  multiply,
  multiplyTransposeA,
  phiToR,
  RToPhiUnchecked,
} from '../../../math/rotation.js';
import { FOUR_POINT_TENSION } from '../../../math/subdivision.js';
import { fmt, h, m, replace, tableHead } from '../../dom.js';
import { readSettings } from '../../setup.js';

const W = FOUR_POINT_TENSION;
const FOUR_POINT_WEIGHTS = [-W, 0.5 + W, 0.5 + W, -W];

/** Number of times 2 divides i (i > 0). */
function twos(i) {
  let k = 0;
  while (i % 2 === 0) {
    i /= 2;
    k++;
  }
  return k;
}

/** log(R) as a plain array. */
const logOf = (R) => Array.from(RToPhiUnchecked(R, new Float64Array(3)));

/**
 * Explains frame `index` of the path with { scheme, levels, closed }; `framesAt(level)` gives
 * the frames of the same keyframes and scheme after `level` passes (the store's framesOf).
 * Returns { kind: 'keyframe', keyframe } for a keyframe, and otherwise { kind: 'inserted',
 * pass, indexInPass, t, parents: [{ index, t, weight, phi?, R, relative? }], base?, combined,
 * position, R } where `combined` is what the rule produced (φ for the φ-schemes, the matrix for
 * direct-R, the combined relative log for SLERP and log-exp) and R the resulting matrix.
 */
export function explainFrame({ scheme, levels, closed = false }, index, framesAt) {
  const perKey = 2 ** levels;
  if (index % perKey === 0) return { kind: 'keyframe', keyframe: index / perKey };
  const pass = levels - twos(index);
  const indexInPass = index / 2 ** (levels - pass);
  const previous = framesAt(pass - 1);
  const n = previous.count;
  const p = (indexInPass - 1) / 2;
  const at = (q) => (closed ? (q + n) % n : Math.min(n - 1, Math.max(0, q)));
  const twoPoint = scheme === 'linear' || scheme === 'slerp';
  const indices = twoPoint ? [p, p + 1].map(at) : [p - 1, p, p + 1, p + 2].map(at);
  const weights = twoPoint ? [0.5, 0.5] : FOUR_POINT_WEIGHTS;
  const positionWeights =
    scheme === 'linear' || scheme === 'slerp' ? [0, 0.5, 0.5, 0] : FOUR_POINT_WEIGHTS;
  const positionParents = [p - 1, p, p + 1, p + 2].map(at);
  const position = [0, 1, 2].map((c) =>
    positionParents.reduce((s, q, k) => s + positionWeights[k] * previous.positions[q][c], 0),
  );
  const step = previous.step;
  const parents = indices.map((q, k) => ({
    index: q,
    t: q * step,
    weight: weights[k],
    R: Array.from(previous.rotations[q]),
  }));

  let combined;
  let R;
  let base;
  if (scheme === 'linear' || scheme === 'four-point') {
    for (const parent of parents) parent.phi = logOf(previous.rotations[parent.index]);
    combined = [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * q.phi[c], 0));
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
    const outer = (q, inner) =>
      q.index === inner.index ? inner.relative : Array.from(continuedRelativeLog(M, inner.R, q.R));
    outerLeft.relative = outer(outerLeft, left);
    outerRight.relative = outer(outerRight, right);
    combined = [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * q.relative[c], 0));
    R = Array.from(multiply(M, phiToR(combined)));
  } else {
    // SLERP: relative rotations log(R_pᵀ R_j) from the left parent p.
    base = p;
    const Rb = previous.rotations[at(p)];
    for (const parent of parents) {
      parent.relative = logOf(multiplyTransposeA(Rb, previous.rotations[parent.index]));
    }
    combined = [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * q.relative[c], 0));
    R = Array.from(multiply(Rb, phiToR(combined)));
  }
  return {
    kind: 'inserted',
    pass,
    indexInPass,
    t: index / perKey,
    parents,
    base,
    combined,
    position,
    R,
  };
}

/** Largest |entry| difference of two 9-arrays. */
export function largestDifference(A, B) {
  let d = 0;
  for (let e = 0; e < 9; e++) d = Math.max(d, Math.abs(A[e] - B[e]));
  return d;
}

const vec = (v) => `(${Array.from(v, (x) => fmt(x, 4)).join(', ')})`;
const matrixTex = (R) =>
  `\\begin{pmatrix}${[0, 1, 2]
    .map((r) => [0, 1, 2].map((c) => fmt(R[c * 3 + r], 3)).join(' & '))
    .join(' \\\\ ')}\\end{pmatrix}`;
const weightText = (w) =>
  ({ [-W]: '−1/16', [0.5 + W]: '9/16', 0.5: '1/2' })[w] ?? fmt(w, 4).replace('-', '−');

/** The schemes the step-through explains: the assignment's (4-point stencils at most). */
export const STEPPED = ['linear', 'four-point', 'direct-r', 'slerp', 'log-exp'];
const STEP_NOTE =
  'The step-through explains the assignment’s schemes (linear, 4-point, direct R, SLERP, ' +
  'log-exp); the 6-point and B-spline rules are in “Smoother than 4-point”.';

/** The step-through panel. Returns { element, update(app), followFrame(i) }. */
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

  let current = null;
  const show = (index) => {
    const frames = app.frames;
    const count = frames.rotations.length;
    current = Math.max(0, Math.min(count - 1, Math.round(index)));
    range.value = String(current);
    number.value = String(current);
    const settings = readSettings(app);
    if (!STEPPED.includes(settings.scheme)) {
      replace(output, h('p', {}, STEP_NOTE));
      output.dataset.kind = 'not-stepped';
      return null;
    }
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
    output.dataset.kind = 'inserted';
    output.dataset.difference = String(difference);
    replace(output, describe(info, settings, current, count, difference));
    return info;
  };

  range.addEventListener('input', () => show(Number(range.value)));
  number.addEventListener('change', () => show(Number(number.value)));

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
    followFrame(i) {
      if (follow.checked && i !== current) show(i);
    },
    show,
  };
}

/** The name of the rotation the relative rotations start from: R_p, or M (log-exp). */
const baseName = (base) => (base === 'M' ? 'M' : `R_${base}`);

/** The explanation of an inserted frame as page elements. */
function describe(info, settings, index, count, difference) {
  const { scheme } = settings;
  const prevPass = info.pass - 1;
  const valueHead =
    scheme === 'direct-r'
      ? 'R (entries combined)'
      : scheme === 'slerp' || scheme === 'log-exp'
        ? `log(${baseName(info.base)}ᵀ R_j)`
        : 'φ = RToPhi(R)';
  const rows = info.parents.map((q) =>
    h(
      'tr',
      {},
      h('td', {}, `${q.index} (t = ${fmt(q.t, 5)})`),
      h('td', {}, weightText(q.weight)),
      h(
        'td',
        {},
        scheme === 'direct-r'
          ? m(matrixTex(q.R))
          : vec(scheme === 'slerp' || scheme === 'log-exp' ? q.relative : q.phi),
      ),
    ),
  );
  const rule =
    scheme === 'linear'
      ? 'the linear rule (2) on φ'
      : scheme === 'four-point'
        ? 'the 4-point rule (4) on φ'
        : scheme === 'direct-r'
          ? 'the 4-point rule (6) on the entries of R'
          : scheme === 'slerp'
            ? 'SLERP: half of the relative rotation to the next frame'
            : 'log-exp: the 4-point weights on the rotations relative to M, the SLERP midpoint ' +
              'of the two middle parents (the outer ones on the branch that continues the ' +
              'arcs, past π when they add up past π)';
  const resultLine =
    scheme === 'direct-r'
      ? ['R = Σ w·R = ', m(matrixTex(info.R))]
      : scheme === 'slerp' || scheme === 'log-exp'
        ? [
            `Σ w·log = ${vec(info.combined)}, R = ${baseName(info.base)} · exp(Σ w·log) = `,
            m(matrixTex(info.R)),
          ]
        : [`φ = Σ w·φ = ${vec(info.combined)}, R = phiToR(φ) = `, m(matrixTex(info.R))];
  return [
    h(
      'p',
      {},
      `Frame ${index} of ${count - 1} (t = ${fmt(info.t, 6)}) was inserted by pass ${info.pass} `,
      `of ${settings.levels}, as frame ${info.indexInPass} of that pass, with ${rule}. `,
      `Its parents are frames of pass ${prevPass}`,
      prevPass === 0 ? ' (the keyframes)' : '',
      ':',
    ),
    h(
      'table',
      { class: 'numbers' },
      tableHead(`frame of pass ${prevPass}`, 'weight', valueHead),
      h('tbody', {}, rows),
    ),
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
