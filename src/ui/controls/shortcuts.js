// Keyboard shortcuts of the page: Ctrl/Cmd+Z undo, Shift+Ctrl/Cmd+Z or Ctrl+Y redo, Delete
// (or Backspace) deletes the selected keyframe, F fits the view. Text fields keep their own
// undo and keys.
import { messageOf } from '../../state/messages.js';

/**
 * Whether `target` takes text of its own (its keys and undo stay its own).
 * @param {EventTarget | null} target
 */
function isTextField(target) {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT')
    return true;
  return (
    target instanceof HTMLInputElement &&
    !['checkbox', 'radio', 'range', 'button'].includes(target.type)
  );
}

/**
 * Listens on `doc` for the shortcuts; `say(message, kind)` reports refusals. Returns the
 * function that stops listening.
 * @param {import('../../app.js').PoseApp} app
 * @param {(text: string, kind?: string) => void} say
 * @param {Document} [doc]
 * @returns {() => void}
 */
export function installShortcuts(app, say, doc = document) {
  /** @param {KeyboardEvent} event */
  const handleKey = (event) => {
    if (isTextField(event.target) || event.altKey) return;
    const mod = event.ctrlKey || event.metaKey;
    const key = event.key.toLowerCase();
    try {
      if (mod && key === 'z') {
        event.preventDefault();
        if (event.shiftKey) {
          if (!app.redo()) say('Nothing to redo.');
        } else if (!app.undo()) say('Nothing to undo.');
      } else if (mod && key === 'y') {
        event.preventDefault();
        if (!app.redo()) say('Nothing to redo.');
      } else if (!mod && key === 'f' && !event.shiftKey) {
        event.preventDefault();
        app.fitView();
      } else if (!mod && (event.key === 'Delete' || event.key === 'Backspace')) {
        if (app.selected < 0) return;
        event.preventDefault();
        app.deleteKeyframe();
        say(`Deleted a keyframe; ${app.keyframeCount} left.`);
      }
    } catch (err) {
      say(messageOf(err), 'error');
    }
  };
  doc.addEventListener('keydown', handleKey);
  return () => doc.removeEventListener('keydown', handleKey);
}
