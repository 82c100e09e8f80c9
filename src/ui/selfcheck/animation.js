/**
 * "Animate with my functions": the student's code computes the linear and 4-point paths of
 * the current keyframes in the worker; the chosen one is drawn over the sketch as an overlay
 * in its own colour, and the largest deviation of each from the page's path is shown. Any
 * failure removes the overlay and leaves the reference path running.
 */
import { runInWorker } from '../../selfcheck/client.js';
import { unpackFrames } from '../../selfcheck/frames.js';
import { STUDENT_SCHEMES } from '../../selfcheck/studentPath.js';
import { h } from '../dom.js';
import { formatError, schemeLabel } from './format.js';

/** The overlay id of the student's path. */
export const OVERLAY_ID = 'self-check';

/** The colour of the student's path and object. */
export const OVERLAY_COLOR = '#1098ad';

/** Returns the request that asks the worker for the student's paths of the app's keyframes. */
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
 */
export function createAnimation(app, container, { report, getSource }) {
  let paths = null;
  let current = null;
  let shown = false;
  const radios = Object.keys(STUDENT_SCHEMES).map((scheme) =>
    h('input', {
      type: 'radio',
      name: 'self-check-scheme',
      value: scheme,
      id: `self-check-scheme-${scheme}`,
    }),
  );
  const initial = app.scheme in STUDENT_SCHEMES ? app.scheme : 'four-point';
  radios.forEach((radio) => (radio.checked = radio.value === initial));
  const fieldset = h('fieldset', { class: 'self-check-scheme' }, [
    h('legend', { text: 'Which of my paths to draw' }),
    // Names of their own ("My linear path"), apart from the sketch's scheme radios.
    ...radios.map((radio) =>
      h('label', { for: radio.id }, [radio, ` My ${schemeLabel(radio.value).toLowerCase()} path`]),
    ),
  ]);
  const deviations = h('p', { class: 'self-check-deviation', 'aria-live': 'polite' });
  const hideButton = h('button', { type: 'button', text: 'Hide my path', disabled: true });
  container.append(fieldset, deviations, hideButton);

  function chosenScheme() {
    return radios.find((radio) => radio.checked)?.value ?? 'four-point';
  }

  function draw() {
    if (!paths) return;
    const scheme = chosenScheme();
    app.setOverlay(OVERLAY_ID, paths[scheme].frames, {
      color: OVERLAY_COLOR,
      label: `Your functions (${schemeLabel(scheme)})`,
      closed: paths.closed,
    });
    shown = true;
    hideButton.disabled = false;
  }

  function hide() {
    current?.cancel();
    paths = null;
    shown = false;
    hideButton.disabled = true;
    deviations.textContent = '';
    app.setOverlay(OVERLAY_ID, null);
  }

  function showDeviations(answer) {
    deviations.textContent =
      'Largest deviation from the page’s path: ' +
      Object.entries(answer.paths)
        .map(
          ([scheme, p]) => `${schemeLabel(scheme)} ${formatError(p.deviation)} (frame ${p.frame})`,
        )
        .join(', ') +
      '.';
    for (const [scheme, p] of Object.entries(answer.paths)) {
      deviations.dataset[scheme === 'linear' ? 'linear' : 'fourPoint'] = String(p.deviation);
    }
  }

  async function animate(source) {
    current?.cancel();
    // Beside the page's path of the same scheme when the page shows linear or 4-point.
    if (app.scheme in STUDENT_SCHEMES) {
      radios.forEach((radio) => (radio.checked = radio.value === app.scheme));
    }
    const request = animationRequest(app, source);
    const run = runInWorker(request);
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
    try {
      paths = { closed: request.closed };
      for (const [scheme, p] of Object.entries(answer.paths)) {
        paths[scheme] = { ...p, frames: unpackFrames(p.frames) };
      }
      draw();
    } catch (error) {
      hide();
      report(`Your path could not be drawn: ${error.message}`, 'error');
      return { type: 'error', message: error.message };
    }
    showDeviations(answer);
    report(`Your ${schemeLabel(chosenScheme())} path is drawn in teal.`, 'ok');
    return answer;
  }

  for (const radio of radios) radio.addEventListener('change', draw);
  hideButton.addEventListener('click', () => {
    hide();
    report('Your path is hidden.', 'ok');
  });

  // Keyframes or levels changed: the drawn path is stale, so compute it again (debounced).
  let pending = 0;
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
