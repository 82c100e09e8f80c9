// What the page's live parts need to know about the user's setup, read through `app`.

/**
 * Returns { keyframes, scheme, levels, closed, compareScheme } of the app; compareScheme is
 * `app.compare` (null when compare mode is off).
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

/** Reads a CSS custom property of the document (theme colours for canvases). */
export function cssColor(name, fallback) {
  const value = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  return value || fallback;
}
