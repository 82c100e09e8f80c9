// Side-by-side images of the sketch with the assignment's two schemes (linear and 4-point), captured from the
// canvas for a report (the assignment's extra credit 3). The user's scheme is restored.
import { ASSIGNMENT_SCHEMES, schemeLabel } from '../../../math/schemes.js';
import { h, replace } from '../../dom.js';
import { messageOf } from '../../../state/messages.js';

const nextFrame = () =>
  /** @type {Promise<void>} */ (new Promise((resolve) => requestAnimationFrame(() => resolve())));

/** Resolves to a PNG Blob of the canvas. @param {HTMLCanvasElement} canvas */
const capture = (canvas) =>
  new Promise((resolve, reject) =>
    canvas.toBlob(
      (/** @type {Blob | null} */ b) => (b ? resolve(b) : reject(new Error('capture failed'))),
      'image/png',
    ),
  );

/**
 * The panel. Returns { element, captureBoth() }.
 * @param {import('../../../app.js').PoseApp} app the store
 * @param {import('../../sharing/sharing.js').Status} status the page's status line
 */
export function createSideBySide(app, status) {
  const gallery = h('div', { class: 'side-by-side', id: 'side-by-side' });
  /** @type {string[]} */
  const urls = [];
  const captureBoth = async () => {
    if (!app.canvas) {
      status.error('There is no sketch to capture yet.');
      return;
    }
    const before = app.scheme;
    const shots = [];
    try {
      for (const scheme of ASSIGNMENT_SCHEMES) {
        const label = schemeLabel(scheme);
        app.setScheme(scheme);
        await nextFrame();
        await nextFrame();
        shots.push({ label, blob: await capture(app.canvas) });
      }
    } catch (err) {
      status.error(`The sketch could not be captured. ${messageOf(err)}`);
    } finally {
      app.setScheme(before);
    }
    urls.splice(0).forEach((u) => URL.revokeObjectURL(u));
    replace(
      gallery,
      shots.map(({ label, blob }) => {
        const url = URL.createObjectURL(blob);
        urls.push(url);
        return h(
          'figure',
          {},
          h('img', {
            src: url,
            alt: `The sketch with the ${label} scheme at ${app.levels} levels: keyframes, path and ghost frames.`,
          }),
          h('figcaption', {}, `${label}, ${app.levels} levels`),
        );
      }),
    );
    if (shots.length === 2) status.info('Captured the linear and the 4-point path side by side.');
  };
  const element = h(
    'div',
    {},
    h(
      'button',
      { type: 'button', id: 'capture-side-by-side', onclick: captureBoth },
      'Capture linear and 4-point side by side',
    ),
    gallery,
  );
  return { element, captureBoth };
}

/** @type {import('../slots.js').MakeFigure} */
export const sideBySideFigure = ({ app, status }) => ({
  element: createSideBySide(app, status).element,
});
