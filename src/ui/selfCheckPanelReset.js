/**
 * "Reset template": a real <dialog> asks before the student's code is discarded, so the
 * question can be answered from the keyboard, by a screen reader, and by the browser tests.
 */
import { el } from './selfCheckPanelElements.js';

/**
 * Returns `{ dialog, ask }`: the dialog element (append it to the panel) and `ask()`, which
 * opens it modally and resolves to true when the student chose to discard the code.
 */
export function createResetDialog() {
  const title = el('h3', { id: 'self-check-reset-title', text: 'Discard your code?' });
  const form = el('form', { method: 'dialog' }, [
    title,
    el('p', {
      text: 'Your phiToR and RTophi will be replaced by the empty template. This cannot be undone.',
    }),
    el('div', { className: 'self-check-dialog-buttons' }, [
      el('button', { type: 'submit', value: 'keep', autofocus: true, text: 'Keep my code' }),
      el('button', { type: 'submit', value: 'discard', text: 'Discard and reset' }),
    ]),
  ]);
  const dialog = el('dialog', { id: 'self-check-reset-dialog', 'aria-labelledby': title.id }, [
    form,
  ]);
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
