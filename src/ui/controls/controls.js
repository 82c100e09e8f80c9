// The sketch's controls: scheme, subdivision levels, compare mode, layers, presets, playback
// and editing buttons. Real labelled HTML elements; they write settings through `app` and
// follow every change of state through app.subscribe.
import { SCHEME_AVERAGES, SCHEME_RULES, SCHEMES } from '../../math/path.js';
import { frameCount } from '../../math/path.js';
import {
  MAX_KEYFRAMES,
  MAX_LEVELS,
  MIN_KEYFRAMES,
  MIN_KEYFRAMES_CLOSED,
} from '../../math/limits.js';
import { SPEED_RANGE } from '../../state/limits.js';
import { messageOf } from '../../state/messages.js';
import { h, setText, uid } from '../dom.js';
import { withCommas } from '../numbers.js';

/** @type {Record<'keyframes' | 'ghosts' | 'path' | 'object', string>} */
const LAYER_LABELS = {
  keyframes: 'Keyframes',
  ghosts: 'Ghosts',
  path: 'Path',
  object: 'Moving object',
};
/** Steps of the time scrubber. */
const TIME_STEPS = 1000;

/**
 * Builds the controls into `container` for `app`; `say(message, kind)` shows a message to
 * the user (kind 'error' for refusals). Returns { update() }.
 * @param {import('../../app.js').PoseApp} app
 * @param {HTMLElement} container
 * @param {(text: string, kind?: string) => void} say
 */
export function createControls(app, container, say) {
  /**
   * Runs `action`; a thrown error becomes a message and nothing else changes.
   * @param {() => unknown} action
   */
  const attempt = (action) => {
    try {
      action();
      return true;
    } catch (err) {
      say(messageOf(err), 'error');
      return false;
    }
  };

  // Scheme.
  const schemeName = uid('scheme');
  const schemeRadios = SCHEMES.map(({ id, label }) => {
    const input = h('input', {
      type: 'radio',
      name: schemeName,
      value: id,
      id: uid('scheme'),
      onchange: () => attempt(() => app.setScheme(id)),
    });
    return { id, input, label: h('label', { for: input.id, text: label }) };
  });
  // One radio group, laid out as rule × what it averages, so that the structure shows.
  const schemeGroup = h('fieldset', { class: 'control-group schemes' }, [
    h('legend', { text: 'Interpolation scheme' }),
    schemeGrid(schemeRadios),
  ]);

  // Levels.
  const levelsId = uid('levels');
  const levels = h('input', {
    type: 'range',
    id: levelsId,
    min: '0',
    max: String(MAX_LEVELS),
    step: '1',
    'aria-describedby': `${levelsId}-out`,
    oninput: () => {
      const n = Number(levels.value);
      if (!attempt(() => app.setLevels(n))) levels.value = String(app.levels);
    },
  });
  const levelsOut = h('output', { id: `${levelsId}-out`, for: levelsId });
  const compareId = uid('compare');
  const compare = h(
    'select',
    {
      id: compareId,
      onchange: () => attempt(() => app.setCompare(compare.value === '' ? null : compare.value)),
    },
    [
      h('option', { value: '', text: 'nothing' }),
      ...SCHEMES.map((s) => h('option', { value: s.id, text: s.label })),
    ],
  );
  const closedId = uid('closed');
  const closed = h('input', {
    type: 'checkbox',
    id: closedId,
    onchange: () => {
      if (!attempt(() => app.setClosed(closed.checked))) closed.checked = app.closed;
    },
  });
  const subdivision = h('div', { class: 'control-group' }, [
    h('label', { for: levelsId, text: 'Subdivision levels' }),
    levels,
    levelsOut,
    h('span', { class: 'control-row' }, [
      h('label', { for: compareId, text: 'Compare with' }),
      compare,
    ]),
    h('span', { class: 'control-row' }, [
      closed,
      h('label', { for: closedId, text: 'Closed loop' }),
    ]),
  ]);

  // Layers.
  const layerBoxes = Object.entries(LAYER_LABELS).map(([name, text]) => {
    const layer = /** @type {keyof typeof LAYER_LABELS} */ (name);
    const input = h('input', {
      type: 'checkbox',
      id: uid('layer'),
      onchange: () => attempt(() => app.setView(layer, input.checked)),
    });
    return {
      layer,
      input,
      node: h('span', { class: 'choice' }, [input, h('label', { for: input.id, text })]),
    };
  });
  const layers = h('fieldset', { class: 'control-group' }, [
    h('legend', { text: 'Show' }),
    ...layerBoxes.map((b) => b.node),
  ]);

  // Presets.
  const presetId = uid('preset');
  const presetNote = h('p', { class: 'control-note', id: `${presetId}-note` });
  const preset = h(
    'select',
    {
      id: presetId,
      'aria-describedby': presetNote.id,
      onchange: () => {
        if (preset.value === '') return;
        const chosen = app.presets.find((p) => p.id === preset.value);
        if (chosen && attempt(() => app.loadPreset(preset.value))) {
          presetNote.textContent = chosen.note;
          say(`Loaded the preset “${chosen.label}”.`);
        }
      },
    },
    [
      h('option', { value: '', text: 'choose…' }),
      ...app.presets.map((p) => h('option', { value: p.id, text: p.label })),
    ],
  );
  const presets = h('div', { class: 'control-group' }, [
    h('label', { for: presetId, text: 'Preset' }),
    preset,
    presetNote,
  ]);

  // Playback.
  const play = h('button', {
    type: 'button',
    onclick: () => (app.playing ? app.pause() : app.play()),
  });
  const speedId = uid('speed');
  const speed = h('input', {
    type: 'range',
    id: speedId,
    min: String(SPEED_RANGE[0]),
    max: '3',
    step: '0.05',
    oninput: () => attempt(() => app.setSpeed(Number(speed.value))),
  });
  const speedOut = h('output', { for: speedId });
  const timeId = uid('time');
  const time = h('input', {
    type: 'range',
    id: timeId,
    min: '0',
    max: String(TIME_STEPS),
    step: '1',
    oninput: () => {
      app.pause();
      attempt(() => app.setTime(Number(time.value) / TIME_STEPS));
    },
  });
  /** The time slider's width in CSS pixels. */
  let timeWidth = 0;
  new ResizeObserver(([entry]) => (timeWidth = entry.contentRect.width)).observe(time);
  const loopId = uid('loop');
  const loop = h('input', {
    type: 'checkbox',
    id: loopId,
    onchange: () => attempt(() => app.setLoop(loop.checked)),
  });
  const playback = h('div', { class: 'control-group playback' }, [
    play,
    h('label', { for: timeId, text: 'Time' }),
    time,
    h('label', { for: speedId, text: 'Speed' }),
    speed,
    speedOut,
    h('span', { class: 'choice' }, [loop, h('label', { for: loopId, text: 'Loop' })]),
  ]);

  // Editing.
  /** @param {string} text @param {() => unknown} action */
  const button = (text, action) =>
    h('button', { type: 'button', text, onclick: () => attempt(action) });
  const fit = button('Fit view', () => app.fitView());
  fit.title = 'Frame every keyframe and the whole path (F)';
  const add = button('Add keyframe', () => app.insertKeyframe());
  const remove = button('Delete keyframe', () => app.deleteKeyframe());
  const undo = button('Undo', () => app.undo());
  const redo = button('Redo', () => app.redo());
  const turnId = uid('turn');
  const turn = h('input', {
    type: 'checkbox',
    id: turnId,
    onchange: () => app.setDragMode(turn.checked ? 'turn' : 'move'),
  });
  const editing = h('div', { class: 'control-group editing' }, [
    fit,
    add,
    remove,
    undo,
    redo,
    h('span', { class: 'choice' }, [
      turn,
      h('label', { for: turnId }, [
        'Dragging turns keyframes',
        h('span', { class: 'mouse-only', text: ' (Shift swaps)' }),
      ]),
    ]),
  ]);

  container.append(schemeGroup, subdivision, layers, presets, playback, editing);

  function update() {
    for (const { id, input } of schemeRadios) input.checked = id === app.scheme;
    levels.value = String(app.levels);
    const frames = frameCount(app.keyframeCount, app.levels, app.closed);
    levelsOut.textContent = `${app.levels} (${withCommas(frames)} frames)`;
    compare.value = app.compare ?? '';
    closed.checked = app.closed;
    const view = app.view;
    for (const { layer, input } of layerBoxes) input.checked = view[layer];
    updatePlayback();
    add.disabled = app.keyframeCount >= MAX_KEYFRAMES;
    const least = app.closed ? MIN_KEYFRAMES_CLOSED : MIN_KEYFRAMES;
    remove.disabled = app.keyframeCount <= least || app.selected < 0;
    undo.disabled = !app.canUndo;
    redo.disabled = !app.canRedo;
    turn.checked = app.dragMode === 'turn';
  }

  // At every animation frame while playing: what did not change is not written, since a new
  // text node or slider value has the browser lay out and paint the page again
  // (bench/longTasks.js).
  function updatePlayback() {
    setText(play, app.playing ? 'Pause' : 'Play');
    // Playing, the slider moves when its thumb would move a pixel.
    const at = Math.round(app.time * TIME_STEPS);
    const moved = Math.abs(at - Number(time.value)) * timeWidth >= TIME_STEPS;
    if (document.activeElement !== time && (moved || !app.playing)) time.value = String(at);
    if (document.activeElement !== speed) speed.value = String(app.speed);
    setText(speedOut, `${app.speed.toFixed(2)} keyframes/s`);
    loop.checked = app.loop;
  }

  app.subscribe((_, change) => (change.kind === 'playback' ? updatePlayback() : update()));
  update();
  return { update };
}

/**
 * The scheme radios in a table: a row a rule, a column what it averages (stacked on a phone,
 * src/styles/devices.css).
 * @param {{ id: string, input: HTMLInputElement, label: HTMLLabelElement }[]} radios
 */
function schemeGrid(radios) {
  /** @param {string} rule @param {string} averages */
  const cell = (rule, averages) => {
    const found = SCHEMES.filter((s) => s.rule === rule && s.averages === averages);
    const label = SCHEME_AVERAGES.find((a) => a.id === averages)?.label ?? averages;
    return h(
      'td',
      // On a phone the grid is stacked, a rule a row: each choice then says what it averages.
      { 'data-averages': found.length ? label : null },
      found.map((s) => {
        const radio = radios.find((r) => r.id === s.id);
        return h('span', { class: 'choice' }, radio ? [radio.input, radio.label] : []);
      }),
    );
  };
  return h('table', { class: 'scheme-grid' }, [
    h('thead', {}, [
      h('tr', {}, [
        h('th', { scope: 'col', text: 'rule ↓  averages →' }),
        ...SCHEME_AVERAGES.map((a) => h('th', { scope: 'col', text: a.label })),
      ]),
    ]),
    h(
      'tbody',
      {},
      SCHEME_RULES.map((r) =>
        h('tr', {}, [
          h('th', { scope: 'row', text: r.label }),
          ...SCHEME_AVERAGES.map((a) => cell(r.id, a.id)),
        ]),
      ),
    ),
  ]);
}
