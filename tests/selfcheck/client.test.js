// runInWorker's answer when a file of the self-check's own did not load: the page's kept copy
// is checked first (public/cache-repair.js's window.poseCacheRepair), once in the page's life;
// a page with a damaged copy reloads unless it holds code the browser could not keep, and
// otherwise the sentence reaches the panel. Each test has a module of its own (a page).
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

const LOAD_SENTENCE = 'The self-check could not start (none of your code ran): its files loaded but did not run in this browser.'; // prettier-ignore
const WASM = '/course/assets/quickjs-abc12345.wasm';

/**
 * The supervisor, one for the page's life (runInWorker keeps it warm): it answers each run
 * with `next` (without its id).
 */
let next = null;
const worker = new EventTarget();
worker.terminate = () => {};
worker.postMessage = (message) => {
  if (message.type !== 'run') return;
  const data = { id: message.id, ...next };
  queueMicrotask(() => worker.dispatchEvent(Object.assign(new Event('message'), { data })));
};

/**
 * The repair script's interface, recording its calls; `repaired` what its check put back,
 * `reloads` what reloadOnce answers, `hold` a promise its check waits for first.
 */
function fakeRepair(repaired, { reloads = true, hold = null } = {}) {
  const calls = [];
  return {
    calls,
    repair: async () => {
      calls.push('repair');
      await hold;
      return { repaired, missing: [], unreached: [] };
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
const loadError = { type: 'error', kind: 'load', message: LOAD_SENTENCE };
/** @type {typeof import('../../src/selfcheck/client.js')} */
let client;
const run = (answer, options = {}) => {
  next = answer;
  return client.runInWorker(request, { createWorker: () => worker, capMs: 1000, startLimitMs: 1000, ...options }).result; // prettier-ignore
};

beforeEach(async () => {
  vi.resetModules();
  client = await import('../../src/selfcheck/client.js');
});
afterEach(() => {
  delete globalThis.poseCacheRepair;
  vi.useRealTimers();
});

describe('runInWorker, a file of the self-check that did not load', () => {
  it('without a kept copy (no repair script): the sentence, at once', async () => {
    expect(await run(loadError)).toEqual({ ...loadError, elapsedMs: 0 });
  });

  it('a damaged kept file: put back, the page reloads once, the run never ends here', async () => {
    const repair = fakeRepair([WASM]);
    globalThis.poseCacheRepair = repair;
    expect(await settles(run(loadError))).toBe(false);
    expect(repair.calls).toEqual(['repair', `reload ${WASM}`]);
  });

  it('code the browser could not keep: no reload, the answer says to copy it first', async () => {
    const repair = fakeRepair([WASM]);
    globalThis.poseCacheRepair = repair;
    const answer = await run(loadError, { mayReload: () => false });
    expect(answer.kind).toBe('load');
    expect(answer.message).toBe(
      'The self-check could not start (none of your code ran): a file of it kept in this ' +
        'browser was damaged, and it was fetched again from the site. Copy your code and your ' +
        'discussion (this browser could not keep them), then reload the page.',
    );
    expect(repair.calls).toEqual(['repair']);
  });

  it('nothing damaged: the sentence; the copy is checked once in the page’s life', async () => {
    const repair = fakeRepair([]);
    globalThis.poseCacheRepair = repair;
    const answers = await Promise.all([run(loadError), run(loadError)]);
    expect((await run(loadError)).message).toBe(LOAD_SENTENCE);
    expect(answers.map((a) => a.message)).toEqual([LOAD_SENTENCE, LOAD_SENTENCE]);
    // Every file of the copy is fetched for a check: three runs, one check.
    expect(repair.calls).toEqual(['repair']);
  });

  it('a second reload refused within a minute (the repair did not help): the sentence', async () => {
    globalThis.poseCacheRepair = fakeRepair([WASM], { reloads: false });
    expect((await run(loadError)).message).toBe(LOAD_SENTENCE);
  });

  it('a check of the copy that fails (the site out of reach): the sentence', async () => {
    globalThis.poseCacheRepair = { repair: async () => { throw new TypeError('Failed to fetch'); }, reloadOnce: () => true }; // prettier-ignore
    expect((await run(loadError)).message).toBe(LOAD_SENTENCE);
  });

  it('a check that takes longer than REPAIR_WAIT_MS: the sentence then, no reload', async () => {
    vi.useFakeTimers();
    const repair = fakeRepair([WASM], { hold: new Promise(() => {}) });
    globalThis.poseCacheRepair = repair;
    let answer = null;
    run(loadError).then((a) => (answer = a));
    await vi.advanceTimersByTimeAsync(client.REPAIR_WAIT_MS - 1);
    expect(answer).toBe(null);
    await vi.advanceTimersByTimeAsync(1);
    expect(answer?.message).toBe(LOAD_SENTENCE);
    expect(repair.calls).toEqual(['repair']);
  });

  it('an error of another kind (the student’s code) never checks the copy', async () => {
    const repair = fakeRepair([WASM]);
    globalThis.poseCacheRepair = repair;
    const answer = await run({ type: 'error', kind: 'internal', message: 'The self-check did not answer. Try again.' }); // prettier-ignore
    expect(answer.kind).toBe('internal');
    expect(repair.calls).toEqual([]);
  });
});
