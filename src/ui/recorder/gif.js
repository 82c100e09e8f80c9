/**
 * Recording the canvas as an animated GIF with gifenc: the loop is stepped frame by frame
 * (set the time, let the sketch draw, copy the canvas), so every frame is exact however slow
 * the drawing is, and the GIF plays at the page's speed.
 */
import { applyPalette, GIFEncoder, quantize } from 'gifenc';
import { drawNow, loopSeconds } from './playback.js';

/** Frames per second of the GIF. */
export const GIF_FPS = 20;
/** The most frames one GIF may have. */
export const GIF_MAX_FRAMES = 150;

/** Widths offered for the GIF in pixels (the canvas is never scaled up). */
export const GIF_WIDTHS = Object.freeze([320, 480, 640, 800]);
/** The width offered first. */
export const GIF_WIDTH = 480;

/**
 * Returns how many frames and what delay (ms) a loop of `seconds` gets.
 * @param {number} seconds
 * @returns {{ frames: number, delayMs: number }}
 */
export function gifTiming(seconds) {
  const frames = Math.max(2, Math.min(GIF_MAX_FRAMES, Math.round(seconds * GIF_FPS)));
  return { frames, delayMs: Math.max(20, Math.round((seconds * 1000) / frames)) };
}

/**
 * Steps `app` through one loop and resolves to the GIF as a Blob, `width` pixels wide.
 * `onProgress(fraction)` is called after each frame; `signal.aborted` stops early. The caller saves and restores
 * playback.
 * @param {import('../../app.js').PoseApp} app
 * @param {{ onProgress?: (fraction: number) => void, signal?: AbortSignal, width?: number }}
 *   [options]
 * @returns {Promise<Blob>}
 */
export async function recordGif(
  app,
  { onProgress = () => {}, signal, width: wanted = GIF_WIDTH } = {},
) {
  const source = app.canvas;
  if (!source) throw new Error('there is no sketch to record');
  const scale = Math.min(1, wanted / source.width);
  const width = Math.max(1, Math.round(source.width * scale));
  const height = Math.max(1, Math.round(source.height * scale));
  const copy = document.createElement('canvas');
  copy.width = width;
  copy.height = height;
  const context = copy.getContext('2d', { willReadFrequently: true });
  if (!context) throw new Error('this browser gives no 2D canvas to copy the frames into');
  const { frames, delayMs } = gifTiming(loopSeconds(app));
  const gif = GIFEncoder();
  app.pause();
  for (let i = 0; i < frames; i++) {
    if (signal?.aborted) break;
    // Closed paths wrap, so t = 1 is t = 0 again; open ones end on their last frame.
    const t = app.closed ? i / frames : i / (frames - 1);
    app.setTime(t);
    await drawNow(app);
    context.fillStyle = '#ffffff';
    context.fillRect(0, 0, width, height);
    context.drawImage(source, 0, 0, width, height);
    const { data } = context.getImageData(0, 0, width, height);
    const palette = quantize(data, 256, { format: 'rgb444' });
    gif.writeFrame(applyPalette(data, palette, 'rgb444'), width, height, {
      palette,
      delay: delayMs,
      repeat: 0,
    });
    onProgress((i + 1) / frames);
    // Let the page breathe between frames: input, the progress bar, the stop button.
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  gif.finish();
  return new Blob([gif.bytes()], { type: 'image/gif' });
}
