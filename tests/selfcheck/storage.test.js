import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  CODE_KEY,
  createCodeKeeper,
  DISCUSSION_KEY,
  loadCode,
  saveCode,
} from '../../src/selfcheck/storage.js';
import { laggingTabs } from '../helpers/laggingStorage.js';
import { memoryStorage, sharedTabs } from '../helpers/memoryStorage.js';

describe('saveCode and loadCode', () => {
  it('keep the code under the documented key', () => {
    const storage = memoryStorage();
    expect(saveCode('function phiToR() {}', storage)).toBeNull();
    expect(storage.items.get(CODE_KEY)).toBe('function phiToR() {}');
    expect(loadCode(storage)).toBe('function phiToR() {}');
  });

  it('return null from an empty storage', () => {
    expect(loadCode(memoryStorage())).toBeNull();
  });

  it('report a full or blocked storage instead of throwing', () => {
    const full = {
      getItem() {
        throw new Error('SecurityError');
      },
      setItem() {
        throw new Error('QuotaExceededError');
      },
    };
    expect(saveCode('x', full)).toBe('QuotaExceededError');
    expect(loadCode(full)).toBeNull();
    expect(saveCode('x', undefined)).toBe('this browser offers no local storage');
  });
});

describe('createCodeKeeper', () => {
  const TEMPLATE = 'function phiToR(phi) { /* yours */ }';

  /** Two tabs of the page, each with its code box (the text it shows) and its keeper. */
  function twoTabs(entries = {}) {
    const tabs = sharedTabs(memoryStorage(entries));
    const open = () => {
      const win = tabs.open();
      const keeper = createCodeKeeper(win.storage, TEMPLATE);
      const tab = { keeper, box: keeper.text, results: [], storage: win.storage };
      win.addEventListener('storage', (event) => {
        const result = keeper.changedElsewhere(event, tab.box);
        if (result) tab.results.push(result.kind);
        if (result?.kind === 'follow') tab.box = result.text;
      });
      /** The student types `text` into this tab's box. */
      tab.type = (text) => {
        tab.box = text;
        return keeper.edited(text).kind;
      };
      return tab;
    };
    return { a: open(), b: open() };
  }

  it('shows the saved code, or the template when none is saved', () => {
    expect(createCodeKeeper(memoryStorage(), TEMPLATE).text).toBe(TEMPLATE);
    expect(createCodeKeeper(memoryStorage({ [CODE_KEY]: 'mine' }), TEMPLATE).text).toBe('mine');
  });

  it('makes an open tab follow the code saved in another, as the setup does', () => {
    const { a, b } = twoTabs();
    expect(a.type('my code')).toBe('saved');
    expect(b.box).toBe('my code');
    expect(b.type('my code ')).toBe('saved');
    expect(a.box).toBe('my code ');
    expect(a.storage.getItem(CODE_KEY)).toBe('my code ');
  });

  it('never lets an older tab save its template over newer code it did not see', () => {
    const { a, b } = twoTabs();
    // Tab b missed a's change (a frozen tab, an event never delivered): it still shows the template.
    b.keeper.changedElsewhere = () => null;
    a.type('the student’s code');
    expect(b.box).toBe(TEMPLATE);
    expect(b.type(`${TEMPLATE} `)).toBe('behind');
    expect(a.storage.getItem(CODE_KEY)).toBe('the student’s code');
    expect(b.type(`${TEMPLATE}  `)).toBe('behind');
    expect(a.storage.getItem(CODE_KEY)).toBe('the student’s code');
    expect(b.keeper.behind).toBe(true);
  });

  it('keeps a box with unsaved text as it is when another tab saves, and says it is behind', () => {
    const storage = memoryStorage({ [CODE_KEY]: 'v1' });
    const keeper = createCodeKeeper(storage, TEMPLATE);
    storage.setItem(CODE_KEY, 'v2');
    const event = { key: CODE_KEY, newValue: 'v2', storageArea: storage };
    expect(keeper.changedElsewhere(event, 'v1 with an edit not saved')).toEqual({ kind: 'behind' });
    expect(keeper.edited('v1 with more')).toEqual({ kind: 'behind' });
    expect(keeper.changedElsewhere({ ...event, key: 'other' }, 'v1')).toBe(null);
  });

  it('saves the template again on reset, and saving goes on', () => {
    const storage = memoryStorage({ [CODE_KEY]: 'v1' });
    const keeper = createCodeKeeper(storage, TEMPLATE);
    storage.setItem(CODE_KEY, 'v2');
    expect(keeper.edited('v1!')).toEqual({ kind: 'behind' });
    expect(keeper.reset(TEMPLATE)).toBe(null);
    expect(keeper.edited(`${TEMPLATE}!`)).toEqual({ kind: 'saved' });
    expect(storage.getItem(CODE_KEY)).toBe(`${TEMPLATE}!`);
  });
});

describe('createCodeKeeper with DISCUSSION_KEY', () => {
  it('keeps the discussion under its own key, apart from the code', () => {
    const tabs = sharedTabs(memoryStorage({ [CODE_KEY]: 'my code' }));
    const a = tabs.open();
    const b = tabs.open();
    const code = createCodeKeeper(a.storage, 'template');
    const mine = createCodeKeeper(a.storage, '', DISCUSSION_KEY);
    const theirs = createCodeKeeper(b.storage, '', DISCUSSION_KEY);
    const followed = [];
    b.addEventListener('storage', (event) => followed.push(theirs.changedElsewhere(event, theirs.text))); // prettier-ignore
    expect(mine.text).toBe('');
    expect(mine.edited('Direct R shrinks the plane.')).toEqual({ kind: 'saved' });
    expect(a.storage.getItem(DISCUSSION_KEY)).toBe('Direct R shrinks the plane.');
    expect(code.text).toBe('my code');
    expect(a.storage.getItem(CODE_KEY)).toBe('my code');
    expect(followed).toEqual([{ kind: 'follow', text: 'Direct R shrinks the plane.' }]);
  });

  it('ignores a change of the code: it is not the discussion', () => {
    const storage = memoryStorage();
    const keeper = createCodeKeeper(storage, '', DISCUSSION_KEY);
    expect(keeper.changedElsewhere({ key: CODE_KEY, newValue: 'x', storageArea: storage }, '')).toBe(null); // prettier-ignore
  });
});

describe('createCodeKeeper in tabs that type at the same moment', () => {
  /** A tab of `browser` whose box follows its keeper as the panel's does (keep.js). */
  function openTab(browser, key) {
    const win = browser.open();
    const keeper = createCodeKeeper(win.storage, 'template', key);
    const tab = { box: keeper.text, win };
    win.addEventListener('storage', (event) => {
      const result = keeper.changedElsewhere(event, tab.box);
      if (result?.kind === 'follow') tab.box = result.text;
    });
    tab.type = (text) => {
      tab.box = text;
      keeper.edited(text);
    };
    return tab;
  }

  it('end with both boxes showing the text that is stored, never each other’s', () => {
    for (const key of [CODE_KEY, DISCUSSION_KEY]) {
      fc.assert(
        fc.property(fc.array(fc.nat(), { maxLength: 20 }), (picks) => {
          const browser = laggingTabs();
          const a = openTab(browser, key);
          const b = openTab(browser, key);
          a.type('typed in a');
          // Tab b types at once, or once a's text is in its copy but before a's event has run.
          if (picks[0] % 2) while (b.win.events.length === 0 && browser.step(() => 0));
          b.type('typed in b');
          let k = 0;
          while (browser.step((n) => (picks.length ? picks[k++ % picks.length] % n : 0)));
          const stored = browser.store.get(key);
          expect(['typed in a', 'typed in b']).toContain(stored);
          expect([a.box, b.box]).toEqual([stored, stored]);
        }),
        { numRuns: 100 },
      );
    }
  });
});
