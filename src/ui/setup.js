// The user's setup as the page's live parts need it, read through `app`.

/** @typedef {ReturnType<typeof readSettings>} Settings what readSettings gives */

/**
 * Returns { keyframes, scheme, levels, closed, compareScheme } of the app; compareScheme is
 * `app.compare` (null when compare mode is off).
 * @param {import('../app.js').PoseApp} app
 */
export function readSettings(app) {
  return {
    keyframes: app.keyframes,
    scheme: app.scheme,
    levels: app.levels,
    closed: Boolean(app.closed),
    compareScheme: app.compare ?? null,
  };
}
