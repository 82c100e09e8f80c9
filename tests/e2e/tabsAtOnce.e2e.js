// Two tabs of one browser profile editing at the same moment (both edits sent together, neither
// tab having heard of the other's): they end with one setup, the one stored, holding both
// edits when they touched different keyframes and one of the two when they touched the same;
// and the self-check's code and discussion boxes end showing the same text, the one stored.
import { describe, expect, it } from 'vitest';
import { CODE_KEY, STORAGE_KEY, cell, openTwoTabs, poll, useBrowser } from './savedWorkHelpers.js';

useBrowser();

const DISCUSSION_KEY = 'pose-interpolation:self-check-discussion';

/** Moves keyframe `i` to height `z` in `page`, as the console would. */
const moveTo = (page, i, z) =>
  page.evaluate(
    ([k, h]) => {
      const [x, y] = window.app.keyframes[k].position;
      window.app.updateKeyframe(k, { position: [x, y, h] });
    },
    [i, z],
  );

/** The keyframes' heights a tab shows and the ones stored, and whether it shows what is stored. */
const heights = (page, key) =>
  page.evaluate((k) => {
    const stored = JSON.parse(localStorage.getItem(k)).state;
    const shown = window.app.getSnapshot();
    return {
      shown: shown.keyframes.map((kf) => kf.position[2]),
      stored: stored.keyframes.map((kf) => kf.position[2]),
      same: JSON.stringify(shown.keyframes) === JSON.stringify(stored.keyframes),
    };
  }, key);

/** Types `text` into the box `selector` of `page` (its whole text, one input event). */
const typeInto = (page, selector, text) =>
  page.evaluate(
    ([s, t]) => {
      const box = document.querySelector(s);
      box.value = t;
      box.dispatchEvent(new Event('input', { bubbles: true }));
    },
    [selector, text],
  );

describe('two tabs editing at the same moment', () => {
  it('end with one setup, both edits of different keyframes kept, one of two of the same', async () => {
    const { a, b } = await openTwoTabs();
    const n = await a.page.evaluate(() => window.app.keyframeCount);
    const pairs = [];
    for (let p = 0; p < 24; p++) pairs.push([p % n, p % 3 === 0 ? p % n : (p + 1 + (p % 2)) % n]);
    let same = 0;
    for (const [p, [i, j]] of pairs.entries()) {
      const za = 1 + p / 8;
      const zb = -1 - p / 8;
      await Promise.all([moveTo(a.page, i, za), moveTo(b.page, j, zb)]);
      let end = null;
      await poll(async () => {
        const [ha, hb] = await Promise.all([heights(a.page, STORAGE_KEY), heights(b.page, STORAGE_KEY)]); // prettier-ignore
        end = ha;
        const agreed = ha.same && hb.same && JSON.stringify(ha.shown) === JSON.stringify(hb.shown);
        if (!agreed) return 'not yet one setup';
        if (i !== j) return ha.shown[i] === za && ha.shown[j] === zb ? 'kept' : 'lost an edit';
        return ha.shown[i] === za || ha.shown[i] === zb ? 'kept' : 'lost an edit';
      }).toBe('kept');
      if (i === j) same++;
      expect(end.stored).toEqual(end.shown);
    }
    expect(same).toBeGreaterThanOrEqual(8);
    expect(pairs.length - same).toBeGreaterThanOrEqual(12);
    expect([...a.errors, ...b.errors]).toEqual([]);
  }, 600_000);

  it('end with the code and discussion boxes showing the same text, the one stored', async () => {
    const { a, b } = await openTwoTabs();
    for (const page of [a.page, b.page]) {
      await page.locator('#self-check-code').waitFor({ state: 'attached' });
    }
    for (const [selector, key] of [
      ['#self-check-code', CODE_KEY],
      ['#self-check-discussion', DISCUSSION_KEY],
    ]) {
      for (let p = 0; p < 10; p++) {
        const texts = [`// tab a, ${key} ${p}`, `// tab b, ${key} ${p}`];
        await Promise.all([typeInto(a.page, selector, texts[0]), typeInto(b.page, selector, texts[1])]); // prettier-ignore
        const shown = async () => {
          const read = (page) =>
            page.evaluate(([s, k]) => [document.querySelector(s).value, localStorage.getItem(k)], [selector, key]); // prettier-ignore
          const [[va, sa], [vb, sb]] = await Promise.all([read(a.page), read(b.page)]);
          return va === vb && sa === va && sb === va && texts.includes(va) ? 'one text' : [va, vb, sa]; // prettier-ignore
        };
        await poll(shown).toBe('one text');
      }
    }
    expect([...a.errors, ...b.errors]).toEqual([]);
  }, 600_000);
});

/** Two tabs; `text` typed (not committed) into `name` of tab a while tab b deletes keyframe 4. */
async function typeWhileDeleted(name, text) {
  const tabs = await openTwoTabs();
  await cell(tabs.a.page, name).fill(text);
  await tabs.b.page.evaluate(() => window.app.deleteKeyframe(3));
  await poll(() => tabs.a.page.evaluate(() => window.app.keyframeCount)).toBe(3);
  return tabs;
}

describe('a row another tab deletes', () => {
  it('says the value typed into it was not applied, with no error', async () => {
    const { a } = await typeWhileDeleted('Keyframe 4 x', '1.5');
    await a.page.keyboard.press('Enter');
    await poll(() => a.page.locator('#app-message').textContent()).toMatch(
      /Keyframe 4 was removed .* while you were typing in its row: “1\.5” was not applied\./,
    );
    expect(a.errors).toEqual([]);
    expect((await a.page.evaluate(() => window.app.keyframes)).map((kf) => kf.position[0])).not.toContain(1.5); // prettier-ignore
  }, 240_000);

  it('keeps the text typed in a row that is still there, in its cell, focused', async () => {
    const { a, b } = await typeWhileDeleted('Keyframe 2 x', '1.25');
    expect(await cell(a.page, 'Keyframe 2 x').inputValue()).toBe('1.25');
    await a.page.keyboard.press('Enter');
    await poll(() => a.page.evaluate(() => window.app.keyframes[1].position[0])).toBe(1.25);
    await poll(() => b.page.evaluate(() => window.app.keyframes[1].position[0])).toBe(1.25);
    expect([...a.errors, ...b.errors]).toEqual([]);
  }, 240_000);
});
