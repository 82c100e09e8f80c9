/**
 * Keeps a text box of the panel (the code, the discussion) in localStorage and in step with
 * the page's other tabs, through a keeper of src/selfcheck/storage.js: every edit is saved
 * unless another tab saved newer text, and a change saved in another tab is shown here when
 * this box holds nothing unsaved.
 */

/**
 * Wires `box` to `keeper`. `note(text, kind)` shows a line under the box; `what` names its
 * text in those lines ("Your code", "Your discussion").
 * @param {HTMLTextAreaElement} box
 * @param {ReturnType<typeof import('../../selfcheck/storage.js').createCodeKeeper>} keeper
 * @param {{ storage: Storage | null, win: Pick<Window, 'addEventListener'> | null | undefined, note: (text: string, kind?: string) => void,
 *   what: string }} options
 */
export function keepBox(box, keeper, { storage, win, note, what }) {
  const lower = what.replace(/^Your /, 'your ');
  const behind =
    `${what} was changed in another tab after this one showed it, so this tab no longer ` +
    `saves it (the newer text stays saved). Reload this tab to see it; copy anything you ` +
    'typed here first.';
  box.addEventListener('input', () => {
    // Without storage the page has already said, once, that saving is off.
    if (!storage) return;
    const result = keeper.edited(box.value);
    if (result.kind === 'behind') note(behind, 'error');
    else if (result.kind === 'problem') {
      note(`Could not keep ${lower} in this browser: ${result.problem}`, 'error');
    } else note('');
  });
  win?.addEventListener?.('storage', (/** @type {StorageEvent} */ event) => {
    const result = keeper.changedElsewhere(event, box.value);
    if (result?.kind === 'behind') note(behind, 'error');
    else if (result?.kind === 'follow') {
      const at = box.selectionStart;
      box.value = /** @type {string} */ (result.text);
      box.setSelectionRange(at, at);
      note(`${what} was changed in another tab; this box shows the change too.`);
    }
  });
}
