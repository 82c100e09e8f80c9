// The "Present" toggle: large type for a projector, remembered in this browser.
import { h } from '../dom.js';

const KEY = 'pose-interpolation:present';

/** Sets or clears present mode on the document. @param {boolean} on */
export function setPresent(on) {
  document.documentElement.classList.toggle('present', on);
}

/**
 * The toggle button (aria-pressed), remembered in `storage` when there is one.
 * @param {Storage | null} storage
 */
export function createPresentToggle(storage) {
  let on = false;
  try {
    on = storage?.getItem(KEY) === '1';
  } catch {
    on = false;
  }
  const button = h(
    'button',
    { type: 'button', id: 'present-toggle', class: 'present-toggle', 'aria-pressed': String(on) },
    'Present (large type)',
  );
  setPresent(on);
  button.addEventListener('click', () => {
    on = !on;
    button.setAttribute('aria-pressed', String(on));
    setPresent(on);
    try {
      storage?.setItem(KEY, on ? '1' : '0');
    } catch {
      // Not remembered when storage is blocked; the toggle still works.
    }
  });
  return button;
}
