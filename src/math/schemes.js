/**
 * The schemes and their rules, written once: every list, label and mapping of schemes on the
 * page (the controls, the settings' check, densify's steps, the step-through, the write-up's
 * shading, the self-check's functions) is derived from RULES, AVERAGES and SCHEMES here.
 * A scheme that reuses a rule is one entry of SCHEMES; a new rule is one entry of RULES, with
 * its stencil, its steps (rules.js) and its explanation (explain.js), plus their tests.
 *
 * A scheme is a subdivision rule (RULES) applied to the positions and to something of the
 * rotations (`averages`, AVERAGES):
 *   'phi'      the rotation vectors φ of the assignment (R → φ, the rule, φ → R at each level);
 *   'entries'  the nine entries of R, with no repair (not rotations: the mistake the page shows);
 *   'relative' relative rotations from the SLERP midpoint (rules.js), unchanged by φ's branch.
 * Colours are the palette's business (src/styles), by scheme id.
 */
import { InputError, MATH_MESSAGES } from './errors.js';
import { explainApproximating, explainInserted } from './explain.js';
import {
  B_SPLINE_EVEN,
  B_SPLINE_ODD,
  bSplineFlat,
  bSplineQuaternionStep,
  FOUR_POINT_TENSION,
  fourPointWeights,
  interpolatingFlat,
  relativeQuaternionStep,
  SIX_POINT_WEIGHTS,
  slerpQuaternionStep,
} from './rules.js';

/**
 * @typedef {'linear' | 'four-point' | 'six-point' | 'b-spline'} RuleId
 * @typedef {'phi' | 'entries' | 'relative'} Averages
 * @typedef {import('./explain.js').Stencil} Stencil
 * @typedef {import('./explain.js').Pass} Pass
 * @typedef {import('./explain.js').Explanation} Explanation
 * @typedef {(src: Float64Array, n: number, dim: number, w: number, closed: boolean,
 *   out: Float64Array, lo?: number, hi?: number) => Float64Array} VectorStep one step of the
 *   rule on n vectors of `dim` numbers, flat (rules.js), at tension w; with lo and hi only the
 *   frames made from frames lo … hi
 * @typedef {(Q: Float64Array, A: Float64Array, n: number, w: number, closed: boolean,
 *   out: Float64Array, lo?: number, hi?: number) => Float64Array} QuaternionStep one step of
 *   the rule on n unit quaternions Q with their short arcs A (rules.js)
 * @typedef {{ readonly id: RuleId, readonly label: string, readonly reach: number,
 *   readonly ends: 'clamp' | 'reflect', readonly interpolating: boolean,
 *   readonly stencil: Stencil, readonly moved: Stencil | null, readonly convex: boolean,
 *   readonly relativeTo: 'left' | 'midpoint', readonly vectorStep: VectorStep,
 *   readonly quaternionStep: QuaternionStep,
 *   readonly explain: (averages: Averages, previous: Pass, k: number, closed: boolean,
 *     w: number) => Explanation }} Rule a subdivision rule: `stencil`, what the frame inserted
 *   after frame i reads (offsets from i and weights), `moved`, what a moved old frame reads
 *   (approximating rules only); `convex`, whether every weight is ≥ 0 (at the assignment's
 *   tension), so that a made value lies in the convex hull of what it reads (the linear
 *   rule's midpoints of φ stay in the ball |φ| ≤ π); `reach`, how many frames past i and i + 1 it reads on each
 *   side; `ends`, the open end rule its steps use (clamp: the end value repeated, the
 *   assignment's eq. 3; reflect: point reflections through the end, rules.js);
 *   `relativeTo`, where its quaternion step measures relative rotations from (the left
 *   parent, or the SLERP midpoint M); `explain(averages, previous, k, closed, w)`, frame k of
 *   the pass it made from `previous` (explain.js)
 * @typedef {{ readonly fn: string, readonly scheme: string, readonly label: string,
 *   readonly conversions: boolean, readonly checks: readonly string[] }} Exercise a student's
 *   function of the self-check: its name, the scheme it implements, what it does, whether the
 *   page can also run that scheme on the student's phiToR and RTophi, and the self-check's
 *   checks of it (src/selfcheck/subdivideChecks.js), in the order it shows them
 * @typedef {{ readonly id: string, readonly label: string, readonly name: string, readonly rule: RuleId,
 *   readonly averages: Averages, readonly interpolating: boolean, readonly rotations: boolean,
 *   readonly assignment: boolean, readonly exercise: Exercise | null,
 *   readonly explain: { readonly step: string, readonly moved: string | null } }} Scheme
 *   `explain`: what the step-through says its step does (`moved`, for the frames an
 *   approximating rule moves); `assignment`, one of the assignment's own two schemes (eqs. 1–5)
 */

/** The weights (1, 1)/2 of the linear rule on x(i), x(i+1). */
const LINEAR_WEIGHTS = Object.freeze([1 / 2, 1 / 2]);

/**
 * The largest offset a stencil reads past frames i and i + 1 on either side.
 * @param {Stencil} stencil
 */
const reachOf = ({ offsets }) => Math.max(-offsets[0], offsets[offsets.length - 1] - 1);

/**
 * An interpolating rule: the inputs stay, the frame after i is the stencil's weighted sum on
 * the vectors (interpolatingFlat) and on relative rotations (relativeQuaternionStep from M,
 * or `quaternionStep` when given), under the end rule `ends`.
 * @param {{ id: RuleId, label: string, ends: 'clamp' | 'reflect', offsets: number[],
 *   weights: (w: number) => readonly number[], denominator: number,
 *   quaternionStep?: QuaternionStep, relativeTo?: 'left' | 'midpoint' }} options
 * @returns {Rule}
 */
function interpolatingRule({
  id,
  label,
  ends,
  offsets,
  weights,
  denominator,
  quaternionStep,
  relativeTo = 'midpoint',
}) {
  // prettier-ignore
  const stencil = Object.freeze({ offsets: Object.freeze(offsets), weights, denominator });
  /** @type {Rule} */
  const rule = {
    id,
    label,
    reach: reachOf(stencil),
    ends,
    interpolating: true,
    stencil,
    moved: null,
    convex: weights(FOUR_POINT_TENSION).every((x) => x >= 0),
    relativeTo,
    vectorStep: (src, n, dim, w, closed, out, lo, hi) =>
      interpolatingFlat(src, n, dim, weights(w), ends, closed, out, lo, hi),
    quaternionStep:
      quaternionStep ??
      ((Q, A, n, w, closed, out, lo, hi) =>
        relativeQuaternionStep(Q, A, n, closed, weights(w), offsets[0], ends, out, lo, hi)),
    explain: (averages, previous, k, closed, w) =>
      explainInserted(rule, averages, previous, k, closed, w),
  };
  return Object.freeze(rule);
}

const bSplineStencil = Object.freeze({ offsets: Object.freeze([0, 1]), weights: () => B_SPLINE_ODD, denominator: 2 }); // prettier-ignore
const bSplineMoved = Object.freeze({ offsets: Object.freeze([-1, 0, 1]), weights: () => B_SPLINE_EVEN, denominator: 8 }); // prettier-ignore

/**
 * The subdivision rules, in the order the page lists them. Their reach: the frames made from
 * frame i (2i and 2i + 1 of the next level) read frames i − r … i + 1 + r of a level (and, for
 * the relative-rotation rules, the intervals i − r … i + r), ends clamped, reflected or
 * wrapped. Linear and SLERP read i and i + 1; the 4-point rules i − 1 … i + 2, also at tension
 * 0; the 6-point rules i − 2 … i + 3; the B-spline i − 1 … i + 1 (its moved frame 2i) and i,
 * i + 1 (its midpoint). densify's local updates (path.js) rely on it; the tests check every
 * scheme's local updates against densify bit for bit.
 */
export const RULES = Object.freeze(
  /** @type {readonly Rule[]} */ ([
    interpolatingRule({
      id: 'linear',
      label: 'Linear (C⁰)',
      ends: 'clamp',
      offsets: [0, 1],
      weights: () => LINEAR_WEIGHTS,
      denominator: 2,
      // On rotations the linear rule is SLERP: the midpoint of the short arc from the left frame.
      quaternionStep: (Q, _A, n, _w, closed, out, lo, hi) => slerpQuaternionStep(Q, n, closed, out, lo, hi), // prettier-ignore
      relativeTo: 'left',
    }),
    interpolatingRule({
      id: 'four-point',
      label: '4-point (C¹)',
      ends: 'clamp',
      offsets: [-1, 0, 1, 2],
      weights: fourPointWeights,
      denominator: 16,
    }),
    interpolatingRule({
      id: 'six-point',
      label: '6-point (C²)',
      ends: 'reflect',
      offsets: [-2, -1, 0, 1, 2, 3],
      weights: () => SIX_POINT_WEIGHTS,
      denominator: 256,
    }),
    (() => {
      /** @type {Rule} */
      const rule = {
        id: 'b-spline',
        label: 'B-spline (C², approximating)',
        reach: Math.max(reachOf(bSplineStencil), reachOf(bSplineMoved)),
        ends: 'reflect',
        interpolating: false,
        stencil: bSplineStencil,
        moved: bSplineMoved,
        convex: true,
        relativeTo: 'left',
        vectorStep: (src, n, dim, _w, closed, out, lo, hi) => bSplineFlat(src, n, dim, closed, out, lo, hi), // prettier-ignore
        quaternionStep: (Q, A, n, _w, closed, out, lo, hi) => bSplineQuaternionStep(Q, A, n, closed, out, lo, hi), // prettier-ignore
        explain: (averages, previous, k, closed) =>
          explainApproximating(rule, averages, previous, k, closed),
      };
      return Object.freeze(rule);
    })(),
  ]),
);

/**
 * Returns the rule with id `id`; throws for an unknown id.
 * @param {string} id
 * @returns {Rule}
 */
export function ruleById(id) {
  const rule = RULES.find((r) => r.id === id);
  if (!rule) {
    throw new InputError(`unknown subdivision rule "${id}"; expected one of ${RULES.map((r) => r.id).join(', ')}`); // prettier-ignore
  }
  return rule;
}

/**
 * What the rules can average, with labels, whether the frames are rotations, and what the
 * step-through says of it: the head of the parents' values (`value`, given the name of the
 * base rotation), the result (`result(combined, base)`, before the matrix), and the ghosts
 * past an open end.
 * @typedef {{ readonly id: Averages, readonly label: string, readonly rotations: boolean,
 *   readonly parentValue: 'phi' | 'R' | 'relative', readonly value: (base: string) => string,
 *   readonly result: (combined: string, base: string) => string,
 *   readonly ghosts: string }} AveragesEntry
 */
export const AVERAGES = Object.freeze(
  /** @type {readonly AveragesEntry[]} */ ([
    {
      id: 'phi',
      label: 'φ',
      rotations: true,
      parentValue: 'phi',
      value: () => 'φ = RToPhi(R)',
      result: (combined) => `φ = Σ w·φ = ${combined}, R = phiToR(φ) = `,
      ghosts: 'for φ and positions 2x_e − x_k',
    },
    {
      id: 'entries',
      label: 'entries of R',
      rotations: false,
      parentValue: 'R',
      value: () => 'R (entries combined)',
      result: () => 'R = Σ w·R = ',
      ghosts: 'for the entries of R and positions 2x_e − x_k',
    },
    {
      id: 'relative',
      label: 'relative rotations',
      rotations: true,
      parentValue: 'relative',
      value: (base) => `log(${base}ᵀ R_j)`,
      result: (combined, base) => `Σ w·log = ${combined}, R = ${base} · exp(Σ w·log) = `,
      ghosts:
        'for positions 2x_e − x_k, for rotations along the geodesic, R_eᵀ R_ghost = (R_eᵀ R_k)⁻¹',
    },
  ]).map((a) => Object.freeze(a)),
);

/**
 * Returns what the rules average by id (AVERAGES).
 * @param {Averages} id
 * @returns {AveragesEntry}
 */
export function averagesOf(id) {
  return /** @type {AveragesEntry} */ (AVERAGES.find((a) => a.id === id));
}

/** The student's subdivide functions of the self-check, in the order it lists them. */
export const EXERCISES = Object.freeze(
  /** @type {readonly Exercise[]} */ ([
    {
      fn: 'subdivide',
      scheme: 'four-point',
      label: '4-point rule on x and φ (eqs. 3–5)',
      conversions: true,
      checks: ['count', 'even', 'values', 'ends', 'levels', 'inputs', 'cubics'],
    },
    {
      fn: 'subdivideLinear',
      scheme: 'linear',
      label: 'linear rule on x and φ (eqs. 1, 2)',
      conversions: true,
      checks: ['count', 'even', 'values', 'levels', 'inputs', 'lines'],
    },
    {
      fn: 'subdivideDirect',
      scheme: 'direct-r',
      label: '4-point rule on the entries of R (eq. 6)',
      conversions: false,
      checks: ['count', 'even', 'values', 'ends', 'levels', 'inputs', 'averages-r'],
    },
  ]).map((e) => Object.freeze(e)),
);

/**
 * @param {string} id
 * @param {string} label
 * @param {RuleId} rule
 * @param {Averages} averages
 * @param {{ step: string, moved?: string, name?: string, assignment?: boolean }} texts what
 *   its step does (the step-through), its name within a sentence (the label in lower case
 *   unless given), and whether it is one of the assignment's own two schemes
 * @returns {Scheme}
 */
function scheme(
  id,
  label,
  rule,
  averages,
  { step, moved, name = label.toLowerCase(), assignment = false },
) {
  // prettier-ignore
  const { interpolating } = ruleById(rule);
  const { rotations } = averagesOf(averages);
  const exercise = EXERCISES.find((e) => e.scheme === id) ?? null;
  const explain = Object.freeze({ step, moved: moved ?? null });
  return Object.freeze({ id, label, name, rule, averages, interpolating, rotations, assignment, exercise, explain }); // prettier-ignore
}

/** The schemes, in the order the page lists them. */
// prettier-ignore
export const SCHEMES = Object.freeze([
  scheme('linear', 'Linear', 'linear', 'phi', { step: 'the linear rule (2) on φ', assignment: true }),
  scheme('four-point', '4-point', 'four-point', 'phi', { step: 'the 4-point rule (4) on φ', assignment: true }),
  scheme('direct-r', 'Direct R', 'four-point', 'entries', { step: 'the 4-point rule (6) on the entries of R', name: 'direct-R' }),
  scheme('slerp', 'SLERP', 'linear', 'relative', { step: 'SLERP: half of the relative rotation to the next frame' }),
  scheme('log-exp', 'Log-exp 4-point', 'four-point', 'relative', {
    step: 'log-exp: the 4-point weights on the rotations relative to M, the SLERP midpoint of the two middle parents (the outer ones on the branch that continues the arcs, past π when they add up past π)',
  }),
  scheme('six-point', '6-point', 'six-point', 'phi', {
    step: 'the 6-point rule (3, −25, 150, 150, −25, 3)/256 on φ, as the assignment’s 4-point rule on φ',
  }),
  scheme('log-exp-6', 'Log-exp 6-point', 'six-point', 'relative', {
    step: 'log-exp 6-point: the 6-point weights (3, −25, 150, 150, −25, 3)/256 on the rotations relative to M, the SLERP midpoint of the two middle parents (the outer ones continued along the arcs)',
  }),
  scheme('b-spline', 'B-spline', 'b-spline', 'relative', {
    step: 'the B-spline’s odd rule (1, 1)/2: the midpoint of two old frames, for rotations the SLERP midpoint',
    moved: 'the B-spline’s even rule (1, 6, 1)/8: a geodesic average about the old frame, R_i exp(Σ w·log(R_iᵀ R_j))',
  }),
]);

/** The scheme ids, in the order the page lists them. */
export const SCHEME_IDS = Object.freeze(SCHEMES.map((s) => s.id));

/** The schemes that average φ itself, and so take the long way where φ does (near θ = π). */
export const PHI_SCHEMES = Object.freeze(idsWhere((s) => s.averages === 'phi'));

/** The schemes that combine relative rotations, unchanged by where φ's branch lies. */
export const RELATIVE_SCHEMES = Object.freeze(idsWhere((s) => s.averages === 'relative'));

/** The schemes whose paths pass through the keyframes (all but the approximating B-spline). */
export const INTERPOLATING = Object.freeze(idsWhere((s) => s.interpolating));

/** The schemes whose frames are rotations (all but direct-r, which averages the entries of R). */
export const ROTATION_SCHEMES = Object.freeze(idsWhere((s) => s.rotations));

/** The assignment's own two schemes, the linear and the 4-point rule on x and φ (eqs. 1–5). */
export const ASSIGNMENT_SCHEMES = Object.freeze(idsWhere((s) => s.assignment));

/**
 * The schemes of the self-check whose path comes only from the student's subdivide function:
 * the page cannot run them on the student's phiToR and RTophi (direct-R has no φ).
 */
export const SUBDIVIDE_ONLY = Object.freeze(idsWhere((s) => s.exercise?.conversions === false));

/**
 * @param {(s: Scheme) => boolean} test
 * @returns {string[]}
 */
function idsWhere(test) {
  return SCHEMES.filter(test).map((s) => s.id);
}

/**
 * Returns the scheme with id `id`, or undefined for an unknown id.
 * @param {string} id
 * @returns {Scheme | undefined}
 */
export function schemeOf(id) {
  return SCHEMES.find((s) => s.id === id);
}

/**
 * Returns the label of scheme `id` ("Log-exp 4-point"), or `id` itself for an unknown one.
 * @param {string} id
 * @returns {string}
 */
export function schemeLabel(id) {
  return schemeOf(id)?.label ?? id;
}

/**
 * Returns the name of scheme `id` within a sentence ("4-point", "direct-R"), or `id` itself
 * for an unknown one.
 * @param {string} id
 * @returns {string}
 */
export function schemeName(id) {
  return schemeOf(id)?.name ?? id;
}

/**
 * Throws an InputError unless `id` is a scheme id; returns it. `what` names it in the message
 * ('scheme' or 'comparison scheme').
 * @param {unknown} id any value
 * @param {string} [what]
 * @returns {string}
 */
export function validateScheme(id, what = 'scheme') {
  if (typeof id !== 'string' || !SCHEME_IDS.includes(id)) {
    throw new InputError(MATH_MESSAGES.unknownScheme(what, id, SCHEME_IDS));
  }
  return id;
}

/**
 * Returns the rule of scheme `id` (RULES); throws for an unknown id.
 * @param {string} id
 * @returns {Rule}
 */
export function ruleOf(id) {
  const s = schemeOf(id);
  if (!s) throw new RangeError(`unknown scheme "${id}"`);
  return ruleById(s.rule);
}
