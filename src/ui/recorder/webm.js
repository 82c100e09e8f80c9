/**
 * Recording the canvas as a WebM video with the browser's own MediaRecorder on
 * canvas.captureStream(): the loop plays in real time, at the speed chosen on the page, so
 * the video shows what the screen shows.
 */
import { loopSeconds, nextDrawn } from './playback.js';

/** Frames per second asked of the canvas stream. */
export const WEBM_FPS = 30;

/**
 * Returns the first WebM type this browser's MediaRecorder can write, or null.
 * @returns {string | null}
 */
export function webmType() {
  if (typeof MediaRecorder === 'undefined') return null;
  return (
    ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((type) =>
      MediaRecorder.isTypeSupported(type),
    ) ?? null
  );
}

/**
 * Plays one loop of `app` from time 0 while recording `app.canvas`, and resolves to the
 * WebM Blob. `onProgress(fraction)` follows the loop; `signal.aborted` stops early. The caller
 * saves and restores playback.
 * @param {import('../../app.js').PoseApp} app
 * @param {{ onProgress?: (fraction: number) => void, signal?: AbortSignal }} [options]
 * @returns {Promise<Blob>}
 */
export async function recordWebm(app, { onProgress = () => {}, signal } = {}) {
  const type = webmType();
  if (!type) throw new Error('this browser cannot record video (no MediaRecorder for WebM)');
  if (!app.canvas) throw new Error('there is no sketch to record');
  const stream = app.canvas.captureStream(WEBM_FPS);
  const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: 5_000_000 });
  /** @type {Blob[]} */
  const chunks = [];
  recorder.addEventListener('dataavailable', (event) => {
    if (event.data.size > 0) chunks.push(event.data);
  });
  const stopped = new Promise((resolve, reject) => {
    recorder.addEventListener('stop', resolve, { once: true });
    recorder.addEventListener('error', (event) => reject(event.error ?? new Error('recording failed')), { once: true }); // prettier-ignore
  });
  app.pause();
  app.setTime(0);
  await nextDrawn();
  recorder.start(250);
  app.play();
  // The sketch's clock takes at most 0.25 s a frame, so a slow machine plays the loop more
  // slowly than loopSeconds: wait for the loop to end, unless playback stalls for 5 s.
  const limitMs = Math.max(60_000, 10_000 * loopSeconds(app));
  const started = performance.now();
  let last = 0;
  let lastMoved = started;
  // Done when the loop wraps around (time falls back) or an open path stops at its end.
  for (;;) {
    await nextDrawn();
    const time = app.time;
    const now = performance.now();
    if (signal?.aborted || time < last - 0.5 || !app.playing || time >= 1) break;
    if (now - started > limitMs || now - lastMoved > 5000) break;
    if (time !== last) lastMoved = now;
    last = time;
    onProgress(time);
  }
  app.pause();
  recorder.stop();
  await stopped;
  for (const track of stream.getTracks()) track.stop();
  onProgress(1);
  return new Blob(chunks, { type: 'video/webm' });
}
