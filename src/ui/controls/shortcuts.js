// Keyboard shortcuts of the page: Ctrl/Cmd+Z undo, Shift+Ctrl/Cmd+Z or Ctrl+Y redo, Delete
// (or Backspace) deletes the selected keyframe, F fits the view. Text fields keep their own
// undo and keys.
import { messageOf } from '../../state/messages.js';

function isTextField(target) {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT')
    return true;
  return (
    target.tagName === 'INPUT' && !['checkbox', 'radio', 'range', 'button'].includes(target.type)
  );
}

/** Listens on `doc` for the shortcuts; `say(message, kind)` reports refusals. */
export function installShortcuts(app, say, doc = document) {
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
