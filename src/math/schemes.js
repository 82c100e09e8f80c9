/**
 * The schemes, written once: every list, label and mapping of schemes on the page (the
 * controls, the settings' check, the write-up's shading, the self-check's functions) is
 * derived from SCHEMES and RULES here. A new scheme is one entry below plus its rule's step
 * in path.js and rules.js.
 *
 * A scheme is a subdivision rule (RULES) applied to the positions and to something of the
 * rotations (`averages`):
 *   'phi'      the rotation vectors φ of the assignment (R → φ, the rule, φ → R at each level);
 *   'entries'  the nine entries of R, with no repair (not rotations: the mistake the page shows);
 *   'relative' relative rotations from the SLERP midpoint (rules.js), unchanged by φ's branch.
 * Colours are the palette's business (src/styles), by scheme id.
 */
import { InputError, MATH_MESSAGES } from './errors.js';

/**
 * @typedef {'linear' | 'four-point' | 'six-point' | 'b-spline'} RuleId
 * @typedef {'phi' | 'entries' | 'relative'} Averages
 * @typedef {{ readonly id: RuleId, readonly label: string, readonly reach: number,
 *   readonly ends: 'clamp' | 'reflect', readonly interpolating: boolean }} Rule a subdivision
 *   rule: `reach`, how many frames past i and i + 1 it reads on each side; `ends`, the open
 *   end rule (clamp: the end value repeated, the assignment's eq. 3; reflect: point
 *   reflections through the end, rules.js)
 * @typedef {{ readonly fn: string, readonly scheme: string, readonly label: string,
 *   readonly conversions: boolean }} Exercise a student's function of the self-check: its
 *   name, the scheme it implements, what it does, and whether the page can also run that
 *   scheme on the student's phiToR and RTophi
 * @typedef {{ readonly id: string, readonly label: string, readonly rule: RuleId,
 *   readonly averages: Averages, readonly interpolating: boolean,
 *   readonly exercise: Exercise | null }} Scheme
 */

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
    { id: 'linear', label: 'Linear (C⁰)', reach: 0, ends: 'clamp', interpolating: true },
    { id: 'four-point', label: '4-point (C¹)', reach: 1, ends: 'clamp', interpolating: true },
    { id: 'six-point', label: '6-point (C²)', reach: 2, ends: 'reflect', interpolating: true },
    {
      id: 'b-spline',
      label: 'B-spline (C², approximating)',
      reach: 1,
      ends: 'reflect',
      interpolating: false,
    },
  ]).map((r) => Object.freeze(r)),
);

/** What the rules can average, with labels. */
export const AVERAGES = Object.freeze(
  /** @type {readonly { readonly id: Averages, readonly label: string }[]} */ ([
    { id: 'phi', label: 'φ' },
    { id: 'entries', label: 'entries of R' },
    { id: 'relative', label: 'relative rotations' },
  ]).map((a) => Object.freeze(a)),
);

/** The student's subdivide functions of the self-check, in the order it lists them. */
export const EXERCISES = Object.freeze(
  /** @type {readonly Exercise[]} */ ([
    {
      fn: 'subdivide',
      scheme: 'four-point',
      label: '4-point rule on x and φ (eqs. 3–5)',
      conversions: true,
    },
    {
      fn: 'subdivideLinear',
      scheme: 'linear',
      label: 'linear rule on x and φ (eqs. 1, 2)',
      conversions: true,
    },
    {
      fn: 'subdivideDirect',
      scheme: 'direct-r',
      label: '4-point rule on the entries of R (eq. 6)',
      conversions: false,
    },
  ]).map((e) => Object.freeze(e)),
);

/**
 * @param {string} id
 * @param {string} label
 * @param {RuleId} rule
 * @param {Averages} averages
 * @returns {Scheme}
 */
function scheme(id, label, rule, averages) {
  const { interpolating } = /** @type {Rule} */ (RULES.find((r) => r.id === rule));
  const exercise = EXERCISES.find((e) => e.scheme === id) ?? null;
  return Object.freeze({ id, label, rule, averages, interpolating, exercise });
}

/** The schemes, in the order the page lists them. */
export const SCHEMES = Object.freeze([
  scheme('linear', 'Linear', 'linear', 'phi'),
  scheme('four-point', '4-point', 'four-point', 'phi'),
  scheme('direct-r', 'Direct R', 'four-point', 'entries'),
  scheme('slerp', 'SLERP', 'linear', 'relative'),
  scheme('log-exp', 'Log-exp 4-point', 'four-point', 'relative'),
  scheme('six-point', '6-point', 'six-point', 'phi'),
  scheme('log-exp-6', 'Log-exp 6-point', 'six-point', 'relative'),
  scheme('b-spline', 'B-spline', 'b-spline', 'relative'),
]);

/** The scheme ids, in the order the page lists them. */
export const SCHEME_IDS = Object.freeze(SCHEMES.map((s) => s.id));

/** The schemes that average φ itself, and so take the long way where φ does (near θ = π). */
export const PHI_SCHEMES = Object.freeze(idsWhere((s) => s.averages === 'phi'));

/** The schemes that combine relative rotations, unchanged by where φ's branch lies. */
export const RELATIVE_SCHEMES = Object.freeze(idsWhere((s) => s.averages === 'relative'));

/** The schemes whose paths pass through the keyframes (all but the approximating B-spline). */
export const INTERPOLATING = Object.freeze(idsWhere((s) => s.interpolating));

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
  return /** @type {Rule} */ (RULES.find((r) => r.id === s.rule));
}
