// The keyframe panel: one row per keyframe with its position and φ as axis and angle in
// degrees, editable by typing. A bad value is refused with a message and the old value is
// put back; the rows follow dragging, undo and presets through app.subscribe.
import { fromAxisAngleDegrees, toAxisAngleDegrees } from '../../state/keyframes.js';
import { h } from '../dom.js';

const FIELDS = [
  { key: 'x', label: 'x', group: 'position', index: 0, digits: 2 },
  { key: 'y', label: 'y', group: 'position', index: 1, digits: 2 },
  { key: 'z', label: 'z', group: 'position', index: 2, digits: 2 },
  { key: 'ux', label: 'axis x', group: 'axis', index: 0, digits: 3 },
  { key: 'uy', label: 'axis y', group: 'axis', index: 1, digits: 3 },
  { key: 'uz', label: 'axis z', group: 'axis', index: 2, digits: 3 },
  { key: 'angle', label: 'angle (degrees)', group: 'angle', index: 0, digits: 1 },
];

/** Parses a typed number ("1.5", "-2", "1e-3"; a comma is read as a decimal point), or NaN. */
export function parseTypedNumber(text) {
  const t = String(text).trim().replace(',', '.');
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t)) return NaN;
  return Number(t);
}

function displayValues(kf) {
  const { axis, angle } = toAxisAngleDegrees(kf.rotation);
  return { position: kf.position, axis, angle: [angle] };
}

/** Builds the panel into `container`; `say(message, kind)` shows messages. */
export function createKeyframePanel(app, container, say) {
  const tbody = h('tbody');
  const table = h('table', { class: 'keyframe-table' }, [
    h('caption', { text: 'Keyframes: position and rotation φ = θu (axis u, angle θ)' }),
    h('thead', {}, [
      h('tr', {}, [
        h('th', { scope: 'col', text: '#' }),
        ...FIELDS.map((f) => h('th', { scope: 'col', text: f.label })),
      ]),
    ]),
    tbody,
  ]);
  container.append(table);
  let rows = [];

  function format(value, digits) {
    const s = value.toFixed(digits);
    return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
  }

  function commit(i, field, input) {
    const value = parseTypedNumber(input.value);
    const name = `keyframe ${i + 1} ${field.label}`;
    const kf = app.keyframes[i];
    const shown = displayValues(kf);
    const restore = () => {
      input.value = format(shown[field.group][field.index], field.digits);
    };
    if (!Number.isFinite(value)) {
      say(
        `“${input.value}” is not a number; ${name} stays ${format(shown[field.group][field.index], field.digits)}.`,
        'error',
      );
      restore();
      return;
    }
    try {
      if (field.group === 'position') {
        const position = kf.position.slice();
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
      // about the opposite axis.
      const stored = displayValues(app.keyframes[i]);
      rows[i].inputs.forEach((other, k) => {
        const f = FIELDS[k];
        other.value = format(stored[f.group][f.index], f.digits);
      });
      say(`Set ${name} to ${value}.`);
    } catch (err) {
      say(
        `${err.message}; ${name} stays ${format(shown[field.group][field.index], field.digits)}.`,
        'error',
      );
      restore();
    }
  }

  function build() {
    tbody.replaceChildren();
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
          onkeydown: (event) => {
            if (event.key === 'Enter') input.dispatchEvent(new Event('change'));
          },
        });
        return input;
      });
      const header = h('th', { scope: 'row', text: String(i + 1) });
      const tr = h('tr', {}, [header, ...inputs.map((input) => h('td', {}, [input]))]);
      tbody.append(tr);
      return { tr, inputs };
    });
  }

  function update() {
    const keyframes = app.keyframes;
    if (rows.length !== keyframes.length) build();
    keyframes.forEach((kf, i) => {
      const shown = displayValues(kf);
      FIELDS.forEach((field, k) => {
        const input = rows[i].inputs[k];
        if (document.activeElement === input) return;
        const text = format(shown[field.group][field.index], field.digits);
        if (input.value !== text) input.value = text;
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
