// runInWorker's answer when a file of the self-check's own did not load: the page's kept copy
// is checked first (public/cache-repair.js's window.poseCacheRepair), a page with a damaged
// copy reloads, and otherwise the sentence reaches the panel.
import { afterEach, describe, expect, it } from 'vitest';
import { runInWorker } from '../../src/selfcheck/client.js';

const LOAD_SENTENCE = 'The self-check could not start (none of your code ran): its files loaded but did not run in this browser.'; // prettier-ignore

/**
 * The supervisor, one for the module's life as the page's (runInWorker keeps it warm): it
 * answers each run with `next` (without its id).
 */
let next = null;
const worker = new EventTarget();
worker.terminate = () => {};
worker.postMessage = (message) => {
  if (message.type !== 'run') return;
  const data = { id: message.id, ...next };
  queueMicrotask(() => worker.dispatchEvent(Object.assign(new Event('message'), { data })));
};

/** The repair script's interface, recording its calls; `repaired` what its check put back. */
function fakeRepair(repaired, reloads = true) {
  const calls = [];
  return {
    calls,
    repair: async () => {
      calls.push('repair');
      return { repaired, missing: [] };
    },
    reloadOnce: (files) => {
      calls.push(`reload ${files.join(' ')}`);
      return reloads;
    },
  };
}

/** Whether `promise` settles within a few rounds of the event loop. */
const settles = (promise) =>
  Promise.race([promise.then(() => true), new Promise((resolve) => setTimeout(() => resolve(false), 50))]); // prettier-ignore

const request = { type: 'checks', source: 'function phiToR() {}' };
const run = (answer) => {
  next = answer;
  return runInWorker(request, { createWorker: () => worker, capMs: 1000, startLimitMs: 1000 })
    .result;
};

afterEach(() => {
  delete globalThis.poseCacheRepair;
});

describe('runInWorker, a file of the self-check that did not load', () => {
  it('without a kept copy (no repair script): the sentence, at once', async () => {
    const answer = await run({ type: 'error', kind: 'load', message: LOAD_SENTENCE });
    expect(answer).toEqual({ type: 'error', kind: 'load', message: LOAD_SENTENCE, elapsedMs: 0 });
  });

  it('a damaged kept file: put back, the page reloads once, the run never ends here', async () => {
    const repair = fakeRepair(['/course/assets/quickjs-abc12345.wasm']);
    globalThis.poseCacheRepair = repair;
    expect(await settles(run({ type: 'error', kind: 'load', message: LOAD_SENTENCE }))).toBe(false);
    expect(repair.calls).toEqual(['repair', 'reload /course/assets/quickjs-abc12345.wasm']);
  });

  it('nothing damaged, or a second reload refused within a minute: the sentence', async () => {
    for (const repair of [fakeRepair([]), fakeRepair(['/a/assets/worker-abc12345.js'], false)]) {
      globalThis.poseCacheRepair = repair;
      const answer = await run({ type: 'error', kind: 'load', message: LOAD_SENTENCE });
      expect(answer.message).toBe(LOAD_SENTENCE);
    }
  });

  it('a check of the copy that fails (the site out of reach): the sentence', async () => {
    globalThis.poseCacheRepair = { repair: async () => { throw new TypeError('Failed to fetch'); }, reloadOnce: () => true }; // prettier-ignore
    expect((await run({ type: 'error', kind: 'load', message: LOAD_SENTENCE })).message).toBe(LOAD_SENTENCE); // prettier-ignore
  });

  it('an error of another kind (the student’s code) never checks the copy', async () => {
    const repair = fakeRepair(['/a/assets/x-abc12345.js']);
    globalThis.poseCacheRepair = repair;
    const answer = await run({ type: 'error', kind: 'internal', message: 'The self-check did not answer. Try again.' }); // prettier-ignore
    expect(answer.kind).toBe('internal');
    expect(repair.calls).toEqual([]);
  });
});
