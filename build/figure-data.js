// The write-up's figure data computed at build time: 'virtual:figure-data' is the value that
// `data()` gives (src/ui/page/facts/figureData.js: every table and experiment of the figures
// that depends on nothing the reader does), computed in Node with the page's own src/math
// when the page is built or the dev server starts, and written into the module as literals,
// so the page ships the numbers and none of the code that computes them.

const ID = 'virtual:figure-data';
const RESOLVED = `\0${ID}`;

/**
 * A JavaScript literal of `value`: numbers (NaN, ±Infinity and −0 too, which JSON loses: the
 * textbook errors are NaN where it divides 0 by 0), strings, booleans, null, arrays and plain
 * objects. Anything else is refused, naming where it is.
 * @param {unknown} value
 * @param {string} [where] the path to `value`, for the error
 * @returns {string}
 */
export function literal(value, where = 'data') {
  if (typeof value === 'number') {
    if (Number.isNaN(value)) return 'NaN';
    if (Object.is(value, -0)) return '-0';
    // String() of a finite number reads back as the same number; of ±Infinity, as itself.
    return String(value);
  }
  if (typeof value === 'string' || typeof value === 'boolean' || value === null)
    return JSON.stringify(value);
  if (Array.isArray(value)) return `[${value.map((v, k) => literal(v, `${where}[${k}]`)).join(',')}]`; // prettier-ignore
  if (typeof value === 'object' && Object.getPrototypeOf(value) === Object.prototype) {
    const entries = Object.entries(/** @type {Record<string, unknown>} */ (value));
    return `{${entries.map(([k, v]) => `${JSON.stringify(k)}:${literal(v, `${where}.${k}`)}`).join(',')}}`; // prettier-ignore
  }
  const kind = value === undefined ? 'undefined' : (value?.constructor?.name ?? typeof value);
  throw new Error(`figure data: ${where} is ${kind}, not a number, string, list or plain object`);
}

/** The module's code for `data`. @param {unknown} data */
export const moduleCode = (data) => `export default ${literal(data)};\n`;

/**
 * Vite plugin serving 'virtual:figure-data', computed once per build (or dev server).
 * @param {{ data: () => unknown | Promise<unknown> }} options
 */
export function figureData({ data }) {
  /** @type {Promise<string> | null} */
  let code = null;
  return {
    name: 'figure-data',
    /** @param {string} source */
    resolveId(source) {
      return source === ID ? RESOLVED : null;
    },
    /** @param {string} id */
    load(id) {
      if (id !== RESOLVED) return null;
      code ??= Promise.resolve(data()).then(moduleCode);
      return code;
    },
  };
}
