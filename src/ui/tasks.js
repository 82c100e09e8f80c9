/** Yielding the main thread between pieces of work (the start-up, the write-up's sections). */

/**
 * Resolves in a new task, so that the browser can paint and handle input in between.
 * @returns {Promise<void>}
 */
export const nextTask = () =>
  // @ts-ignore: scheduler.yield is not in TypeScript's DOM types yet
  globalThis.scheduler?.yield ? globalThis.scheduler.yield() : new Promise((r) => setTimeout(r, 0)); // prettier-ignore
