// uPlot 1.6 makes an Intl.NumberFormat and an Intl.DateTimeFormat when its module is
// evaluated. The first of them in a page sets up the browser's locale data: 84–96 ms of one
// task at 4× CPU here (bench/longTasks.js), a long task on a phone. The page's plots format
// their own ticks and legend values (src/ui/numbers.js) and have no time axis, so this plugin
// makes both lazy: made at their first use, which the page never reaches. It fails the build
// loudly if a uPlot upgrade moves the code it patches.
const TARGET = /node_modules[\\/]uplot[\\/]dist[\\/]uPlot\.esm\.js(\?.*)?$/;

/** [what uPlot has, what it becomes]: each must occur exactly once. */
const PATCHES = [
  [
    "const numFormatter = new Intl.NumberFormat(domEnv ? nav.language : 'en-US');\nconst fmtNum = val => numFormatter.format(val);",
    "let numFormatter = null;\nconst fmtNum = val => (numFormatter ??= new Intl.NumberFormat(domEnv ? nav.language : 'en-US')).format(val);",
  ],
  [
    'const localTz = new Intl.DateTimeFormat().resolvedOptions().timeZone;',
    'let localTzName = null;\nconst localTz = () => (localTzName ??= new Intl.DateTimeFormat().resolvedOptions().timeZone);',
  ],
  ['else if (tz == localTz)', 'else if (tz == localTz())'],
];

/** Returns uPlot's `code` with its two load-time Intl formatters made at first use. */
export function lazyIntl(code) {
  let out = code;
  for (const [from, to] of PATCHES) {
    const at = out.indexOf(from);
    if (at < 0 || out.indexOf(from, at + 1) >= 0) {
      throw new Error(
        `uplot-lazy-intl: "${from.split('\n')[0]}" is not in uPlot once; check the uPlot version`,
      );
    }
    out = out.slice(0, at) + to + out.slice(at + from.length);
  }
  if (/\blocalTz\b(?!\s*\()/.test(out.replace(/const localTz = /, ''))) {
    throw new Error(
      'uplot-lazy-intl: uPlot uses localTz where this patch does not call it; check the uPlot version',
    );
  }
  return out;
}

/** Vite plugin applying lazyIntl to uPlot's ES module (the dev server adds ?v=… to its id). */
export function uplotLazyIntl() {
  return {
    name: 'uplot-lazy-intl',
    enforce: /** @type {const} */ ('pre'),
    /** @param {string} code @param {string} id */
    transform(code, id) {
      if (!TARGET.test(id)) return null;
      return { code: lazyIntl(code), map: null };
    },
  };
}
