// p5 2.4's friendly-error module runs, when it is first evaluated, code the page does not
// want: it writes and reads `localStorage` (a probe, then a cached translation, unguarded:
// if `Storage.prototype.getItem` throws the page never starts) and then fetches a translation
// file, first from the page's folder, then from a public CDN. The page works offline, sends no
// request off its origin, keeps nothing of p5's in the student's storage, and does not load the
// friendly-error system at all (src/sketch/p5.js), so this plugin replaces that whole block
// with a resolved promise. It fails the build loudly if a p5 upgrade moves the code it patches.
// The dev server adds a query (?v=…) to the module id.
const TARGET = /node_modules[\\/]p5[\\/]dist[\\/]fes-[^\\/?]+\.js(\?.*)?$/;
const START = 'const localStorageAvailable = storageAvailable("localStorage");';
const PROMISE = 'let translationPromise = new Promise(async (resolve) => {';

/** Returns `code` with p5's storage probe and translation fetch replaced by `Promise.resolve()`. */
export function removeTranslationFetch(code) {
  const start = code.indexOf(START);
  const promise = start < 0 ? -1 : code.indexOf(PROMISE, start);
  const end = promise < 0 ? -1 : code.indexOf('\n});\n', promise);
  // Only the two constants may stand between the probe and the promise.
  const between = promise < 0 ? '' : code.slice(start + START.length, promise).trim();
  if (end < 0 || !/^const localTranslation = [^\n]*;$/.test(between)) {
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
