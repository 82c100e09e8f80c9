/**
 * The "Record" panel: one loop of the current setup as a WebM video (MediaRecorder) or an
 * animated GIF (gifenc), with a progress bar, a preview and a download link, for the class
 * web page the assignment asks for. Playback is given back exactly as it was. Call
 * `initRecorder(app)` once from src/main.js; it fills `<section id="record">`.
 */
import '../../styles/recorder.css';
import { h, sectionById } from '../dom.js';
import { GIF_WIDTH, GIF_WIDTHS, recordGif } from './gif.js';
import { restorePlayback, savePlayback } from './playback.js';
import { recordWebm, webmType } from './webm.js';

/**
 * Returns a byte count as "1.2 MB" or "830 kB".
 * @param {number} bytes
 * @returns {string}
 */
export function formatBytes(bytes) {
  if (bytes >= 1e6) return `${(bytes / 1e6).toFixed(1)} MB`;
  return `${Math.max(1, Math.round(bytes / 1e3))} kB`;
}

/**
 * Builds the record panel for `app` (canvas, keyframes, closed, speed, scheme, time, playing,
 * play, pause, setTime) and returns `{ record(kind), section }` with kind 'webm' or 'gif';
 * `record` resolves to the Blob, or null when it failed or was stopped.
 * @param {import('../../app.js').PoseApp} app
 * @returns {{ section: HTMLElement, record: (kind: 'webm' | 'gif') => Promise<Blob | null> }}
 */
export function initRecorder(app) {
  const section = sectionById('record', 'Record the animation');
  section.classList.add('record');
  section.setAttribute('aria-labelledby', 'record-title');
  section.removeAttribute('aria-label');

  const webmButton = h('button', { type: 'button', text: 'Record WebM video' });
  const gifButton = h('button', { type: 'button', text: 'Record animated GIF' });
  const stopButton = h('button', { type: 'button', text: 'Stop recording', disabled: true });
  const gifWidth = h(
    'select',
    { id: 'record-gif-width' },
    GIF_WIDTHS.map((w) => h('option', { value: w, selected: w === GIF_WIDTH, text: `${w} px` })),
  );
  const progress = h('progress', { id: 'record-progress', max: 1, value: 0, 'aria-label': 'Recording progress' }); // prettier-ignore
  const status = h('p', { class: 'record-status', role: 'status', 'aria-live': 'polite' });
  const output = h('div', { class: 'record-output' });
  if (!webmType()) webmButton.disabled = true;

  section.append(
    h('h2', { id: 'record-title', text: 'Record the animation' }),
    h('p', {
      text:
        'Capture one loop of the current keyframes and scheme, for your project’s web page. ' +
        'The video plays the loop in real time at the chosen speed; the GIF steps through it ' +
        'frame by frame. Playback is put back where it was afterwards.',
    }),
    h('div', { class: 'record-actions' }, [
      webmButton,
      gifButton,
      h('label', { for: gifWidth.id, text: 'GIF width' }),
      gifWidth,
      stopButton,
    ]),
    h('p', {}, [progress]),
    status,
    output,
  );

  /** @type {AbortController | null} */
  let controller = null;
  /** @type {string[]} */
  const urls = [];

  /** @param {string} text @param {string} [kind] */
  function report(text, kind = 'ok') {
    status.textContent = text;
    status.dataset.kind = kind;
  }

  /** @param {'webm' | 'gif'} kind @param {Blob} blob */
  function show(kind, blob) {
    for (const url of urls.splice(0)) URL.revokeObjectURL(url);
    const url = URL.createObjectURL(blob);
    urls.push(url);
    const name = `pose-interpolation-${app.scheme ?? 'path'}.${kind}`;
    const preview =
      kind === 'webm'
        ? h('video', { src: url, controls: true, muted: true, loop: true, playsinline: true, 'aria-label': 'The recorded video' }) // prettier-ignore
        : h('img', { src: url, alt: `Animated GIF of one loop of the ${app.scheme ?? ''} path` });
    output.replaceChildren(
      h('figure', {}, [
        preview,
        h('figcaption', {}, [
          h('a', {
            href: url,
            download: name,
            text: `Download ${name} (${formatBytes(blob.size)})`,
          }),
        ]),
      ]),
    );
  }

  /** @param {'webm' | 'gif'} kind */
  async function record(kind) {
    if (controller) return null;
    const { signal } = (controller = new AbortController());
    const saved = savePlayback(app);
    webmButton.disabled = gifButton.disabled = gifWidth.disabled = true;
    stopButton.disabled = false;
    section.setAttribute('aria-busy', 'true');
    progress.value = 0;
    const label = kind === 'webm' ? 'video' : 'GIF';
    report(`Recording the ${label}…`, 'busy');
    /** @param {number} fraction */
    const onProgress = (fraction) => {
      progress.value = fraction;
      report(`Recording the ${label}: ${Math.round(fraction * 100)} %`, 'busy');
    };
    let blob;
    try {
      blob =
        kind === 'webm'
          ? await recordWebm(app, { onProgress, signal })
          : await recordGif(app, { onProgress, signal, width: Number(gifWidth.value) });
      show(kind, blob);
      report(
        signal.aborted
          ? `Stopped: the ${label} holds the part recorded so far.`
          : `The ${label} is ready (${formatBytes(blob.size)}).`,
        'ok',
      );
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      report(`The ${label} could not be recorded: ${message}`, 'error');
      blob = null;
    } finally {
      restorePlayback(app, saved);
      controller = null;
      webmButton.disabled = !webmType();
      gifButton.disabled = gifWidth.disabled = false;
      stopButton.disabled = true;
      section.removeAttribute('aria-busy');
    }
    return blob;
  }

  webmButton.addEventListener('click', () => record('webm'));
  gifButton.addEventListener('click', () => record('gif'));
  stopButton.addEventListener('click', () => controller?.abort());

  return { section, record };
}
