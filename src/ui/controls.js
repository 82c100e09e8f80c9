// The sketch's controls: scheme, subdivision levels, compare mode, layers, presets, playback
// and editing buttons. Real labelled HTML elements; they write settings through `app` and
// follow every change of state through app.subscribe.
import { SCHEMES } from '../math/path.js';
import { frameCount } from '../math/path.js';
import { MAX_LEVELS, SPEED_RANGE } from '../state/settings.js';
import { el, uid } from './controlsDom.js';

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
 */
export function createControls(app, container, say) {
  /** Runs `action`; a thrown error becomes a message and nothing else changes. */
  const attempt = (action) => {
    try {
      action();
      return true;
    } catch (err) {
      say(err.message, 'error');
      return false;
    }
  };

  // Scheme.
  const schemeName = uid('scheme');
  const schemeRadios = SCHEMES.map(({ id, label }) => {
    const input = el('input', {
      type: 'radio',
      name: schemeName,
      value: id,
      id: uid('scheme'),
      on: { change: () => attempt(() => app.setScheme(id)) },
    });
    return { id, input, label: el('label', { for: input.id, text: label }) };
  });
  const schemeGroup = el('fieldset', { class: 'control-group schemes' }, [
    el('legend', { text: 'Interpolation scheme' }),
    ...schemeRadios.map(({ input, label }) => el('span', { class: 'choice' }, [input, label])),
  ]);

  // Levels.
  const levelsId = uid('levels');
  const levels = el('input', {
    type: 'range',
    id: levelsId,
    min: '0',
    max: String(MAX_LEVELS),
    step: '1',
    'aria-describedby': `${levelsId}-out`,
    on: {
      input: () => {
        const n = Number(levels.value);
        if (!attempt(() => app.setLevels(n))) levels.value = String(app.levels);
      },
    },
  });
  const levelsOut = el('output', { id: `${levelsId}-out`, for: levelsId });
  const compareId = uid('compare');
  const compare = el(
    'select',
    {
      id: compareId,
      on: {
        change: () => attempt(() => app.setCompare(compare.value === '' ? null : compare.value)),
      },
    },
    [
      el('option', { value: '', text: 'nothing' }),
      ...SCHEMES.map((s) => el('option', { value: s.id, text: s.label })),
    ],
  );
  const closedId = uid('closed');
  const closed = el('input', {
    type: 'checkbox',
    id: closedId,
    on: {
      change: () => {
        if (!attempt(() => app.setClosed(closed.checked))) closed.checked = app.closed;
      },
    },
  });
  const subdivision = el('div', { class: 'control-group' }, [
    el('label', { for: levelsId, text: 'Subdivision levels' }),
    levels,
    levelsOut,
    el('span', { class: 'control-row' }, [
      el('label', { for: compareId, text: 'Compare with' }),
      compare,
    ]),
    el('span', { class: 'control-row' }, [
      closed,
      el('label', { for: closedId, text: 'Closed loop' }),
    ]),
  ]);

  // Layers.
  const layerBoxes = Object.entries(LAYER_LABELS).map(([layer, text]) => {
    const input = el('input', {
      type: 'checkbox',
      id: uid('layer'),
      on: { change: () => attempt(() => app.setView(layer, input.checked)) },
    });
    return {
      layer,
      input,
      node: el('span', { class: 'choice' }, [input, el('label', { for: input.id, text })]),
    };
  });
  const layers = el('fieldset', { class: 'control-group' }, [
    el('legend', { text: 'Show' }),
    ...layerBoxes.map((b) => b.node),
  ]);

  // Presets.
  const presetId = uid('preset');
  const presetNote = el('p', { class: 'control-note', id: `${presetId}-note` });
  const preset = el(
    'select',
    {
      id: presetId,
      'aria-describedby': presetNote.id,
      on: {
        change: () => {
          if (preset.value === '') return;
          const chosen = app.presets.find((p) => p.id === preset.value);
          if (attempt(() => app.loadPreset(preset.value))) {
            presetNote.textContent = chosen.note;
            say(`Loaded the preset “${chosen.label}”.`);
          }
        },
      },
    },
    [
      el('option', { value: '', text: 'choose…' }),
      ...app.presets.map((p) => el('option', { value: p.id, text: p.label })),
    ],
  );
  const presets = el('div', { class: 'control-group' }, [
    el('label', { for: presetId, text: 'Preset' }),
    preset,
    presetNote,
  ]);

  // Playback.
  const play = el('button', {
    type: 'button',
    on: { click: () => (app.playing ? app.pause() : app.play()) },
  });
  const speedId = uid('speed');
  const speed = el('input', {
    type: 'range',
    id: speedId,
    min: String(SPEED_RANGE[0]),
    max: '3',
    step: '0.05',
    on: { input: () => attempt(() => app.setSpeed(Number(speed.value))) },
  });
  const speedOut = el('output', { for: speedId });
  const timeId = uid('time');
  const time = el('input', {
    type: 'range',
    id: timeId,
    min: '0',
    max: String(TIME_STEPS),
    step: '1',
    on: {
      input: () => {
        app.pause();
        attempt(() => app.setTime(Number(time.value) / TIME_STEPS));
      },
    },
  });
  const loopId = uid('loop');
  const loop = el('input', {
    type: 'checkbox',
    id: loopId,
    on: { change: () => attempt(() => app.setLoop(loop.checked)) },
  });
  const playback = el('div', { class: 'control-group playback' }, [
    play,
    el('label', { for: timeId, text: 'Time' }),
    time,
    el('label', { for: speedId, text: 'Speed' }),
    speed,
    speedOut,
    el('span', { class: 'choice' }, [loop, el('label', { for: loopId, text: 'Loop' })]),
  ]);

  // Editing.
  const button = (text, action) =>
    el('button', { type: 'button', text, on: { click: () => attempt(action) } });
  const fit = button('Fit view', () => app.fitView());
  fit.title = 'Frame every keyframe and the whole path (F)';
  const add = button('Add keyframe', () => app.insertKeyframe());
  const remove = button('Delete keyframe', () => app.deleteKeyframe());
  const undo = button('Undo', () => app.undo());
  const redo = button('Redo', () => app.redo());
  const turnId = uid('turn');
  const turn = el('input', {
    type: 'checkbox',
    id: turnId,
    on: { change: () => app.setDragMode(turn.checked ? 'turn' : 'move') },
  });
  const editing = el('div', { class: 'control-group editing' }, [
    fit,
    add,
    remove,
    undo,
    redo,
    el('span', { class: 'choice' }, [
      turn,
      el('label', { for: turnId }, [
        'Dragging turns keyframes',
        el('span', { class: 'mouse-only', text: ' (Shift swaps)' }),
      ]),
    ]),
  ]);

  container.append(schemeGroup, subdivision, layers, presets, playback, editing);

  function update() {
    for (const { id, input } of schemeRadios) input.checked = id === app.scheme;
    levels.value = String(app.levels);
    const frames = frameCount(app.keyframeCount, app.levels, app.closed);
    levelsOut.textContent = `${app.levels} (${frames.toLocaleString('en')} frames)`;
    compare.value = app.compare ?? '';
    closed.checked = app.closed;
    const view = app.view;
    for (const { layer, input } of layerBoxes) input.checked = view[layer];
    updatePlayback();
    remove.disabled = app.keyframeCount <= (app.closed ? 3 : 2) || app.selected < 0;
    undo.disabled = !app.canUndo;
    redo.disabled = !app.canRedo;
    turn.checked = app.dragMode === 'turn';
  }

  function updatePlayback() {
    play.textContent = app.playing ? 'Pause' : 'Play';
    if (document.activeElement !== time) time.value = String(Math.round(app.time * TIME_STEPS));
    if (document.activeElement !== speed) speed.value = String(app.speed);
    speedOut.textContent = `${app.speed.toFixed(2)} keyframes/s`;
    loop.checked = app.loop;
  }

  app.subscribe((_, change) => (change.kind === 'playback' ? updatePlayback() : update()));
  update();
  return { update };
}
