// The browser benches' baseline: the bare p5 WEBGL page drawing one box (bench/bare), built by
// Vite with the page's p5 plugin into a temporary folder.
import { mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import { p5Offline } from '../build/p5-offline.js';

/** Builds bench/bare and resolves to the folder of the build (remove it when done). */
export async function buildBarePage() {
  const outDir = await mkdtemp(join(tmpdir(), 'bare-p5-'));
  await build({
    configFile: false,
    root: new URL('./bare', import.meta.url).pathname,
    base: './',
    logLevel: 'warn',
    plugins: [p5Offline()],
    build: { outDir, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 2500 },
  });
  return outDir;
}
