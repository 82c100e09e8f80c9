// The toolbar "Save and share": "Copy link", export/import of keyframes and setups, export of
// the dense frames (also as a TUM or CSV trajectory and as glTF) and "Save PNG"; keyframes
// import from a JSON file or a trajectory. Bad input is reported in the status line and
// changes nothing. Restoring and saving the setup is session.js.
import { MAX_FILE_BYTES } from '../../state/limits.js';
import { parseImport, serializeKeyframes, serializeState } from '../../state/formats.js';
import { linkFor, MAX_LINK_LENGTH } from '../../state/links.js';
import { MESSAGES, messageOf, refuse } from '../../state/messages.js';
import { SAVING_OFF } from './session.js';
import { downloadName, framesToCsv, framesToJson } from './formats.js';
import { readSettings } from '../setup.js';
import { h } from '../dom.js';
import { withCommas } from '../numbers.js';
import { importChunk } from '../lazy.js';

/** @typedef {ReturnType<typeof createStatus>} Status the page's status line */

/** A status line with a polite region for news and an alert region for errors. */
export function createStatus() {
  const info = h('p', { class: 'status-info', role: 'status', 'aria-live': 'polite' });
  const error = h('p', { class: 'status-error', role: 'alert', 'aria-live': 'assertive' });
  const element = h('div', { class: 'status', id: 'page-status' }, info, error);
  return {
    element,
    /** @param {string} message */
    info(message) {
      error.textContent = '';
      info.textContent = message;
    },
    /** @param {string} message */
    error(message) {
      info.textContent = '';
      error.textContent = message;
    },
  };
}

/**
 * Offers `content` (text, or a Blob) as a download called `name`.
 * @param {string} name
 * @param {string | Blob} content
 * @param {string} [type] the MIME type of text
 */
export function download(name, content, type) {
  const blob = content instanceof Blob ? content : new Blob([content], { type });
  const url = URL.createObjectURL(blob);
  const link = h('a', { href: url, download: name, hidden: true });
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * Reads a chosen file as text, refusing files larger than `most` bytes (default: too large
 * to be a setup).
 * @param {File} file
 * @param {number} [most]
 * @returns {Promise<string>}
 */
async function readFileText(file, most = MAX_FILE_BYTES) {
  if (file.size > most) refuse(MESSAGES.fileTooLarge(file.name, file.size));
  return file.text();
}

/**
 * Applies a chosen file: JSON (by its name, or its first character) as applyImport does, any
 * other text as a TUM or CSV trajectory (trajectoryImport.js, loaded then). Resolves to what
 * to say; rejects as they do.
 * @param {import('../../app.js').PoseApp} app
 * @param {File} file
 * @returns {Promise<string>}
 */
async function importFile(app, file) {
  if (/\.json$/i.test(file.name)) return applyImport(app, await readFileText(file), file.name);
  const trajectories = await importChunk('the trajectory import', () => import('./trajectoryImport.js')); // prettier-ignore
  const text = await readFileText(file, trajectories.MAX_TRAJECTORY_FILE_BYTES);
  if (/^\s*[[{]/.test(text)) return applyImport(app, text, file.name);
  return trajectories.applyTrajectoryImport(app, text, file.name);
}

/**
 * Applies an imported JSON file: keyframes replace the keyframes, a state file the whole
 * setup. Returns what to say, or throws an InputError and changes nothing.
 * @param {import('../../app.js').PoseApp} app
 * @param {string} text
 * @param {string} fileName
 * @returns {string}
 */
export function applyImport(app, text, fileName) {
  const what = `The file “${fileName}”`;
  const parsed = parseImport(text, what);
  if (parsed.state) {
    app.loadSnapshot(parsed.state);
    return `Loaded the setup from “${fileName}”.`;
  }
  app.setKeyframes(parsed.keyframes);
  return `Loaded ${parsed.keyframes.length} keyframes from “${fileName}”.`;
}

/**
 * The link "Copy link" offers for `snapshot` on the page at `pageUrl`: `{ link }`, or
 * `{ tooLong }` (the sentence to show) when it is longer than MAX_LINK_LENGTH.
 * @param {import('../../state/snapshot.js').Snapshot} snapshot
 * @param {string} pageUrl
 * @returns {{ link: string, tooLong?: undefined } | { tooLong: string, link?: undefined }}
 */
export function linkToShare(snapshot, pageUrl) {
  const link = linkFor(snapshot, pageUrl);
  if (link.length <= MAX_LINK_LENGTH) return { link };
  return {
    tooLong:
      `This setup makes a link of ${withCommas(link.length)} characters, more than the ` +
      `${withCommas(MAX_LINK_LENGTH)} a link can safely carry (chats, mail and forms cut longer ` +
      'ones short). Use “Export setup” to share it as a file instead.',
  };
}

/**
 * The toolbar "Save and share": buttons, the link field, and `extras` (more buttons).
 * `savingOff` (storage blocked) makes its note say, once, that nothing is saved.
 * @param {import('../../app.js').PoseApp} app
 * @param {{ status: ReturnType<typeof createStatus>, location: Location, savingOff?: boolean,
 *   extras?: HTMLElement[] }} options
 */
export function createSharingToolbar(app, { status, location, savingOff = false, extras = [] }) {
  const linkField = h('input', {
    id: 'share-link',
    type: 'text',
    readonly: true,
    class: 'share-link',
    'aria-label': 'Link to this setup',
    placeholder: 'Press “Copy link” to make a link to this setup',
  });

  const copyLink = async () => {
    const { link, tooLong } = linkToShare(app.getSnapshot(), location.href);
    linkField.value = link ?? '';
    linkField.dataset.tooLong = String(Boolean(tooLong));
    if (tooLong) {
      status.error(tooLong);
      exportSetup.focus();
      return;
    }
    if (link === undefined) return;
    try {
      await navigator.clipboard.writeText(link);
      status.info(`Link copied (${link.length} characters). Anyone who opens it sees this setup.`);
    } catch {
      linkField.select();
      status.info('The link is in the field beside the button: copy it from there.');
    }
  };

  const fileInput = h('input', {
    id: 'import-file',
    type: 'file',
    accept: '.json,application/json,.txt,.tum,.csv,text/plain,text/csv',
    class: 'visually-hidden',
    tabindex: '-1',
    'aria-hidden': 'true',
  });
  // A trajectory too long to import as it is: the every-k-th-row import, behind a button.
  const offerButton = h('button', { type: 'button', id: 'import-offer', hidden: true });
  /** @type {{ stride: number, count: number, accept: () => string } | null} */
  let offer = null;
  const withdrawOffer = () => {
    offer = null;
    offerButton.hidden = true;
  };
  offerButton.addEventListener('click', () => {
    const accepted = offer;
    withdrawOffer();
    if (!accepted) return;
    try {
      status.info(accepted.accept());
    } catch (err) {
      status.error(`${messageOf(err)} Nothing was changed.`);
    }
  });

  fileInput.addEventListener('change', async () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (!file) return;
    withdrawOffer();
    try {
      status.info(await importFile(app, file));
    } catch (err) {
      if (err instanceof Error && err.name === 'ImportOffer') {
        const asked = /** @type {import('./trajectoryImport.js').ImportOffer} */ (err);
        offer = asked.offer;
        offerButton.textContent = `Import every ${asked.ordinal} row (${offer.count} keyframes)`;
        offerButton.hidden = false;
        status.error(asked.message);
        return;
      }
      const text = messageOf(err);
      const named = text.includes(`“${file.name}”`)
        ? text
        : `The file “${file.name}” was not loaded: ${text}`;
      status.error(`${named} Nothing was changed.`);
    }
  });

  const settings = () => readSettings(app);
  const button = (
    /** @type {string} */ label,
    /** @type {() => unknown} */ onclick,
    /** @type {Record<string, string>} */ extra = {},
  ) => h('button', { type: 'button', onclick, ...extra }, label);
  const exportSetup = button(
    'Export setup',
    () =>
      download(
        downloadName(settings(), 'setup', 'json'),
        serializeState(app.getSnapshot()),
        'application/json',
      ),
    { id: 'export-setup' },
  );

  // The trajectory writers are loaded with the first export or trajectory import.
  const exportTrajectory = async (/** @type {'tum' | 'csv'} */ format) => {
    const frames = app.frames;
    const s = settings();
    try {
      const { framesToTum, framesToTrajectoryCsv } = await importChunk('the trajectory export', () => import('./trajectoryImport.js')); // prettier-ignore
      if (format === 'tum') {
        download(downloadName(s, 'trajectory', 'txt'), framesToTum(frames, { ...s, speed: app.speed }), 'text/plain'); // prettier-ignore
      } else {
        download(downloadName(s, 'trajectory', 'csv'), framesToTrajectoryCsv(frames, { speed: app.speed }), 'text/csv'); // prettier-ignore
      }
    } catch (err) {
      status.error(`The trajectory file could not be made: ${messageOf(err)}`);
    }
  };

  // The glTF writer (@gltf-transform/core) is loaded on the first press only.
  const exportGlb = async () => {
    const frames = app.frames;
    const { keyframes, scheme, levels, closed } = settings();
    try {
      const { motionToGlb } = await importChunk('the glTF export', () => import('./gltf.js'));
      const glb = await motionToGlb(frames, { speed: app.speed, keyframes, closed, scheme });
      download(downloadName({ scheme, levels }, 'motion', 'glb'), new Blob([/** @type {Uint8Array<ArrayBuffer>} */ (glb)], { type: 'model/gltf-binary' })); // prettier-ignore
      status.info(`Saved the motion as glTF: ${frames.positions.length} frames at ${app.speed} keyframe intervals a second.`); // prettier-ignore
    } catch (err) {
      status.error(`The glTF file could not be made: ${messageOf(err)}`);
    }
  };

  const savePng = () => {
    const canvas = app.canvas;
    if (!canvas) {
      status.error('There is no sketch to capture yet.');
      return;
    }
    canvas.toBlob((/** @type {Blob | null} */ blob) => {
      if (!blob) status.error('The browser could not capture the sketch.');
      else {
        download(downloadName(settings(), 'sketch', 'png'), blob);
        status.info('Saved a PNG of the sketch.');
      }
    }, 'image/png');
  };

  return h(
    'section',
    { id: 'share', class: 'toolbar', 'aria-labelledby': 'share-title' },
    h('h2', { id: 'share-title', class: 'toolbar-title' }, 'Save and share'),
    h(
      'p',
      { class: 'toolbar-note', id: 'saving-note', dataset: { saving: savingOff ? 'off' : 'on' } },
      savingOff
        ? SAVING_OFF
        : 'Your setup is saved in this browser after every change and comes back on reload.',
    ),
    h(
      'div',
      { class: 'toolbar-row' },
      button('Copy link', copyLink, { id: 'copy-link' }),
      linkField,
    ),
    h(
      'div',
      { class: 'toolbar-row' },
      button(
        'Export keyframes',
        () => {
          download(
            downloadName(settings(), 'keyframes', 'json'),
            serializeKeyframes(app.keyframes),
            'application/json',
          );
        },
        { id: 'export-keyframes' },
      ),
      button('Import keyframes…', () => fileInput.click(), { id: 'import-keyframes' }),
      fileInput,
      exportSetup,
      button(
        'Export frames (CSV)',
        () =>
          download(downloadName(settings(), 'frames', 'csv'), framesToCsv(app.frames), 'text/csv'),
        { id: 'export-csv' },
      ),
      button(
        'Export frames (JSON)',
        () =>
          download(
            downloadName(settings(), 'frames', 'json'),
            framesToJson(app.frames, settings()),
            'application/json',
          ),
        { id: 'export-frames-json' },
      ),
      button('Export trajectory (TUM)', () => exportTrajectory('tum'), { id: 'export-tum' }),
      button('Export trajectory (CSV)', () => exportTrajectory('csv'), {
        id: 'export-trajectory-csv',
      }),
      button('Export motion (glTF .glb)', exportGlb, { id: 'export-glb' }),
      button('Save PNG', savePng, { id: 'save-png' }),
      ...extras,
    ),
    status.element,
    offerButton,
  );
}
