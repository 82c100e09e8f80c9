// The palette's CSS custom properties as a stylesheet made at build time: main.js imports
// 'virtual:palette.css', and this plugin answers it with paletteCss() of src/styles/palette.js,
// so the colours are written once and the page's CSS reads them as var(--…). The palette is
// read anew at each load, so the dev server follows an edit of it.
import { pathToFileURL } from 'node:url';

const ID = 'virtual:palette.css';
/** Vite's mark for a module that is no file ('\0'), kept with the .css ending Vite's CSS plugin wants. */
const RESOLVED = `\0${ID}`;
const PALETTE = new URL('../src/styles/palette.js', import.meta.url);

/** Vite plugin serving 'virtual:palette.css'. */
export function paletteCss() {
  return {
    name: 'palette-css',
    /** @param {string} source */
    resolveId(source) {
      return source === ID ? RESOLVED : null;
    },
    /** @param {string} id */
    async load(id) {
      if (id !== RESOLVED) return null;
      const file = PALETTE.pathname;
      this.addWatchFile(file);
      const { paletteCss: css } = await import(`${pathToFileURL(file).href}?t=${Date.now()}`);
      return css();
    },
  };
}
