/**
 * Taking over the animation for a recording and giving it back unchanged: the playback time
 * and whether it was playing are saved first and restored afterwards, so that recording a
 * loop leaves the screen as it was. Uses the app's playback methods (play, pause, setTime,
 * time, playing, speed) of docs/ARCHITECTURE.md.
 */

/**
 * @typedef {import('../../app.js').PoseApp} PoseApp
 * @typedef {{ time: number, playing: boolean }} SavedPlayback
 */

/**
 * Returns what playback is now: `{ time, playing }`.
 * @param {PoseApp} app
 * @returns {SavedPlayback}
 */
export function savePlayback(app) {
  return { time: app.time, playing: Boolean(app.playing) };
}

/**
 * Puts playback back to a saved `{ time, playing }`.
 * @param {PoseApp} app
 * @param {SavedPlayback} saved
 */
export function restorePlayback(app, saved) {
  app.pause();
  app.setTime(saved.time);
  if (saved.playing) app.play();
}

/**
 * Returns the number of keyframe intervals one loop runs through.
 * @param {PoseApp} app
 * @returns {number}
 */
export function loopSegments(app) {
  const n = app.keyframes.length;
  return Math.max(1, app.closed ? n : n - 1);
}

/**
 * Returns the length of one loop at the app's speed (keyframe intervals a second), in s.
 * @param {PoseApp} app
 * @returns {number}
 */
export function loopSeconds(app) {
  const speed = app.speed > 0 ? app.speed : 1;
  return loopSegments(app) / speed;
}

/**
 * Resolves once the sketch has drawn a new frame (after two animation frames).
 * @returns {Promise<void>}
 */
export function nextDrawn() {
  return new Promise((resolve) =>
    requestAnimationFrame(() => requestAnimationFrame(() => resolve())),
  );
}

/**
 * Has the sketch draw the current state now: `app.p5.redraw()` runs draw() at once, so the
 * canvas can be read in the same task (p5's WEBGL canvas keeps its drawing buffer). Without
 * it, waits for the next frames. Resolves when the canvas shows the current time.
 * @param {PoseApp} app
 */
export async function drawNow(app) {
  const sketch = app.p5;
  if (sketch && 'redraw' in sketch && typeof sketch.redraw === 'function') {
    sketch.redraw();
    return;
  }
  await nextDrawn();
}
