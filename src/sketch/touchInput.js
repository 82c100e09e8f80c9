// Touch input on the canvas (pointer events of pointerType 'touch'; the mouse and pen stay
// with canvasInput.js). One finger on a keyframe drags it, one finger on empty space orbits,
// two fingers pinch to zoom and move together to pan. A long press on a keyframe, or the
// "Dragging turns keyframes" toggle, turns the keyframe instead of moving it.

/** CSS pixels a finger may wander before a press on a keyframe becomes a drag. */
export const TOUCH_SLOP = 8;
/** Milliseconds a finger must rest on a keyframe for the drag to turn it. */
export const LONG_PRESS_MS = 450;

/** @typedef {import('./keyframeDrag.js').DragMode} DragMode */

/**
 * Listens on `canvas` for touches. `getDragMode()` is 'move' or 'turn'; `onModeChange(mode)`
 * reports the pending touch's mode ('move', 'turn', or null when no keyframe is held), so the
 * page can say what the finger will do.
 * @param {HTMLCanvasElement} canvas
 * @param {{ camera: import('./sceneCamera.js').SceneCamera,
 *   drag: import('./keyframeDrag.js').KeyframeDrag, getDragMode: () => DragMode,
 *   onModeChange?: (mode: DragMode | null) => void }} parts
 */
export function attachTouchInput(canvas, { camera, drag, getDragMode, onModeChange }) {
  /** @type {Map<number, number[]>} Active touches: pointerId → [x, y] in canvas CSS pixels. */
  const touches = new Map();
  /**
   * One finger: on a keyframe (its mode, whether the drag started, when it came down, the
   * long press's timer) or orbiting.
   * @type {{ kind: 'keyframe', start: number[], last: number[], mode: DragMode,
   *   started: boolean, downAt: number, timer: number }
   *   | { kind: 'orbit', start: number[], last: number[] } | null}
   */
  let single = null;
  /** @type {{ distance: number, mid: number[] } | null} Two fingers: the previous move's. */
  let pinch = null;

  /** @param {PointerEvent} event */
  const positionOf = (event) => {
    const rect = canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  };

  /** @param {DragMode | null} mode */
  function setMode(mode) {
    canvas.dataset.touchMode = mode ?? '';
    onModeChange?.(mode);
  }

  function endSingle() {
    if (!single) return;
    if (single.kind === 'keyframe') {
      clearTimeout(single.timer);
      if (single.started) drag.stopDragging();
    }
    single = null;
    setMode(null);
  }

  function pinchState() {
    const [a, b] = [...touches.values()];
    return {
      distance: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])),
      mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2],
    };
  }

  /** @param {PointerEvent} event */
  function handleDown(event) {
    if (event.pointerType !== 'touch') return;
    event.preventDefault();
    canvas.setPointerCapture?.(event.pointerId);
    const at = positionOf(event);
    touches.set(event.pointerId, at);
    if (touches.size === 1) {
      const index = drag.keyframeAt(at[0], at[1]);
      if (index >= 0) {
        const mode = getDragMode();
        const downAt = event.timeStamp;
        const press = { kind: /** @type {const} */ ('keyframe'), start: at, last: at, mode };
        single = { ...press, started: false, downAt, timer: 0 };
        // A finger that rests on the keyframe turns it; one that moves at once moves it. The
        // timer only tells the person; the drag decides from the events' own times, so a busy
        // page that is late with its timers cannot change what a quick drag does.
        if (mode === 'move') {
          single.timer = setTimeout(() => {
            if (single?.kind === 'keyframe' && !single.started) setMode('turn');
          }, LONG_PRESS_MS);
        }
        setMode(mode);
      } else {
        single = { kind: 'orbit', start: at, last: at };
      }
      return;
    }
    // A second finger ends whatever the first one did and starts a pinch.
    endSingle();
    if (touches.size === 2) pinch = pinchState();
  }

  /** @param {PointerEvent} event */
  function handleMove(event) {
    if (event.pointerType !== 'touch' || !touches.has(event.pointerId)) return;
    event.preventDefault();
    const at = positionOf(event);
    touches.set(event.pointerId, at);
    if (pinch && touches.size === 2) {
      const next = pinchState();
      camera.zoomBy(pinch.distance / next.distance);
      camera.panBy(next.mid[0] - pinch.mid[0], next.mid[1] - pinch.mid[1]);
      pinch = next;
      return;
    }
    if (!single) return;
    if (single.kind === 'orbit') {
      camera.orbitBy(at[0] - single.last[0], at[1] - single.last[1]);
      single.last = at;
      return;
    }
    if (!single.started) {
      const moved = Math.hypot(at[0] - single.start[0], at[1] - single.start[1]);
      if (moved < TOUCH_SLOP) return;
      clearTimeout(single.timer);
      if (single.mode === 'move' && event.timeStamp - single.downAt >= LONG_PRESS_MS) {
        single.mode = 'turn';
      }
      setMode(single.mode);
      // Grab at the first touch point, so the keyframe keeps its offset under the finger.
      single.started = drag.handlePress(single.start[0], single.start[1], single.mode);
      if (!single.started) {
        single = { kind: 'orbit', start: at, last: at };
        setMode(null);
        return;
      }
    }
    drag.handleDrag(at[0], at[1]);
  }

  /** @param {PointerEvent} event */
  function handleUp(event) {
    if (event.pointerType !== 'touch' || !touches.has(event.pointerId)) return;
    touches.delete(event.pointerId);
    if (canvas.hasPointerCapture?.(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
    if (touches.size < 2) pinch = null;
    if (touches.size > 0) return;
    // A tap on a keyframe selects it, as a click does (an empty gesture: no undo step).
    if (single?.kind === 'keyframe' && !single.started) {
      if (drag.handlePress(single.start[0], single.start[1], single.mode)) single.started = true;
    }
    // A finger left over from a pinch did nothing until it was lifted (no sudden orbit).
    endSingle();
  }

  // A finger moving on the canvas is the sketch's alone: the browser makes no scroll or fling
  // of it (touch-action: none prevents the scroll, but a quick flick still started an unseen
  // fling, and the next tap anywhere on the page went to stopping it instead of clicking).
  canvas.addEventListener('touchmove', (event) => event.preventDefault(), { passive: false });
  canvas.addEventListener('pointerdown', handleDown);
  canvas.addEventListener('pointermove', handleMove);
  canvas.addEventListener('pointerup', handleUp);
  canvas.addEventListener('pointercancel', handleUp);
  return {
    /** Whether a finger is on the canvas. */
    get active() {
      return touches.size > 0;
    },
  };
}
