// Yielding the main thread between pieces of work (the sketch's start, the start-up, the
// write-up's sections).

/**
 * Resolves in a new task, so that the browser can paint and handle input in between.
 * @returns {Promise<void>}
 */
export const nextTask = () =>
  // @ts-ignore: scheduler.yield is not in TypeScript's DOM types yet
  globalThis.scheduler?.yield ? globalThis.scheduler.yield() : new Promise((r) => setTimeout(r, 0)); // prettier-ignore

/**
 * Resolves in a new task after the browser's next frame (its style, layout and paint), or
 * after 100 ms when the page draws no frames (a tab in the background): what goes into the
 * page before it is laid out in a frame of its own.
 * @returns {Promise<void>}
 */
export const afterNextFrame = () =>
  /** @type {Promise<void>} */ (
    new Promise((resolve) => {
      const timer = setTimeout(resolve, 100);
      requestAnimationFrame(() => {
        clearTimeout(timer);
        setTimeout(resolve, 0);
      });
    })
  );
