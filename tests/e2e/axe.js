// axe-core on a page, run the quick way: axe.run inside the page itself.
import { AxeBuilder } from '@axe-core/playwright';

/**
 * An AxeBuilder for `page` that runs axe.run in the page (legacy mode) and collects only the
 * violations in full: the same findings in about a third of the time of the default, which
 * runs axe in every frame and merges the results in a new page. Legacy mode skips
 * cross-origin frames, so this throws if the page has a frame of any kind.
 */
export function axeOn(page) {
  const frames = page.frames().length;
  if (frames !== 1) throw new Error(`axeOn expects a page without frames; it has ${frames - 1}`);
  return new AxeBuilder({ page }).setLegacyMode(true).options({ resultTypes: ['violations'] });
}
