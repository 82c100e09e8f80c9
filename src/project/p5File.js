// p5.min.js as the project ships it: p5 2.4 fetches, as soon as it is loaded, a translation
// file for its friendly errors, first `./<language>.json` beside the page (from file:// the
// browser refuses it and logs an error) and then from cdn.jsdelivr.net, a request off the
// student's site. `p5.disableFriendlyErrors` cannot stop it: it is read later, when an error
// is reported. The shipped copy has that one promise replaced by a resolved one, as the page's
// own build does to p5's modules (build/p5-offline.js), and says so in a notice at its top.
// Everything else is p5's file byte for byte.

/** The notice put at the top of the shipped p5.min.js (the LGPL asks for one on a change). */
export const P5_NOTICE =
  '/*! Changed by pose-interpolation: the translation fetch p5 runs at load (its friendly ' +
  'errors) is replaced by a resolved promise, so that the file makes no request. */\n';

/** p5's load-time translation promise, minified: `new Promise(async t=>{…fetch(`./${…}.json`)…finally{t()}})`. */
const TRANSLATION_PROMISE = /new Promise\(async (\w+)=>\{if\(\w+\)[^]*?finally\{\1\(\)\}\}\)/g;

/**
 * `p5.min.js` (its text) without its load-time translation fetch, with the notice on top.
 * Throws when the code it replaces is not found once, as after a p5 upgrade that moved it.
 * @param {string} source
 * @returns {string}
 */
export function p5WithoutTranslationFetch(source) {
  const found = [...source.matchAll(TRANSLATION_PROMISE)].filter(
    (m) => m[0].includes('fetch(`./${') && m[0].includes('cdn.jsdelivr.net'),
  );
  if (found.length !== 1) {
    throw new Error(`p5.min.js: the translation fetch was found ${found.length} times, not once; check the p5 version`); // prettier-ignore
  }
  const [match] = found;
  const start = /** @type {number} */ (match.index);
  return `${P5_NOTICE}${source.slice(0, start)}Promise.resolve()${source.slice(start + match[0].length)}`;
}
