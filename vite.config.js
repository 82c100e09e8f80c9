import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { p5Offline } from './build/p5-offline.js';
import { firstScreen } from './build/first-screen.js';
import { paletteCss } from './build/palette-css.js';
import { texPrerender } from './build/tex-prerender.js';
import { writeup } from './build/writeup.js';
import { figureData } from './build/figure-data.js';
import { uplotLazyIntl } from './build/uplot-lazy-intl.js';
import { startChunk } from './build/start-chunk.js';

/** The modules of the first screen's stylesheets (src/boot.js). */
const FIRST_SCREEN_CSS = /virtual:palette\.css$|src[\\/]styles[\\/](page|app|lazy|devices)\.css$/;

/** src/main.js's own modules as one chunk (build/start-chunk.js). */
const start = startChunk({
  entry: fileURLToPath(new URL('./src/main.js', import.meta.url)),
  root: fileURLToPath(new URL('./src/', import.meta.url)),
});

export default defineConfig({
  // A relative base lets the built page run from any sub-folder of a class web site.
  base: './',
  plugins: [
    start.plugin,
    p5Offline(),
    // uPlot's load-time Intl formatters made at first use, which the plots never reach.
    uplotLazyIntl(),
    // The colours of src/styles/palette.js as CSS custom properties ('virtual:palette.css').
    paletteCss(),
    // The first screen's words (the pointer hint, the legend) written into index.html, so that
    // they are painted before the page's JavaScript arrives.
    firstScreen(),
    // The live figures' own formulas typeset here ('virtual:prerendered-tex'), so the page
    // loads no KaTeX JavaScript for them.
    texPrerender(),
    // The write-up's Markdown (writeup/*.md), typeset here with the numbers it quotes computed
    // by the page's own src/math in Node (src/ui/page/quotes.js).
    writeup({
      dir: 'writeup',
      data: async () => {
        // The figure registry is read by Node as it is (not bundled with this file): its
        // figures' modules, which it only names, are the page's.
        const slots = new URL('./src/ui/page/slots.js', import.meta.url).href;
        const [{ quotes }, { SLOT_NAMES }] = await Promise.all([
          import('./src/ui/page/quotes.js'),
          import(/* @vite-ignore */ slots),
        ]);
        return { quotes: quotes(), slots: SLOT_NAMES };
      },
    }),
    // The figures' fixed tables and seeded experiments, computed here by the same src/math
    // ('virtual:figure-data'), so the reader's browser runs none of them.
    figureData({
      data: async () => (await import('./src/ui/page/facts/figureData.js')).figureData(),
    }),
    // A service worker that precaches the built page, so that after one visit the page, the
    // self-check (its workers and QuickJS's WebAssembly) and the recorder work with the
    // network off, on a course site that sends no cache headers. A new build is offered, never
    // forced: src/ui/offline/ registers the worker and shows the offer.
    VitePWA({
      // Workbox's production build, also when the browser tests build with NODE_ENV=test (its
      // development build logs every request).
      mode: 'production',
      injectRegister: false,
      registerType: 'prompt',
      manifest: false,
      workbox: {
        // KaTeX's fonts come in three formats; browsers that run the page read the woff2 ones.
        globPatterns: ['**/*.{html,js,css,svg,wasm,woff2}'],
        // The sketch's chunk (p5) is about 0.8 MB; the default limit is 2 MiB.
        maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
        // A link (index.html?state=…, or the folder itself) is the same page.
        navigateFallback: 'index.html',
        cleanupOutdatedCaches: true,
        clientsClaim: true,
        inlineWorkboxRuntime: true,
      },
    }),
  ],
  // The dev server would pre-bundle p5 without plugins, so p5 is served module by module
  // through them; its CommonJS dependencies still need pre-bundling to be importable.
  optimizeDeps: {
    // uPlot too, so that the dev server serves it through uplotLazyIntl.
    exclude: ['p5', 'uplot'],
    include: [
      'p5 > @japont/unicode-range',
      'p5 > escodegen',
      'p5 > libtess',
      'p5 > omggif',
      'p5 > pako',
      'p5 > acorn',
      'p5 > acorn-walk',
    ],
  },
  build: {
    target: 'es2022',
    // The class page, and the instructors' "Grade submissions" page (src/ui/grade/).
    rolldownOptions: {
      input: {
        index: fileURLToPath(new URL('./index.html', import.meta.url)),
        grade: fileURLToPath(new URL('./grade.html', import.meta.url)),
      },
      output: {
        codeSplitting: {
          groups: [
            // The stylesheets of the first screen as one file, linked first in the built HTML
            // in the order src/boot.js imports them (page.css, which the write-up's chunk
            // imports too, would otherwise be a file of its own linked after the others).
            { name: 'styles', test: FIRST_SCREEN_CSS },
            // Vite's preload helper in a file of its own, which src/boot.js imports: the start
            // chunk would otherwise take it with the modules that import it.
            { name: 'preload-helper', test: /vite[\\/]preload-helper/, priority: 1 },
            start.group,
          ],
        },
      },
    },
    chunkSizeWarningLimit: 2500,
  },
  test: {
    include: ['tests/**/*.test.js'],
    // The project download's style.css is read as text (src/project/index.js).
    css: { include: [/src[\\/]project[\\/]site[\\/]/] },
    exclude: ['tests/e2e/**', 'node_modules/**'],
    // No unit test asserts a time; the harness's own limit has room for CI's 2 shared cores,
    // where the engine's heaviest cases (a million promise jobs) took 5–6 s with every core busy.
    testTimeout: 60_000,
  },
});
