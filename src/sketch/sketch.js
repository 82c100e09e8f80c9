// The p5 sketch (WEBGL, instance mode). It only orchestrates: draw() advances playback, then
// shows each layer; pointer and key handlers delegate to the drag controller and the camera.
// The dense frames come from the store; draw() only reads them, and the line batches are
// rewritten only when the store's frames or overlays change.
import p5 from './p5.js';
import { createRollingMedian } from '../state/rollingMedian.js';
import { fromAxisAngleDegrees } from '../state/keyframes.js';
import { multiply } from '../math/rotation.js';
import { createKeyframeDrag } from './keyframeDrag.js';
import { createKeyframeLabels } from './keyframeLabels.js';
import { createLineLayer } from './lineLayer.js';
import { createPoseModels, drawPose } from './poseModel.js';
import { createSceneBatches, rebuildFrames, rebuildOverlays } from './sceneBatches.js';
import { createSceneCamera } from './sceneCamera.js';

const KEYFRAME_COLOR = [0.99, 0.49, 0.08];
const HOVER_COLOR = [1, 0.83, 0.23];
const SELECTED_COLOR = [0.91, 0.35, 0.05];
const OBJECT_COLOR = [0.66, 0.8, 0.95];
const BACKGROUND = [248, 249, 250];
/** World units an arrow key moves the selected keyframe; degrees Shift+arrow turns it. */
const NUDGE_STEP = 0.1;
const NUDGE_DEGREES = 5;
const HEIGHT = 540;

/**
 * Creates the sketch in `container` for `store`. Resolves, once p5's setup has run, to the
 * view handle: { canvas, screenPositionOf(i), stats, camera, dragMode, setDragMode, hovered }.
 */
export function createSketch(store, container) {
  return new Promise((resolve, reject) => {
    new p5((p) => {
      let camera;
      let drag;
      let lines;
      let batches;
      let geometryFor;
      let labels;
      let drawnFrames = -1;
      let drawnOverlays = -1;
      let dragMode = 'move';
      let orbiting = null;
      const drawTimes = createRollingMedian(60);
      const updateTimes = createRollingMedian(60);
      const canvasWidth = () => Math.max(320, Math.floor(container.clientWidth || 960));

      function pointerPosition(event) {
        const rect = p.canvas.getBoundingClientRect();
        return [event.clientX - rect.left, event.clientY - rect.top];
      }

      function updateCursor() {
        const c = drag.dragging
          ? 'grabbing'
          : orbiting
            ? 'move'
            : drag.hovered >= 0
              ? 'grab'
              : 'default';
        if (p.canvas.style.cursor !== c) p.canvas.style.cursor = c;
      }

      function handlePointerDown(event) {
        if (event.button !== 0) return;
        p.canvas.focus({ preventScroll: true });
        const [x, y] = pointerPosition(event);
        const mode = (dragMode === 'turn') !== event.shiftKey ? 'turn' : 'move';
        if (!drag.handlePress(x, y, mode)) orbiting = { x, y };
        p.canvas.setPointerCapture(event.pointerId);
        updateCursor();
        event.preventDefault();
      }

      function handlePointerMove(event) {
        const [x, y] = pointerPosition(event);
        if (drag.dragging) drag.handleDrag(x, y);
        else if (orbiting) {
          camera.orbitBy(x - orbiting.x, y - orbiting.y);
          orbiting = { x, y };
        } else drag.handleHover(x, y);
        updateCursor();
      }

      function handlePointerUp(event) {
        drag.stopDragging();
        orbiting = null;
        if (p.canvas.hasPointerCapture(event.pointerId))
          p.canvas.releasePointerCapture(event.pointerId);
        const [x, y] = pointerPosition(event);
        drag.handleHover(x, y);
        updateCursor();
      }

      function handleWheel(event) {
        event.preventDefault();
        camera.zoomBy(Math.exp(Math.max(-1, Math.min(1, event.deltaY * 0.0015))));
      }

      /** Arrow keys move the selected keyframe in the view plane; with Shift they turn it. */
      function handleKey(event) {
        const i = store.selected;
        const arrows = {
          ArrowLeft: [-1, 0],
          ArrowRight: [1, 0],
          ArrowUp: [0, 1],
          ArrowDown: [0, -1],
        };
        const step = arrows[event.key];
        if (!step || i < 0 || event.ctrlKey || event.metaKey || event.altKey) return;
        event.preventDefault();
        const { view } = camera.matrices;
        const right = [view[0], view[4], view[8]];
        const up = [view[1], view[5], view[9]];
        const kf = store.keyframes[i];
        try {
          if (event.shiftKey) {
            // Left/right turn about the camera's up axis, up/down about its right axis.
            const axis = step[0] !== 0 ? up : right;
            const Q = fromAxisAngleDegrees(axis, NUDGE_DEGREES * (step[0] || -step[1]));
            store.updateKeyframe(i, { rotation: Array.from(multiply(Q, kf.rotation)) });
          } else {
            const position = kf.position.map(
              (x, k) => x + NUDGE_STEP * (step[0] * right[k] + step[1] * up[k]),
            );
            store.updateKeyframe(i, { position });
          }
        } catch {
          // At the edge of the allowed region: the keyframe stays where it is.
        }
      }

      function refreshBatches() {
        if (store.framesVersion === drawnFrames && store.overlaysVersion === drawnOverlays) return;
        const t0 = performance.now();
        const computeMs = store.framesVersion !== drawnFrames ? store.lastComputeMs : 0;
        if (store.framesVersion !== drawnFrames) rebuildFrames(batches, store.frames, store.closed);
        if (store.overlaysVersion !== drawnOverlays) rebuildOverlays(batches, store.overlays);
        drawnFrames = store.framesVersion;
        drawnOverlays = store.overlaysVersion;
        updateTimes.add(computeMs + performance.now() - t0);
      }

      function drawKeyframes() {
        const keyframes = store.keyframes;
        keyframes.forEach((kf, i) => {
          const color =
            i === drag.hovered
              ? HOVER_COLOR
              : i === store.selected
                ? SELECTED_COLOR
                : KEYFRAME_COLOR;
          drawPose(
            p,
            geometryFor(color),
            kf.position,
            kf.rotation,
            i === store.selected ? 1.08 : 1,
          );
        });
      }

      function drawObjects() {
        const { positions, rotations } = store.frames;
        const k = store.frameIndex;
        drawPose(p, geometryFor(OBJECT_COLOR), positions[k], rotations[k]);
        for (const [, overlay] of store.overlays) {
          const n = overlay.frames.positions.length;
          const j = Math.min(n - 1, Math.round(store.time * (n - 1)));
          drawPose(
            p,
            geometryFor(overlay.color),
            overlay.frames.positions[j],
            overlay.frames.rotations[j],
            0.9,
          );
        }
      }

      p.setup = () => {
        try {
          p.createCanvas(canvasWidth(), HEIGHT, p.WEBGL);
          p.setAttributes({ antialias: true, version: 2 });
          p.pixelDensity(Math.min(2, window.devicePixelRatio || 1));
          camera = createSceneCamera(p);
          drag = createKeyframeDrag(store, camera, { isPickable: () => store.view.keyframes });
          lines = createLineLayer(p.drawingContext);
          batches = createSceneBatches();
          geometryFor = createPoseModels(p);
          labels = createKeyframeLabels(container);
          [KEYFRAME_COLOR, HOVER_COLOR, SELECTED_COLOR, OBJECT_COLOR].forEach(geometryFor);
          const canvas = p.canvas;
          canvas.tabIndex = 0;
          canvas.setAttribute('role', 'img');
          canvas.setAttribute(
            'aria-label',
            'Keyframes (orange), the interpolated path, its ghost frames and the moving object. ' +
              'Drag a keyframe to move it, Shift+drag to turn it, drag elsewhere to orbit. ' +
              'Arrow keys move the selected keyframe, Shift+arrows turn it.',
          );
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
          canvas.addEventListener('contextmenu', (event) => event.preventDefault());
        } catch (err) {
          reject(err);
          return;
        }
        resolve(handle);
      };

      p.windowResized = () => {
        const width = canvasWidth();
        if (width !== p.width) {
          p.resizeCanvas(width, HEIGHT);
          camera.update();
        }
      };

      p.draw = () => {
        if (!geometryFor) return;
        store.advance(p.deltaTime / 1000);
        refreshBatches();
        const t1 = performance.now();
        const view = store.view;
        p.background(...BACKGROUND);
        camera.update();
        p.ambientLight(120);
        p.directionalLight(255, 255, 255, 0.35, 0.5, -1);
        p.directionalLight(90, 90, 100, -0.5, -0.3, 0.6);
        const density = p.pixelDensity();
        const { viewProj } = camera.matrices;
        lines.draw(batches.grid, viewProj, density);
        if (view.path) lines.draw(batches.path, viewProj, density);
        if (view.ghosts) lines.draw(batches.ghosts, viewProj, density);
        lines.draw(batches.overlays, viewProj, density);
        if (view.keyframes) drawKeyframes();
        const labelKey = view.keyframes
          ? `${camera.matrices.version}:${store.framesVersion}:${store.selected}`
          : 'hidden';
        labels.update(
          labelKey,
          () =>
            view.keyframes ? store.keyframes.map((kf) => drag.screenPosition(kf.position)) : [],
          store.selected,
        );
        if (view.object) drawObjects();
        drawTimes.add(performance.now() - t1);
      };

      const handle = {
        get canvas() {
          return p.canvas;
        },
        /** Keyframe i's centre in CSS pixels relative to the canvas, { x, y }, or null. */
        screenPositionOf(i) {
          const kf = store.keyframes[i];
          if (!kf) throw new RangeError(`no keyframe ${i} (there are ${store.keyframeCount})`);
          const s = drag.screenPosition(kf.position);
          return s ? { x: s[0], y: s[1] } : null;
        },
        /** Medians over the last 60: { updateMs, drawMs, ghostStride }. */
        get stats() {
          return {
            updateMs: updateTimes.median(),
            drawMs: drawTimes.median(),
            computeMs: store.computeMs,
            ghostStride: batches.ghostStride,
            segments:
              batches.path.count +
              batches.ghosts.count +
              batches.overlays.count +
              batches.grid.count,
          };
        },
        get camera() {
          return camera.orbit;
        },
        get hovered() {
          return drag.hovered;
        },
        get dragMode() {
          return dragMode;
        },
        /** 'move' (Shift turns) or 'turn' (Shift moves). */
        setDragMode(mode) {
          if (mode !== 'move' && mode !== 'turn')
            throw new Error(`drag mode must be 'move' or 'turn'`);
          dragMode = mode;
        },
        /** The p5 instance, for console experiments. */
        p5: p,
      };
    }, container);
  });
}
