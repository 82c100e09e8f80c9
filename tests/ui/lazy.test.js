import { afterEach, describe, expect, it } from 'vitest';
import { importChunk } from '../../src/ui/lazy.js';
import { InputError } from '../../src/state/messages.js';

/** A chunk that cannot be fetched, as Chromium says it. */
const failedChunk = () =>
  Promise.reject(new TypeError('Failed to fetch dynamically imported module: /assets/a-1.js'));

/** Puts a fake public/cache-repair.js on `window`; resolves its repairs when told. */
function fakeRepairer({ older = false } = {}) {
  const calls = { repair: 0 };
  /** @type {(() => void)[]} */
  const pending = [];
  globalThis.window = /** @type {any} */ ({
    poseCacheRepair: {
      repair: () => {
        calls.repair++;
        return new Promise((resolve) => pending.push(() => resolve({ repaired: [], missing: [] })));
      },
      reloadOnce: () => false,
      isOlderTab: async () => older,
    },
  });
  return { calls, finish: () => pending.splice(0).forEach((f) => f()) };
}

describe('importChunk', () => {
  afterEach(() => {
    delete globalThis.window;
  });

  it('checks the kept copy once for chunks that fail together, and rejects each', async () => {
    const repairer = fakeRepairer();
    const loads = [importChunk('the a', failedChunk), importChunk('the b', failedChunk)];
    await new Promise((resolve) => setTimeout(resolve, 0));
    repairer.finish();
    const results = await Promise.allSettled(loads);
    expect(repairer.calls.repair).toBe(1);
    expect(results.map((r) => r.status)).toEqual(['rejected', 'rejected']);
    // A later failure checks again.
    const later = importChunk('the c', failedChunk);
    await new Promise((resolve) => setTimeout(resolve, 0));
    repairer.finish();
    await expect(later).rejects.toThrow(TypeError);
    expect(repairer.calls.repair).toBe(2);
  });

  it('says to reload when the site no longer has this tab’s code', async () => {
    const repairer = fakeRepairer({ older: true });
    const load = importChunk('the figure “x”', failedChunk);
    await new Promise((resolve) => setTimeout(resolve, 0));
    repairer.finish();
    await expect(load).rejects.toThrow(InputError);
    await expect(load).rejects.toThrow(
      'This tab is an older version of the page: reload to use the figure “x”.',
    );
  });

  it('passes an error that is not a chunk’s failure on as it is, with no check', async () => {
    const repairer = fakeRepairer();
    await expect(importChunk('the a', () => Promise.reject(new RangeError('no')))).rejects.toThrow(RangeError); // prettier-ignore
    expect(repairer.calls.repair).toBe(0);
  });
});
