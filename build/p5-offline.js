// p5 2.4 starts, when its rendering module is first evaluated, a fetch of a translation file
// for its friendly-error messages: first from the page's folder, then from a public CDN.
// The page works offline and sends no request off its origin, and it does not load the
// friendly-error system at all (src/sketch/p5.js), so this plugin replaces that fetch with a
// resolved promise. It fails the build loudly if a p5 upgrade moves the code it patches.
// The dev server adds a query (?v=…) to the module id.
const TARGET = /node_modules[\\/]p5[\\/]dist[\\/]fes-[^\\/?]+\.js(\?.*)?$/;
const START = 'let translationPromise = new Promise(async (resolve) => {';

/** Returns `code` with p5's translation fetch replaced by `Promise.resolve()`. */
export function removeTranslationFetch(code) {
  const start = code.indexOf(START);
  const end = start < 0 ? -1 : code.indexOf('\n});\n', start);
  if (start < 0 || end < 0) {
    throw new Error('p5-offline: the translation fetch of p5 was not found; check the p5 version');
  }
  return `${code.slice(0, start)}let translationPromise = Promise.resolve();${code.slice(end + 4)}`;
}

/** Vite plugin applying removeTranslationFetch to p5's fes module. */
export function p5Offline() {
  return {
    name: 'p5-offline',
    enforce: 'pre',
    transform(code, id) {
      if (!TARGET.test(id)) return null;
      return { code: removeTranslationFetch(code), map: null };
    },
  };
}
