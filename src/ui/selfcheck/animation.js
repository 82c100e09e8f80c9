/**
 * "Animate with my functions": the student's code computes the linear and 4-point paths of
 * the current keyframes in the worker; the chosen one is drawn over the sketch as an overlay
 * in its own colour, and the largest deviation of each from the page's path is shown. Any
 * failure removes the overlay and leaves the reference path running.
 */
import { runInWorker } from '../../selfcheck/client.js';
import { unpackFrames } from '../../selfcheck/frames.js';
import { STUDENT_SCHEMES } from '../../selfcheck/studentPath.js';
import { validateAnimationPaths } from '../../selfcheck/subdivideAnswer.js';
import { SKETCH } from '../../styles/palette.js';
import { schemeLabel, schemeName, SUBDIVIDE_ONLY } from '../../math/schemes.js';
import { h } from '../dom.js';
import { formatError, formatNumber, progressText } from './format.js';

/**
 * @typedef {Omit<import('../../selfcheck/subdivideAnswer.js').CheckedPath, 'frames'>
 *   & { frames: ReturnType<typeof unpackFrames> }} DrawnPath a checked path, drawn
 */

/** The overlay id of the student's path. */
export const OVERLAY_ID = 'self-check';

/** The colour of the student's path and object. */
export const OVERLAY_COLOR = SKETCH.student;

/** The paths the panel can draw: linear and 4-point, and direct R when subdivideDirect is written. */
const ANIMATED_SCHEMES = [...Object.keys(STUDENT_SCHEMES), ...SUBDIVIDE_ONLY];

/**
 * Returns "(frame 12, t = 1.5)": where a path deviates most, as a frame and in keyframe units.
 * @param {{ source?: unknown, frame: number }} p
 * @param {number} levels
 */
function whereText(p, levels) {
  if (!p.source) return `(frame ${p.frame})`;
  return `(frame ${p.frame}, t = ${formatNumber(p.frame / 2 ** levels)})`;
}

/** Returns the accessible name of a path's radio: "My linear path", "My direct-R path". */
function radioLabel(/** @type {string} */ scheme) {
  return `My ${schemeName(scheme)} path`;
}

/**
 * Returns the request that asks the worker for the student's paths of the app's keyframes.
 * @param {import('../../app.js').PoseApp} app
 * @param {string} source the student's code
 * @returns {import('../../selfcheck/protocol.js').AnimateRequest}
 */
export function animationRequest(app, source) {
  return {
    type: 'animate',
    source,
    keyframes: app.keyframes.map((k) => ({
      position: Array.from(k.position),
      rotation: Array.from(k.rotation),
    })),
    levels: app.levels,
    closed: Boolean(app.closed),
    schemes: Object.keys(STUDENT_SCHEMES),
  };
}

/**
 * Builds the animation controls into `container` and returns
 * `{ animate(source) → Promise<answer>, hide(), get shown() }`. `report(text, kind)` shows
 * a message in the panel.
 * @param {import('../../app.js').PoseApp} app
 * @param {HTMLElement} container
 * @param {{ report: (text: string, kind: string) => void, getSource: () => string,
 *   mayReload?: () => boolean }} options mayReload: as runInWorker's
 */
export function createAnimation(app, container, { report, getSource, mayReload }) {
  /**
   * The checked paths by scheme, their frames unpacked (null while none is drawn).
   * @type {Record<string, DrawnPath> | null}
   */
  let paths = null;
  /** Whether the drawn paths are of a closed loop. */
  let pathsClosed = false;
  /** @type {import('../../selfcheck/client.js').Run<import('../../selfcheck/protocol.js').AnimateRequest> | null} */
  let current = null;
  let shown = false;
  const radios = ANIMATED_SCHEMES.map((scheme) =>
    h('input', {
      type: 'radio',
      name: 'self-check-scheme',
      value: scheme,
      id: `self-check-scheme-${scheme}`,
      disabled: SUBDIVIDE_ONLY.includes(scheme),
    }),
  );
  const directRadio = /** @type {HTMLInputElement} */ (
    radios.find((radio) => SUBDIVIDE_ONLY.includes(radio.value))
  );
  const initial = app.scheme in STUDENT_SCHEMES ? app.scheme : 'four-point';
  radios.forEach((radio) => (radio.checked = radio.value === initial));
  const fieldset = h('fieldset', { class: 'self-check-scheme' }, [
    h('legend', { text: 'Which of my paths to draw' }),
    // Names of their own ("My linear path"), apart from the sketch's scheme radios.
    ...radios.map((radio) => h('label', { for: radio.id }, [radio, ` ${radioLabel(radio.value)}`])),
  ]);
  const deviations = h('p', { class: 'self-check-deviation', 'aria-live': 'polite' });
  const notes = h('p', { class: 'self-check-subdivide-notes', 'aria-live': 'polite' });
  const hideButton = h('button', { type: 'button', text: 'Hide my path', disabled: true });
  const worstButton = h('button', {
    type: 'button',
    text: 'Go to the largest deviation',
    disabled: true,
  });
  container.append(fieldset, deviations, notes, worstButton, hideButton);

  function chosenScheme() {
    const scheme = radios.find((radio) => radio.checked)?.value ?? 'four-point';
    return paths && !paths[scheme] ? 'four-point' : scheme;
  }

  function draw() {
    if (!paths) return;
    const scheme = chosenScheme();
    const { fn } = paths[scheme];
    app.setOverlay(OVERLAY_ID, paths[scheme].frames, {
      color: OVERLAY_COLOR,
      label: `Your ${fn ?? 'functions'} (${schemeLabel(scheme)})`,
      closed: pathsClosed,
    });
    shown = true;
    hideButton.disabled = false;
    worstButton.disabled = false;
  }

  function hide() {
    current?.cancel();
    paths = null;
    shown = false;
    hideButton.disabled = true;
    worstButton.disabled = true;
    deviations.textContent = '';
    for (const key of Object.keys(deviations.dataset)) delete deviations.dataset[key];
    notes.textContent = '';
    directRadio.disabled = true;
    app.setOverlay(OVERLAY_ID, null);
  }

  /**
   * @param {ReturnType<typeof validateAnimationPaths>} checked
   * @param {number} levels
   */
  function showDeviations(checked, levels) {
    deviations.textContent =
      'Largest deviation from the page’s path: ' +
      Object.entries(checked.paths)
        .map(([scheme, p]) => {
          const made = p.fn ? ` from your ${p.fn}` : '';
          return `${schemeLabel(scheme)}${made} ${formatError(p.deviation)} ${whereText(p, levels)}`;
        })
        .join(', ') +
      '.';
    for (const [scheme, p] of Object.entries(checked.paths)) {
      // data-four-point, data-four-point-source, …
      const key = scheme.replace(/-(\w)/g, (_, c) => c.toUpperCase());
      deviations.dataset[key] = String(p.deviation);
      deviations.dataset[`${key}Source`] = p.source ?? 'conversions';
    }
    notes.textContent = checked.notes.join(' ');
  }

  /** @param {string} source */
  async function animate(source) {
    current?.cancel();
    // Beside the page's path of the same scheme when the page shows linear or 4-point.
    if (app.scheme in STUDENT_SCHEMES) {
      radios.forEach((radio) => (radio.checked = radio.value === app.scheme));
    }
    const request = animationRequest(app, source);
    /** @type {import('../../selfcheck/client.js').Run<typeof request>} */
    const run = runInWorker(request, {
      onProgress: (progress) => current === run && report(progressText('Computing your path', progress), 'busy'), // prettier-ignore
      mayReload,
    });
    current = run;
    const answer = await run.result;
    deviations.dataset.elapsedMs = String(Math.round(answer.elapsedMs));
    if (current !== run || answer.type === 'cancelled') return answer;
    current = null;
    if (answer.type !== 'paths') {
      hide();
      report(`Your path could not be drawn: ${answer.message}`, 'error');
      return answer;
    }
    let checked;
    try {
      checked = validateAnimationPaths(answer, request);
      paths = {};
      pathsClosed = request.closed;
      for (const [scheme, p] of Object.entries(checked.paths)) {
        paths[scheme] = { ...p, frames: unpackFrames(p.frames) };
      }
      const direct = directRadio.value;
      directRadio.disabled = !paths[direct];
      if (app.scheme === direct && paths[direct]) directRadio.checked = true;
      draw();
    } catch (error) {
      hide();
      const message = error instanceof Error ? error.message : String(error);
      report(`Your path could not be drawn: ${message}`, 'error');
      return { type: 'error', message };
    }
    showDeviations(checked, request.levels);
    const { fn } = paths[chosenScheme()];
    const made = fn ? `, made by your ${fn} applied ${request.levels} times,` : '';
    report(`Your ${schemeLabel(chosenScheme())} path${made} is drawn in teal.`, 'ok');
    return answer;
  }

  /** Pauses playback at the frame where the drawn path is farthest from the page's. */
  function goToWorst() {
    if (!paths) return;
    const scheme = chosenScheme();
    const { frame, frames } = paths[scheme];
    const count = frames.positions.length;
    app.pause?.();
    app.setTime(pathsClosed ? frame / count : frame / Math.max(1, count - 1));
    report(
      `Paused at frame ${frame}, where your ${schemeLabel(scheme)} path is farthest from the page’s.`,
      'ok',
    );
  }

  for (const radio of radios) radio.addEventListener('change', draw);
  worstButton.addEventListener('click', goToWorst);
  hideButton.addEventListener('click', () => {
    hide();
    report('Your path is hidden.', 'ok');
  });

  // Keyframes or levels changed: the drawn path is stale, so compute it again (debounced).
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let pending;
  app.subscribe?.((_app, change) => {
    if (!shown || (change?.kind !== 'keyframes' && change?.kind !== 'settings')) return;
    clearTimeout(pending);
    pending = setTimeout(() => {
      if (shown) animate(getSource());
    }, 300);
  });

  return {
    animate,
    hide,
    get shown() {
      return shown;
    },
  };
}
