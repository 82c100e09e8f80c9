// Pointer, wheel and key input on the canvas. The handlers only delegate: a press on a
// keyframe starts a drag (the camera stays still), a press elsewhere orbits, the wheel zooms,
// a double-click on the path adds a keyframe there,
// [ and ] select the previous or next keyframe, arrow keys nudge the selected one.
import { nearestRotation } from '../math/rotation.js';
import { nudge } from './keyNudge.js';

/** @typedef {import('./keyframeDrag.js').DragMode} DragMode */
import { intervalOfFrame, nearestFrameOnScreen } from './pathPick.js';

/** Radians of zoom per wheel pixel (as a factor exp(deltaY · ZOOM_RATE)). */
const ZOOM_RATE = 0.0015;
/** How near the path (CSS pixels) a double-click must be to add a keyframe there. */
const PATH_PICK_RADIUS = 10;

/**
 * Listens on `canvas`. `getDragMode()` is 'move' or 'turn' (Shift swaps them).
 * Returns { get orbiting } for the cursor.
 * @param {HTMLCanvasElement} canvas
 * @param {{ store: import('../state/appHandle.js').Store,
 *   camera: import('./sceneCamera.js').SceneCamera,
 *   drag: import('./keyframeDrag.js').KeyframeDrag, getDragMode: () => DragMode,
 *   say?: (text: string, kind?: string) => void }} parts
 */
export function attachCanvasInput(canvas, { store, camera, drag, getDragMode, say }) {
  /** @type {{ x: number, y: number } | null} */
  let orbiting = null;

  /**
   * @param {MouseEvent} event
   * @returns {[number, number]}
   */
  const pointerPosition = (event) => {
    const rect = canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  };

  function updateCursor() {
    let cursor = 'default';
    if (drag.dragging) cursor = 'grabbing';
    else if (orbiting) cursor = 'move';
    else if (drag.hovered >= 0) cursor = 'grab';
    if (canvas.style.cursor !== cursor) canvas.style.cursor = cursor;
  }

  // Touches are handled by touchInput.js (drag, orbit, pinch, long press).
  /** @param {PointerEvent} event */
  const isTouch = (event) => event.pointerType === 'touch';

  /** @param {PointerEvent} event */
  function handlePointerDown(event) {
    if (event.button !== 0 || isTouch(event)) return;
    canvas.focus({ preventScroll: true });
    const [x, y] = pointerPosition(event);
    const mode = (getDragMode() === 'turn') !== event.shiftKey ? 'turn' : 'move';
    if (!drag.handlePress(x, y, mode)) orbiting = { x, y };
    canvas.setPointerCapture(event.pointerId);
    updateCursor();
    event.preventDefault();
  }

  /** @param {PointerEvent} event */
  function handlePointerMove(event) {
    if (isTouch(event)) return;
    const [x, y] = pointerPosition(event);
    if (drag.dragging) drag.handleDrag(x, y);
    else if (orbiting) {
      camera.orbitBy(x - orbiting.x, y - orbiting.y);
      orbiting = { x, y };
    } else drag.handleHover(x, y);
    updateCursor();
  }

  /** @param {PointerEvent} event */
  function handlePointerUp(event) {
    if (isTouch(event)) return;
    drag.stopDragging();
    orbiting = null;
    if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
    drag.handleHover(...pointerPosition(event));
    updateCursor();
  }

  /** @param {WheelEvent} event */
  function handleWheel(event) {
    event.preventDefault();
    camera.zoomBy(Math.exp(Math.max(-1, Math.min(1, event.deltaY * ZOOM_RATE))));
  }

  /**
   * A double-click on the path inserts a keyframe there, in the interval it falls in.
   * @param {MouseEvent} event
   */
  function handleDoubleClick(event) {
    const [x, y] = pointerPosition(event);
    if (drag.keyframeAt(x, y) >= 0) return;
    const { viewProj, width, height } = camera.matrices;
    const { positions, rotations } = store.frames;
    const k = nearestFrameOnScreen(positions, viewProj, width, height, x, y, PATH_PICK_RADIUS);
    if (k < 0) return;
    const after = Math.min(intervalOfFrame(k, store.levels), store.keyframeCount - 1);
    try {
      // Direct-R frames are not rotations; the new keyframe takes the nearest rotation.
      const rotation = Array.from(nearestRotation(rotations[k]));
      store.insertKeyframe(after, { position: Array.from(positions[k]), rotation });
      say?.(`Added keyframe ${after + 2} on the path.`);
    } catch (err) {
      say?.(err instanceof Error ? err.message : String(err), 'error');
    }
  }

  /** @param {KeyboardEvent} event */
  function handleKey(event) {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    if (event.key === '[' || event.key === ']') {
      // Select the previous / next keyframe, wrapping around.
      const n = store.keyframeCount;
      const from = store.selected < 0 ? 0 : store.selected;
      store.select((from + (event.key === ']' ? 1 : n - 1)) % n);
      event.preventDefault();
      return;
    }
    const i = store.selected;
    if (i < 0) return;
    const change = nudge(store.keyframes[i], event.key, event.shiftKey, camera.matrices.view);
    if (!change) return;
    event.preventDefault();
    try {
      store.updateKeyframe(i, change);
    } catch {
      // At the edge of the allowed region: the keyframe stays where it is.
    }
  }

  canvas.addEventListener('pointerdown', handlePointerDown);
  canvas.addEventListener('pointermove', handlePointerMove);
  canvas.addEventListener('pointerup', handlePointerUp);
  canvas.addEventListener('pointercancel', handlePointerUp);
  canvas.addEventListener('pointerleave', () => {
    drag.clearHover();
    updateCursor();
  });
  canvas.addEventListener('wheel', handleWheel, { passive: false });
  canvas.addEventListener('keydown', handleKey);
  canvas.addEventListener('dblclick', handleDoubleClick);
  canvas.addEventListener('contextmenu', (event) => event.preventDefault());
  return {
    get orbiting() {
      return orbiting !== null;
    },
  };
}
