// The figure registry: each entry loads a maker, and a figure must fit what its entry follows.
import { describe, expect, it } from 'vitest';
import { checkFigure } from '../../../src/ui/page/scheduler.js';
import { FIGURES, LIVE_NAMES, SLOT_NAMES } from '../../../src/ui/page/slots.js';

const element = /** a stand-in element */ { nodeType: 1 };
const entry = (follows) => ({ description: '', load: async () => () => ({ element }), follows, cost: 'fast' }); // prettier-ignore

describe('FIGURES', () => {
  it('loads a maker for every entry', async () => {
    for (const [name, e] of Object.entries(FIGURES)) {
      expect(typeof (await e.load()), name).toBe('function');
    }
  });

  it('says of every entry what it shows, what it follows and how costly it is', () => {
    for (const [name, e] of Object.entries(FIGURES)) {
      expect(e.description, name).toMatch(/\S/);
      expect(['fast', 'slow'], name).toContain(e.cost);
      for (const d of e.follows) expect(['keyframes', 'settings', 'time'], name).toContain(d);
    }
  });

  it('names the live views apart from the slots of the text', () => {
    expect(LIVE_NAMES).toEqual(['plots', 'ball']);
    expect(SLOT_NAMES).not.toContain('plots');
    expect([...LIVE_NAMES, ...SLOT_NAMES].sort()).toEqual(Object.keys(FIGURES).sort());
  });
});

describe('checkFigure', () => {
  it('accepts a figure whose methods are what its entry follows', () => {
    expect(() => checkFigure('a', entry([]), { element })).not.toThrow();
    expect(() => checkFigure('a', entry(['keyframes']), { element, update() {} })).not.toThrow();
    const timed = { element, update() {}, setTime() {} };
    expect(() => checkFigure('a', entry(['settings', 'time']), timed)).not.toThrow();
  });

  it('refuses a figure that follows a change it has no method for', () => {
    expect(() => checkFigure('a', entry(['keyframes']), { element })).toThrow(
      'The figure "a" follows keyframes but has no update()',
    );
    expect(() => checkFigure('a', entry(['keyframes', 'time']), { element, update() {} })).toThrow(
      'The figure "a" follows the time but has no setTime()',
    );
  });

  it('refuses a method its entry does not say it follows, and a figure without an element', () => {
    expect(() => checkFigure('a', entry(['time']), { element, update() {}, setTime() {} })).toThrow(
      'has an update() but follows neither the keyframes nor the settings',
    );
    expect(() =>
      checkFigure('a', entry(['keyframes']), { element, update() {}, setTime() {} }),
    ).toThrow('has a setTime() but does not follow the time');
    expect(() => checkFigure('a', entry([]), {})).toThrow('was made without an element');
  });
});
