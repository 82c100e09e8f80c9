// Pointer hints that follow the input in use: a touch screen hears of fingers, long presses
// and pinches, a mouse of Shift and the wheel. The input is guessed from the primary pointer
// and then follows the last pointer pressed; <html data-input="touch|mouse"> lets CSS hide
// the other input's words (class "mouse-only" / "touch-only").

/** @type {Record<string, string>} */
const HINTS = {
  mouse:
    'Drag an orange keyframe to move it, Shift+drag to turn it; drag empty space to orbit, ' +
    'use the wheel to zoom; F fits the view.',
  touch:
    'Drag an orange keyframe with one finger to move it, press and hold it to turn it; drag ' +
    'empty space to orbit, pinch to zoom and pan.',
};

/**
 * The hint for `input` ('mouse' or 'touch').
 * @param {string | undefined} input
 * @returns {string}
 */
export function pointerHint(input) {
  return (input && HINTS[input]) || HINTS.mouse;
}

/**
 * 'touch' when the primary pointer is coarse (a finger), else 'mouse'.
 * @param {Window} [win]
 * @returns {'touch' | 'mouse'}
 */
export function guessInput(win = window) {
  return win.matchMedia?.('(pointer: coarse)').matches ? 'touch' : 'mouse';
}

/**
 * Marks <html> with the input in use and calls `onChange(input, previous)` whenever a press
 * comes from the other kind of pointer. Returns the current input.
 * @param {(input: string, previous: string | undefined) => void} onChange
 * @param {Document} [doc]
 * @returns {string}
 */
export function followInput(onChange, doc = document) {
  const root = doc.documentElement;
  root.dataset.input = guessInput(doc.defaultView ?? window);
  doc.addEventListener(
    'pointerdown',
    (event) => {
      const input = event.pointerType === 'touch' ? 'touch' : 'mouse';
      const previous = root.dataset.input;
      if (input === previous) return;
      root.dataset.input = input;
      onChange(input, previous);
    },
    { capture: true, passive: true },
  );
  return root.dataset.input ?? 'mouse';
}
