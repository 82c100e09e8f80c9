import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { STORAGE_KEY } from '../../../src/state/storage.js';
import { sameSetup, readSynced } from '../../../src/state/setupSync.js';
import { createStore } from '../../../src/state/store.js';
import { startSavedWork } from '../../../src/ui/sharing/session.js';
import { laggingTabs } from '../../helpers/laggingStorage.js';

const PAGE = 'https://example.org/pose/';
const quiet = { info() {}, error() {} };
const settle = () => new Promise((resolve) => queueMicrotask(resolve));

/** Opens the page in a new tab of `browser`. */
function openTab(browser, tabId) {
  const win = browser.open();
  const app = createStore();
  const location = { href: PAGE };
  const history = { state: null, replaceState() {} };
  startSavedWork(app, { storage: win.storage, status: quiet, win, location, history, tabId });
  return { app, win };
}

/** Moves every message of `browser` in the order `picks` chooses, until none is left. */
async function deliver(browser, picks) {
  let k = 0;
  const pick = (n) => (picks.length ? picks[k++ % picks.length] % n : 0);
  for (let steps = 0; browser.step(pick); steps++) {
    if (steps > 10_000) throw new Error('the tabs never stopped writing');
    await settle();
  }
}

const z = (tab, i) => tab.app.keyframes[i].position[2];

describe('two tabs editing at the same moment', () => {
  it('end with one setup, keep both edits of different keyframes, one of two of the same', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.integer({ min: 0, max: 3 }),
        fc.integer({ min: 0, max: 3 }),
        fc.array(fc.nat(), { maxLength: 40 }),
        async (i, j, picks) => {
          const browser = laggingTabs();
          const a = openTab(browser, 'a');
          const b = openTab(browser, 'b');
          const before = a.app.keyframes.map((kf) => kf.position);
          // Both edits are made before either tab hears of the other's.
          a.app.updateKeyframe(i, { position: [before[i][0], before[i][1], 7] });
          b.app.updateKeyframe(j, { position: [before[j][0], before[j][1], -7] });
          await settle();
          await deliver(browser, picks);
          const stored = readSynced(browser.store.get(STORAGE_KEY)).snapshot;
          expect(sameSetup(a.app.getSnapshot(), b.app.getSnapshot())).toBe(true);
          expect(sameSetup(a.app.getSnapshot(), stored)).toBe(true);
          if (i !== j) {
            expect([z(a, i), z(a, j)]).toEqual([7, -7]);
          } else {
            expect([7, -7]).toContain(z(a, i));
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it('keep a setting changed in one tab and a keyframe moved in the other', async () => {
    const browser = laggingTabs();
    const a = openTab(browser, 'a');
    const b = openTab(browser, 'b');
    a.app.setScheme('slerp');
    b.app.updateKeyframe(2, { position: [0, 0, 1.25] });
    await settle();
    await deliver(browser, [0]);
    for (const tab of [a, b]) {
      expect(tab.app.scheme).toBe('slerp');
      expect(z(tab, 2)).toBe(1.25);
    }
  });

  it('let a deleted keyframe win over an edit of the old list, in both tabs', async () => {
    const browser = laggingTabs();
    const a = openTab(browser, 'a');
    const b = openTab(browser, 'b');
    a.app.updateKeyframe(1, { position: [0, 0, 2] });
    await settle();
    await deliver(browser, [0]);
    b.app.deleteKeyframe(3);
    a.app.updateKeyframe(0, { position: [0, 0, 3] });
    await settle();
    await deliver(browser, [1, 0, 1]);
    expect(sameSetup(a.app.getSnapshot(), b.app.getSnapshot())).toBe(true);
    expect(a.app.keyframeCount).toBe(3);
    expect(z(a, 1)).toBe(2);
  });

  it('converge among three tabs making three edits at once', async () => {
    await fc.assert(
      fc.asyncProperty(fc.array(fc.nat(), { maxLength: 60 }), async (picks) => {
        const browser = laggingTabs();
        const tabs = ['a', 'b', 'c'].map((id) => openTab(browser, id));
        tabs.forEach((tab, i) => tab.app.updateKeyframe(i, { position: [0, 0, i + 1] }));
        await settle();
        await deliver(browser, picks);
        for (const tab of tabs) {
          expect(sameSetup(tab.app.getSnapshot(), tabs[0].app.getSnapshot())).toBe(true);
          expect([0, 1, 2].map((i) => z(tab, i))).toEqual([1, 2, 3]);
        }
      }),
      { numRuns: 100 },
    );
  });
});
