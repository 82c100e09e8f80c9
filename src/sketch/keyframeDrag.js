// Dragging keyframes, after The Nature of Code's attractor: handlePress grabs the keyframe
// under the pointer, handleDrag moves it in the plane facing the camera (or turns it with a
// trackball about its centre), stopDragging ends the gesture, which is one undo step.
import {
  intersectRayPlane,
  pickNearest,
  projectToScreen,
  screenRay,
  trackballRotation,
  trackballVector,
  viewDirection,
} from './picking.js';
import { multiply } from '../math/rotation.js';

/**
 * @typedef {import('./picking.js').Point3} Point3
 * @typedef {'move' | 'turn'} DragMode
 * @typedef {ReturnType<typeof createKeyframeDrag>} KeyframeDrag
 */

/** Smallest pick radius around a keyframe's centre, CSS pixels. */
const MIN_PICK_RADIUS = 14;
/** World radius of a keyframe for picking (about half the plane's length). */
const PICK_WORLD_RADIUS = 0.7;
/** Radius of the trackball used to turn a keyframe, CSS pixels. */
const TRACKBALL_RADIUS = 90;

/**
 * Creates the drag controller for `store` seen through `camera` (sceneCamera).
 * `isPickable()` says whether keyframes can be grabbed (they are hidden otherwise).
 * @param {import('../state/appHandle.js').Store} store
 * @param {import('./sceneCamera.js').SceneCamera} camera
 * @param {{ isPickable?: () => boolean }} [options]
 */
export function createKeyframeDrag(store, camera, { isPickable = () => true } = {}) {
  /**
   * @type {{ mode: DragMode, index: number, normal: number[], dragOffset: number[],
   *   startRotation: import('../math/types.js').Mat3, centre: ArrayLike<number>,
   *   startVector: number[] } | null}
   */
  let dragging = null;
  let hovered = -1;

  /**
   * Keyframe i's centre in CSS pixels, [x, y, depth], or null when behind the camera.
   * @param {ArrayLike<number>} position
   */
  function screenPosition(position) {
    const { viewProj, width, height } = camera.matrices;
    return projectToScreen(viewProj, position, width, height, [0, 0, 0]);
  }

  /**
   * The pick radius, CSS pixels, of a keyframe at `position` drawn at `centre`.
   * @param {ArrayLike<number>} position
   * @param {ArrayLike<number> | null} centre
   */
  function pickRadius(position, centre) {
    if (!centre) return 0;
    const { view } = camera.matrices;
    // Camera right in world space: the first row of the view rotation.
    const right = [view[0], view[4], view[8]];
    const edge = Array.from(position, (x, k) => x + PICK_WORLD_RADIUS * right[k]);
    const e = screenPosition(edge);
    return e ? Math.max(MIN_PICK_RADIUS, Math.hypot(e[0] - centre[0], e[1] - centre[1])) : 0;
  }

  /**
   * Index of the keyframe under CSS pixel (x, y), or −1.
   * @param {number} x
   * @param {number} y
   */
  function keyframeAt(x, y) {
    if (!isPickable()) return -1;
    const keyframes = store.keyframes;
    const centres = keyframes.map((kf) => screenPosition(kf.position));
    const radii = keyframes.map((kf, i) => pickRadius(kf.position, centres[i]));
    return pickNearest(centres, x, y, radii);
  }

  return {
    get dragging() {
      return dragging !== null;
    },
    get mode() {
      return dragging?.mode ?? null;
    },
    get hovered() {
      return hovered;
    },
    keyframeAt,
    screenPosition,

    /**
     * Updates the hovered keyframe for a pointer at (x, y); returns its index or −1.
     * @param {number} x
     * @param {number} y
     */
    handleHover(x, y) {
      hovered = dragging ? dragging.index : keyframeAt(x, y);
      return hovered;
    },
    /** Forgets the hovered keyframe unless one is being dragged. */
    clearHover() {
      if (!dragging) hovered = -1;
    },

    /**
     * Grabs the keyframe under (x, y), if any, to move it (mode 'move') or turn it ('turn').
     * Returns true when a keyframe was grabbed (the camera must then stay still).
     * @param {number} x
     * @param {number} y
     * @param {DragMode} mode
     */
    handlePress(x, y, mode) {
      const index = keyframeAt(x, y);
      if (index < 0) return false;
      const kf = store.keyframes[index];
      const normal = viewDirection(camera.matrices.view);
      const ray = screenRay(
        camera.matrices.inverse,
        x,
        y,
        camera.matrices.width,
        camera.matrices.height,
      );
      const hit = intersectRayPlane(ray, kf.position, normal) ?? kf.position;
      const centre = screenPosition(kf.position);
      if (!centre) return false;
      dragging = {
        mode,
        index,
        normal,
        dragOffset: Array.from(kf.position, (v, k) => v - hit[k]),
        startRotation: kf.rotation,
        centre,
        startVector: trackballVector(x, y, centre[0], centre[1], TRACKBALL_RADIUS),
      };
      hovered = index;
      store.select(index);
      store.beginGesture();
      return true;
    },

    /**
     * Moves or turns the grabbed keyframe for the pointer now at (x, y).
     * @param {number} x
     * @param {number} y
     */
    handleDrag(x, y) {
      if (!dragging) return;
      // The store dropped the gesture (another tab's change replaced the keyframes; undo):
      // the grabbed keyframe may be gone, so the drag ends here.
      if (!store.inGesture) {
        dragging = null;
        return;
      }
      const { index, mode } = dragging;
      if (mode === 'turn') {
        const { centre, startVector, startRotation } = dragging;
        const v = trackballVector(x, y, centre[0], centre[1], TRACKBALL_RADIUS);
        const Q = trackballRotation(startVector, v, camera.matrices.view);
        store.updateKeyframe(index, { rotation: Array.from(multiply(Q, startRotation)) });
        return;
      }
      const { matrices } = camera;
      const ray = screenRay(matrices.inverse, x, y, matrices.width, matrices.height);
      const kf = store.keyframes[index];
      const hit = intersectRayPlane(ray, kf.position, dragging.normal);
      if (!hit) return;
      const { dragOffset } = dragging;
      const position = hit.map((v, k) => v + dragOffset[k]);
      try {
        store.updateKeyframe(index, { position });
      } catch {
        // Beyond the allowed region (far off into the distance): keep the last position.
      }
    },

    /** Ends the drag (one undo step for the whole gesture). */
    stopDragging() {
      if (!dragging) return;
      dragging = null;
      store.endGesture();
    },
  };
}
