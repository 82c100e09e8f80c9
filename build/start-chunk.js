// The page's own modules that src/main.js needs before the sketch's first frame, as one chunk
// beside the main chunk (p5 and src/main.js) instead of one small chunk each. Many of them are
// shared with the write-up, the self-check or the recorder, and the bundler gives every set of
// shared modules a chunk of its own: src/boot.js then asked for two dozen files at once (one
// `modulepreload` link each, appended in one task, the page's own largest task after its first
// paint in Lighthouse's mobile audit: bench/lighthouse.js), and every later part asked again
// for those of its files that were not there yet.
// `startChunk()` returns the plugin, which walks src/main.js's static imports once the modules
// are parsed, and the chunk's group (vite.config.js), which takes those modules: the page's
// own (under src/, not src/main.js itself) and not those that import p5, whose imports the
// chunk would take with them (p5 stays in the main chunk, which the instructors' page never
// loads).

/**
 * @param {{ entry: string, root: string }} options `entry`: src/main.js's path; `root`: the
 *   folder whose modules the chunk may take (src/)
 * @returns {{ plugin: import('vite').Plugin,
 *   group: { name: string, test: (id: string) => boolean } }}
 */
export function startChunk({ entry, root }) {
  /** @type {Set<string>} */
  const start = new Set();
  /** @type {import('vite').Plugin} */
  const plugin = {
    name: 'pose-start-chunk',
    apply: 'build',
    buildEnd() {
      start.clear();
      const stack = [entry];
      while (stack.length) {
        const id = /** @type {string} */ (stack.pop());
        if (start.has(id)) continue;
        start.add(id);
        for (const next of this.getModuleInfo(id)?.importedIds ?? []) stack.push(next);
      }
      start.delete(entry);
      // A module that reaches p5 through its imports stays out, with p5.
      /** @type {Map<string, boolean>} */
      const reaches = new Map();
      /** @param {string} id @returns {boolean} */
      const reachesP5 = (id) => {
        if (reaches.has(id)) return /** @type {boolean} */ (reaches.get(id));
        reaches.set(id, false);
        const found =
          /[\\/]node_modules[\\/]p5[\\/]/.test(id) ||
          (this.getModuleInfo(id)?.importedIds ?? []).some(reachesP5);
        reaches.set(id, found);
        return found;
      };
      for (const id of [...start]) if (reachesP5(id)) start.delete(id);
    },
  };
  const group = {
    name: 'start',
    test: (/** @type {string} */ id) => start.has(id) && id.startsWith(root) && !/\.css$/.test(id),
  };
  return { plugin, group };
}
