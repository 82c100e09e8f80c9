// The banners of the saved-work session (session.js): "You are looking at a shared
// setup — Keep it / Back to my setup", and the unreadable save kept aside with "Download the
// unreadable save" and "Discard". Real buttons in labelled regions, so they work from the
// keyboard; when a banner closes, focus moves to the "Copy link" button rather than the body.
import { SAVING_OFF } from './session.js';
import { h } from '../dom.js';

/**
 * Builds the banners for `session` and keeps them in step with it. `download(name, text, type)`
 * offers a file. Returns the element to place near the top of the page.
 * @param {ReturnType<typeof import('./session.js').startSavedWork>} session
 * @param {{ download: (name: string, text: string, type: string) => void }} options
 * @returns {HTMLElement}
 */
export function createSavedWorkBanners(session, { download }) {
  const keep = h('button', { type: 'button', id: 'shared-keep', onclick: () => act(session.keep) }, 'Keep it'); // prettier-ignore
  const back = h('button', { type: 'button', id: 'shared-back', onclick: () => act(session.backToMine) }, 'Back to my setup'); // prettier-ignore
  const shared = h(
    'div',
    { id: 'shared-banner', class: 'banner', role: 'region', 'aria-labelledby': 'shared-banner-text', hidden: true }, // prettier-ignore
    h(
      'p',
      { id: 'shared-banner-text' },
      'You are looking at a shared setup — your own setup is kept as it was. Changes here are ',
      'not saved as yours unless you keep this one.',
    ),
    h('div', { class: 'banner-actions' }, keep, back),
  );

  const reason = h('p', { class: 'banner-reason' });
  const unreadable = h(
    'div',
    { id: 'unreadable-banner', class: 'banner banner-warning', role: 'region', 'aria-labelledby': 'unreadable-banner-text', hidden: true }, // prettier-ignore
    h(
      'p',
      { id: 'unreadable-banner-text' },
      'The setup saved in this browser could not be read, so the page started without it. ',
      'Its text is kept until you discard it.',
    ),
    reason,
    h(
      'div',
      { class: 'banner-actions' },
      h(
        'button',
        {
          type: 'button',
          id: 'unreadable-download',
          onclick: () => {
            const text = session.unreadableText();
            if (text !== null) download('pose-interpolation-unreadable-save.txt', text, 'text/plain'); // prettier-ignore
          },
        },
        'Download the unreadable save',
      ),
      h('button', { type: 'button', id: 'unreadable-discard', onclick: () => act(session.discard) }, 'Discard'), // prettier-ignore
    ),
  );
  const element = h('div', { id: 'saved-work', class: 'saved-work' }, shared, unreadable);

  /**
   * Runs a banner's action, then keeps the focus on the page.
   * @param {() => void} fn
   */
  function act(fn) {
    const hadFocus = element.contains(document.activeElement);
    fn();
    // A hidden banner keeps focus on its button until the next rendering: move it now.
    const banner = document.activeElement?.closest('.banner');
    if (hadFocus && !(banner instanceof HTMLElement && banner.hidden === false)) {
      document.getElementById('copy-link')?.focus();
    }
  }

  /** @param {import('./session.js').SessionState} state */
  function show(state) {
    shared.hidden = !state.shared;
    unreadable.hidden = !state.unreadable;
    if (state.unreadable) {
      reason.textContent =
        `${state.unreadable.reason} ` +
        (state.unreadable.kept
          ? 'Your changes are saved as usual; the unreadable text stays aside.'
          : 'Nothing is saved in this browser until you discard it, so that it is not overwritten.') +
        (state.unreadable.more > 0
          ? ` ${state.unreadable.more} more unreadable ${state.unreadable.more === 1 ? 'save is' : 'saves are'} kept aside, shown once this one is discarded.`
          : '');
    }
    // Storage that turned out unreadable at load is as good as blocked: say so in the note.
    const note = document.getElementById('saving-note');
    if (state.savingOff && note && note.dataset.saving !== 'off') {
      note.textContent = SAVING_OFF;
      note.dataset.saving = 'off';
    }
    element.dataset.shared = String(state.shared);
    element.dataset.unreadable = String(Boolean(state.unreadable));
  }
  session.subscribe(show);
  show(session.state());
  return element;
}
