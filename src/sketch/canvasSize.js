// The canvas's size for its container and the screen: the full width of the container, and a
// height that suits the screen rather than a fixed number of pixels.

/** Smallest canvas width, CSS pixels (a 320 px phone less the page's margins). */
export const MIN_WIDTH = 200;
/** Smallest canvas height, CSS pixels. */
export const MIN_HEIGHT = 240;
/** Largest canvas height, CSS pixels (a 4K screen). */
export const MAX_HEIGHT = 1100;
/** Share of the window's height the canvas takes: the controls and a strip of page stay in view. */
export const HEIGHT_SHARE = 0.6;
/** Tallest canvas relative to its width (a portrait phone gets a canvas about as tall as wide). */
export const MAX_HEIGHT_PER_WIDTH = 1.1;

/**
 * The canvas's { width, height } in CSS pixels for a container `containerWidth` wide in a
 * window `windowHeight` high: 1200 × 540 on a 1280 × 900 desktop, 374 × 411 on a 390 × 844 phone.
 * @param {number} containerWidth
 * @param {number} windowHeight
 * @returns {{ width: number, height: number }}
 */
export function canvasSizeFor(containerWidth, windowHeight) {
  const width = Math.max(MIN_WIDTH, Math.floor(containerWidth));
  const byScreen = windowHeight * HEIGHT_SHARE;
  const height = Math.min(MAX_HEIGHT, byScreen, width * MAX_HEIGHT_PER_WIDTH);
  return { width, height: Math.round(Math.max(MIN_HEIGHT, height)) };
}
