// The keyframe panel: one row per keyframe with its position and φ as axis and angle in
// degrees, editable by typing. Enter or Tab commits a cell once, exactly as typed (one undo
// step), and the cell keeps showing what was typed while the value is unchanged. A bad value
// is refused with a message and the old value is put back; the rows follow dragging, undo
// and presets through app.subscribe.
import { POSITION_LIMIT } from '../../state/limits.js';
import { fromAxisAngleDegrees, toAxisAngleDegrees } from '../../state/keyframes.js';
import { MESSAGES, messageOf } from '../../state/messages.js';
import { h } from '../dom.js';
import { DECIMAL_NUMBER } from '../../state/numberText.js';

/**
 * @typedef {{ key: string, label: string, group: 'position' | 'axis' | 'angle',
 *   index: number, digits: number }} Field one column of the table
 * @typedef {{ position: ArrayLike<number>, axis: number[], angle: number[] }} Shown what a
 *   row shows: position, φ's axis and angle (degrees)
 * @typedef {{ text: string, value: number }} Typed
 */

/** @type {Field[]} */
const FIELDS = [
  { key: 'x', label: 'x', group: 'position', index: 0, digits: 2 },
  { key: 'y', label: 'y', group: 'position', index: 1, digits: 2 },
  { key: 'z', label: 'z', group: 'position', index: 2, digits: 2 },
  { key: 'ux', label: 'axis x', group: 'axis', index: 0, digits: 3 },
  { key: 'uy', label: 'axis y', group: 'axis', index: 1, digits: 3 },
  { key: 'uz', label: 'axis z', group: 'axis', index: 2, digits: 3 },
  { key: 'angle', label: 'angle (degrees)', group: 'angle', index: 0, digits: 1 },
];

/** "1,000" and "-12,500": a thousands separator in English, a decimal comma elsewhere. */
const THOUSANDS = /^[+-]?[1-9]\d{0,2},\d{3}$/;

/**
 * Reads a typed number ("1.5", "-2", "1e-3"; a comma is read as a decimal point, "0,25"):
 * `{ value }`, or `{ problem }` with the sentence saying why it is not taken ("1,000" is
 * refused because it reads as a thousand or as one).
 * @param {unknown} text
 * @returns {{ value: number, problem?: undefined } | { problem: string, value?: undefined }}
 */
export function readTypedNumber(text) {
  const typed = String(text).trim();
  if (THOUSANDS.test(typed)) return { problem: MESSAGES.typedAmbiguous(typed) };
  const t = typed.replace(',', '.');
  if (!DECIMAL_NUMBER.test(t)) return { problem: MESSAGES.typedNotNumber(typed) };
  const value = Number(t);
  if (!Number.isFinite(value)) return { problem: MESSAGES.typedTooLarge(typed) };
  return { value };
}

/**
 * A value rounded to `digits` decimals for a cell, with no "-0.00".
 * @param {number} value
 * @param {number} digits
 * @returns {string}
 */
export function formatCell(value, digits) {
  const s = value.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}

/**
 * What a cell shows for `value`: the text typed there, `typed = { text, value }`, while the
 * value is still the one typed (to rounding of the conversion to R and back), else the
 * value rounded to `digits`.
 * @param {Typed | undefined} typed
 * @param {number} value
 * @param {number} digits
 * @returns {string}
 */
export function textFor(typed, value, digits) {
  if (typed && Math.abs(typed.value - value) <= 1e-9 * Math.max(1, Math.abs(value))) {
    return typed.text;
  }
  return formatCell(value, digits);
}

/**
 * @param {import('../../math/types.js').Keyframe} kf
 * @returns {Shown}
 */
function displayValues(kf) {
  const { axis, angle } = toAxisAngleDegrees(kf.rotation);
  return { position: kf.position, axis, angle: [angle] };
}

/**
 * Builds the panel into `container`; `say(message, kind)` shows messages.
 * @param {import('../../app.js').PoseApp} app
 * @param {HTMLElement} container
 * @param {(text: string, kind?: string) => void} say
 */
export function createKeyframePanel(app, container, say) {
  const tbody = h('tbody');
  const table = h('table', { class: 'keyframe-table' }, [
    h('caption', {
      text:
        'Keyframes: position (within ±' +
        POSITION_LIMIT +
        ' on each axis) and rotation φ = θu (axis u, angle θ)',
    }),
    h('thead', {}, [
      h('tr', {}, [
        h('th', { scope: 'col', text: '#' }),
        ...FIELDS.map((f) => h('th', { scope: 'col', text: f.label })),
      ]),
    ]),
    tbody,
  ]);
  container.append(table);
  /** @type {{ tr: HTMLTableRowElement, inputs: HTMLInputElement[] }[]} */
  let rows = [];
  /** @type {WeakMap<HTMLInputElement, Typed>} Per cell: the text last typed and committed. */
  const typedText = new WeakMap();
  /** @type {WeakMap<HTMLInputElement, string>} Per cell: the text the page last put there. */
  const shownText = new WeakMap();
  /** True while build() takes the old rows away (the browser may commit a focused cell then). */
  let rebuilding = false;

  /** @param {HTMLInputElement} input @param {Field} field @param {number} value */
  function cellText(input, field, value) {
    const text = textFor(typedText.get(input), value, field.digits);
    if (text !== typedText.get(input)?.text) typedText.delete(input);
    return text;
  }

  /** @param {HTMLInputElement} input @param {Field} field @param {number} value */
  function show(input, field, value) {
    const text = cellText(input, field, value);
    if (input.value !== text) input.value = text;
    shownText.set(input, text);
  }

  /**
   * Commits the text of one cell, once: nothing happens when it is what the cell shows.
   * @param {number} i
   * @param {Field} field
   * @param {HTMLInputElement} input
   */
  function commit(i, field, input) {
    if (rebuilding || input.value === shownText.get(input)) return;
    // Read once: the update below redraws the table, this cell included.
    const text = input.value.trim();
    const read = readTypedNumber(text);
    const name = `Keyframe ${i + 1} ${field.label}`;
    const kf = app.keyframes[i];
    if (!kf) {
      say(MESSAGES.rowGone(i, text), 'error');
      return;
    }
    const shown = displayValues(kf);
    const before = shown[field.group][field.index];
    const restore = () => show(input, field, before);
    if (read.problem !== undefined) {
      say(`${read.problem} ${name} stays ${cellText(input, field, before)}.`, 'error');
      restore();
      return;
    }
    const { value } = read;
    const previous = typedText.get(input);
    // Kept before the update, so that the redraw it causes shows the digits typed.
    typedText.set(input, { text, value });
    try {
      if (field.group === 'position') {
        const position = Array.from(kf.position);
        position[field.index] = value;
        app.updateKeyframe(i, { position });
      } else {
        const axis = shown.axis.slice();
        let angle = shown.angle[0];
        if (field.group === 'axis') axis[field.index] = value;
        else angle = value;
        app.updateKeyframe(i, { rotation: fromAxisAngleDegrees(axis, angle) });
      }
      // Show the value as stored: φ is kept with θ in [0°, 180°], so 200° reads back as 160°
      // about the opposite axis; a value kept as typed reads back as typed.
      const stored = displayValues(app.keyframes[i]);
      rows[i].inputs.forEach((other, k) => {
        const f = FIELDS[k];
        show(other, f, stored[f.group][f.index]);
      });
      say(`Set ${name.toLowerCase()} to ${value}.`);
    } catch (err) {
      if (previous) typedText.set(input, previous);
      else typedText.delete(input);
      say(`${messageOf(err)} ${name} stays ${cellText(input, field, before)}.`, 'error');
      restore();
    }
  }

  /** The cell being typed in, with text not yet committed: `{ i, k, text }`, or null. */
  function typing() {
    for (const [i, { inputs }] of rows.entries()) {
      const k = inputs.findIndex((input) => input === document.activeElement);
      if (k >= 0 && inputs[k].value !== shownText.get(inputs[k])) {
        return { i, k, text: inputs[k].value };
      }
    }
    return null;
  }

  function build() {
    // The list changed length (another tab, undo) while a cell was being typed in: its text
    // goes into the same cell of the new rows, or, when that row is gone, is said not applied.
    const typed = typing();
    rebuilding = true;
    try {
      tbody.replaceChildren();
    } finally {
      rebuilding = false;
    }
    rows = app.keyframes.map((_, i) => {
      const inputs = FIELDS.map((field) => {
        const input = h('input', {
          type: 'text',
          inputmode: 'decimal',
          size: '6',
          'aria-label': `Keyframe ${i + 1} ${field.label}`,
          onchange: () => commit(i, field, input),
          onfocus: () => {
            if (app.selected !== i) app.select(i);
          },
          // Enter commits at once; the change event the browser may send after it then
          // finds the cell showing what it holds and commits nothing.
          onkeydown: (/** @type {KeyboardEvent} */ event) => {
            if (event.key === 'Enter') commit(i, field, input);
          },
        });
        return input;
      });
      const header = h('th', { scope: 'row', text: String(i + 1) });
      const tr = h('tr', {}, [header, ...inputs.map((input) => h('td', {}, [input]))]);
      tbody.append(tr);
      return { tr, inputs };
    });
    if (!typed) return;
    const input = rows[typed.i]?.inputs[typed.k];
    if (!input) {
      say(MESSAGES.rowGone(typed.i, typed.text.trim()), 'error');
      return;
    }
    input.value = typed.text;
    input.focus();
  }

  function update() {
    const keyframes = app.keyframes;
    if (rows.length !== keyframes.length) build();
    keyframes.forEach((kf, i) => {
      const shown = displayValues(kf);
      FIELDS.forEach((field, k) => {
        const input = rows[i].inputs[k];
        if (document.activeElement === input && input.value !== shownText.get(input)) return;
        show(input, field, shown[field.group][field.index]);
      });
      rows[i].tr.classList.toggle('selected', i === app.selected);
      if (i === app.selected) rows[i].tr.setAttribute('aria-current', 'true');
      else rows[i].tr.removeAttribute('aria-current');
    });
  }

  app.subscribe((_, change) => {
    if (change.kind === 'keyframes' || change.kind === 'view') update();
  });
  update();
  return { update };
}
