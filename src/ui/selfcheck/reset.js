/**
 * "Reset template": a real <dialog> asks before the student's code is discarded, so the
 * question can be answered from the keyboard, by a screen reader, and by the browser tests.
 */
import { h } from '../dom.js';

/**
 * Returns `{ dialog, ask }`: the dialog element (append it to the panel) and `ask()`, which
 * opens it modally and resolves to true when the student chose to discard the code.
 */
export function createResetDialog() {
  const title = h('h3', { id: 'self-check-reset-title', text: 'Discard your code?' });
  const keep = h('button', { type: 'button', autofocus: true, text: 'Keep my code' });
  const discard = h('button', { type: 'button', text: 'Discard and reset' });
  // Buttons that close the dialog themselves: a <form method="dialog"> would count as a
  // form submission, which the page's Content Security Policy (form-action 'none') blocks.
  const dialog = h('dialog', { id: 'self-check-reset-dialog', 'aria-labelledby': title.id }, [
    title,
    h('p', {
      text: 'Your phiToR and RTophi will be replaced by the empty template. This cannot be undone.',
    }),
    h('div', { class: 'self-check-dialog-buttons' }, [keep, discard]),
  ]);
  keep.addEventListener('click', () => dialog.close('keep'));
  discard.addEventListener('click', () => dialog.close('discard'));
  function ask() {
    return new Promise((resolve) => {
      dialog.returnValue = 'keep';
      dialog.addEventListener('close', () => resolve(dialog.returnValue === 'discard'), {
        once: true,
      });
      dialog.showModal();
    });
  }
  return { dialog, ask };
}
