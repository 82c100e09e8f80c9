// The p5 sketch (WEBGL, instance mode). It only orchestrates: its animation loop (tick)
// advances playback and the camera and has p5 call draw() when the picture changed; draw()
// shows each layer. The loop rests while nothing moves: it runs while playing or while the
// layers get ready, and a change of the store, the camera, the size or the pointer wakes it. Pointer and key handlers delegate to the drag controller and the camera.
// The dense frames come from the store; draw() only reads them, and the line batches are
// rewritten only when the store's frames or overlays change.
import { loadP5 } from './p5.js';
import { createRollingMedian } from '../state/rollingMedian.js';
import { MESSAGES, refuse } from '../state/messages.js';
import { SKETCH } from '../styles/palette.js';
import { nextTask } from '../tasks.js';
import { attachCanvasInput } from './canvasInput.js';
import { canvasSizeFor } from './canvasSize.js';
import { createKeyframeDrag } from './keyframeDrag.js';
import { createKeyframeLabels } from './keyframeLabels.js';
import { createKeyframeMisses } from './keyframeMisses.js';
import { createLineLayer } from './lineLayer.js';
import { createMeshLayer } from './meshLayer.js';
import { writePoses } from './poseLayer.js';
import { buildPoseMesh } from './poseModel.js';
import {
  createSceneBatches,
  rebuildFrames,
  rebuildOverlays,
  updateFrames,
} from './sceneBatches.js';
import { createSceneCamera } from './sceneCamera.js';
import { attachTouchInput } from './touchInput.js';

/**
 * @typedef {import('./keyframeDrag.js').DragMode} DragMode
 * @typedef {object} SketchStats
 * @property {number} updateMs median of recompute + batch rewrite, ms
 * @property {number} drawMs median of draw(), ms
 * @property {number} computeMs the store's median recompute, ms
 * @property {number} fillMs median of the batch rewrite, ms
 * @property {number} ghostStride a ghost at every ghostStride-th frame
 * @property {number} draws pictures drawn so far
 * @property {number} frames animation frames the loop asked for so far
 * @property {number} segments line segments in the batches
 * @typedef {object} SketchView what the sketch adds to window.app (state/appHandle.js)
 * @property {HTMLCanvasElement} canvas
 * @property {(i: number) => { x: number, y: number } | null} screenPositionOf
 * @property {(point: import('./picking.js').Point3) => { x: number, y: number } | null} screenPositionOfPoint
 * @property {SketchStats} stats
 * @property {() => void} resetStats
 * @property {import('./orbitCamera.js').Orbit} camera
 * @property {(orbit: import('./orbitCamera.js').Orbit) => void} setCamera
 * @property {number} hovered
 * @property {DragMode} dragMode
 * @property {(mode: string) => void} setDragMode
 * @property {() => boolean} fitView
 * @property {Promise<void>} firstFrame resolves after the first draw()
 * @property {import('p5').default} p5 the p5 instance, for console experiments
 */

/**
 * The lights of the solid models (meshLayer.js): what p5's ambientLight(120) and these two
 * directionalLight() calls would give.
 */
const LIGHTS = {
  ambient: [120 / 255, 120 / 255, 120 / 255],
  directions: [
    [0.35, 0.5, -1],
    [-0.5, -0.3, 0.6],
  ],
  colors: [
    [1, 1, 1],
    [90 / 255, 90 / 255, 100 / 255],
  ],
};
/**
 * p5's WebGL context attributes (its setAttributes() reference) with antialiasing on, which p5
 * leaves off outside Safari; the line layer draws its own soft edges, the models need it.
 */
const CONTEXT_ATTRIBUTES = {
  alpha: true,
  depth: true,
  stencil: true,
  antialias: true,
  premultipliedAlpha: true,
  preserveDrawingBuffer: true,
};

/**
 * A canvas that already holds an antialiased WebGL2 context, for p5's createCanvas(…, canvas):
 * a canvas keeps the first context made on it, so p5's own getContext() gets this one. p5 2.4
 * offers no other way: setAttributes() before createCanvas() fails (the renderer is still
 * p5's 2D one) and after it makes the WebGL context a second time (a delay of the first frame,
 * docs/benchmarks.json: firstFrame.firstFrame). `gl` is null where the browser has no WebGL2.
 * The canvas is
 * `width` × `height` device pixels from the start: the size p5's createCanvas() gives it, so
 * that its drawing buffer (multisampled: colour, depth and stencil) is made once, not made at
 * the default 300 × 150 and made again there. Resized in createCanvas(), its first questions
 * to the GPU waited for that, a long task at 4× CPU with GPU compositing
 * (docs/benchmarks.json: longTasks.paused.longest).
 * @param {number} width
 * @param {number} height
 * @returns {{ canvas: HTMLCanvasElement, gl: WebGL2RenderingContext | null }}
 */
function antialiasedCanvas(width, height) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const gl = canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
  return { canvas, gl: /** @type {WebGL2RenderingContext | null} */ (gl) };
}

/**
 * Runs `make` (p5's createCanvas) with window.devicePixelRatio reading `density`, a whole
 * number. p5 2.4 makes its renderer at ceil(devicePixelRatio), and offers no way to choose
 * another density before createCanvas(); pixelDensity() after it sizes the canvas again, which
 * makes its multisampled drawing buffer again (a long task of the main thread at a fractional
 * devicePixelRatio such as Lighthouse's 1.75; a 3 brought to 2 is sized again too: see
 * docs/benchmarks.json: lighthouse). Where the property cannot be shadowed, `make` runs as it
 * is (the caller then sets the density with pixelDensity()).
 * @template T
 * @param {number} density
 * @param {() => T} make
 * @returns {T}
 */
function withDensity(density, make) {
  const own = Object.getOwnPropertyDescriptor(window, 'devicePixelRatio');
  if (Math.ceil(window.devicePixelRatio || 1) === density || !own?.configurable) return make();
  Object.defineProperty(window, 'devicePixelRatio', { configurable: true, get: () => density });
  try {
    return make();
  } finally {
    Object.defineProperty(window, 'devicePixelRatio', own);
  }
}

/**
 * The sketch's density at a device pixel ratio: p5's own (the ratio rounded up), but 2 at most
 * (a phone's 3 brought to 2).
 * @param {number} ratio
 */
const densityFor = (ratio) => Math.min(2, Math.ceil(ratio || 1));

/**
 * Calls `onChange` each time the device pixel ratio changes (the page zoomed, the window moved
 * to another screen).
 * @param {() => void} onChange
 */
function watchPixelRatio(onChange) {
  if (!window.matchMedia) return;
  const listen = () => {
    const query = window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    query.addEventListener(
      'change',
      () => {
        onChange();
        listen();
      },
      { once: true },
    );
  };
  listen();
}

/** A window height change smaller than this (a phone's address bar) keeps the canvas height. */
const HEIGHT_CHANGE_IGNORED = 120;

/**
 * Creates the sketch in `container` for `store`; `say(message, kind)` shows messages,
 * `onTouchMode(mode)` hears what a finger on a keyframe will do. Resolves, once p5's setup has
 * run, to the view handle: { canvas, screenPositionOf(i), stats, camera, dragMode, setDragMode,
 * hovered, fitView(), firstFrame (a promise), p5 }.
 * @param {import('../state/appHandle.js').Store} store
 * @param {HTMLElement} container
 * @param {{ say?: (text: string, kind?: string) => void,
 *   onTouchMode?: (mode: DragMode | null) => void }} [options]
 * @returns {Promise<SketchView>}
 */
export async function createSketch(store, container, { say, onTouchMode } = {}) {
  // The start goes in tasks of their own, none long on a slow phone (bench/longTasks.js): the
  // WebGL context; p5's instance; its canvas; the layers and input; the object's mesh. The
  // first picture waits for the layers' programs (glProgram.js). p5's modules are added first,
  // one a task (loadP5).
  const p5 = await loadP5();
  let windowHeight = window.innerHeight;
  const canvasSize = () => canvasSizeFor(container.clientWidth || 960, windowHeight);
  // The canvas is made at the density it keeps, p5's own (the device's, rounded up) but 2 at
  // most (a phone's 3 brought to 2), and p5's renderer is made at that density (withDensity).
  const first = canvasSize();
  const density = densityFor(window.devicePixelRatio);
  const { canvas, gl } = antialiasedCanvas(first.width * density, first.height * density);
  await nextTask();
  return new Promise((resolve, reject) => {
    new p5((p) => {
      // No p5 loading animation: p5 2.4 lays a 2D canvas the size of the sketch's over it
      // while setup() runs, and this setup() yields between tasks, so it would be drawn (a
      // full-canvas fill and p5's logo) and placed (a forced layout) at every frame until the
      // first picture. The page says itself what is not there yet.
      p.loadingAnimation();
      /** @type {import('./sceneCamera.js').SceneCamera} */
      let camera;
      /** @type {import('./keyframeDrag.js').KeyframeDrag} */
      let drag;
      /** @type {ReturnType<typeof createLineLayer>} */
      let lines;
      /** @type {import('./sceneBatches.js').SceneBatches} */
      let batches;
      /** @type {ReturnType<typeof createMeshLayer> | undefined} */
      let meshes;
      /** @type {Float32Array} */
      let instances = new Float32Array(0);
      /** @type {ReturnType<typeof createKeyframeLabels>} */
      let labels;
      /** @type {ReturnType<typeof createKeyframeMisses>} */
      let misses;
      let drawnFrames = -1;
      let drawnOverlays = -1;
      /** @type {DragMode} */
      let dragMode = 'move';
      const drawTimes = createRollingMedian(60);
      const updateTimes = createRollingMedian(60);
      const fillTimes = createRollingMedian(60);
      /** @type {(() => void) | null} */
      let resolveFirstFrame = null;
      /** @type {Promise<void>} */
      const firstFrame = new Promise((resolve) => (resolveFirstFrame = resolve));

      /** Frames every keyframe and the whole path; returns whether the camera changed. */
      function fitView() {
        const { positionData, count } = store.frames;
        return camera.fit(positionData, count);
      }

      /** Rewrites the line batches the store's frames or overlays changed since the last draw. */
      function refreshBatches() {
        if (store.framesVersion === drawnFrames && store.overlaysVersion === drawnOverlays) return;
        const t0 = performance.now();
        const computeMs = store.framesVersion !== drawnFrames ? store.lastComputeMs : 0;
        if (store.framesVersion !== drawnFrames) {
          // A drag changes a part of the path: only its segments are written and uploaded.
          const changed = drawnFrames >= 0 ? store.framesChangedSince(drawnFrames) : null;
          if (changed) updateFrames(batches, store.frames, store.closed, changed);
          else rebuildFrames(batches, store.frames, store.closed);
          misses.rebuild(store);
        }
        if (store.overlaysVersion !== drawnOverlays) rebuildOverlays(batches, store.overlays);
        drawnFrames = store.framesVersion;
        drawnOverlays = store.overlaysVersion;
        const fillMs = performance.now() - t0;
        fillTimes.add(fillMs);
        updateTimes.add(computeMs + fillMs);
      }

      p.setup = async () => {
        try {
          if (!gl) throw new Error('the sketch needs a WebGL2 context');
          await nextTask();
          const size = canvasSize();
          withDensity(density, () => p.createCanvas(size.width, size.height, p.WEBGL, canvas));
          // (p5 sizes its buffers again at every call: only where withDensity could not work.)
          if (p.pixelDensity() !== density) p.pixelDensity(density);
          await nextTask();
          camera = createSceneCamera(p, { onChange: wake });
          drag = createKeyframeDrag(store, camera, { isPickable: () => store.view.keyframes });
          lines = createLineLayer(gl);
          batches = createSceneBatches();
          labels = createKeyframeLabels(container);
          misses = createKeyframeMisses(container);
          canvas.tabIndex = 0;
          canvas.setAttribute('role', 'img');
          canvas.setAttribute(
            'aria-label',
            'Keyframes (orange), the interpolated path, its ghost frames and the moving object. ' +
              'Drag a keyframe to move it, Shift+drag (or a long press) to turn it, drag ' +
              'elsewhere to orbit, pinch or use the wheel to zoom, double-click the path to ' +
              'add a keyframe. [ and ] select a keyframe; arrow keys move it, Shift+arrows ' +
              'turn it; F fits the view.',
          );
          attachCanvasInput(canvas, { store, camera, drag, getDragMode: () => dragMode, say });
          attachTouchInput(canvas, {
            camera,
            drag,
            getDragMode: () => dragMode,
            onModeChange: onTouchMode,
          });
          fitView();
          new ResizeObserver(resize).observe(container);
          watchPixelRatio(followRatio);
          p.noLoop();
          store.subscribe(wake);
          // Hovering changes the picture (the hovered keyframe) without changing the store.
          for (const type of [
            'pointermove',
            'pointerdown',
            'pointerup',
            'pointerleave',
            'wheel',
            'keydown',
            'touchstart',
            'touchmove',
          ])
            // prettier-ignore
            canvas.addEventListener(type, wake, { passive: true });
          wake();
          // The object's mesh is built in a task of its own, not in p5's setup (a long task on
          // a slow phone, bench/longTasks.js); draw() draws nothing until it exists.
          setTimeout(() => {
            try {
              meshes = createMeshLayer(gl, buildPoseMesh());
              wake();
            } catch (err) {
              console.error(err);
              say?.(`The sketch could not build its object: ${err instanceof Error ? err.message : err}`, 'error'); // prettier-ignore
            }
          });
        } catch (err) {
          reject(err);
          return;
        }
        resolve(handle);
      };

      /**
       * Follows the device pixel ratio (a zoom, which also resizes the container, or another
       * screen): the canvas is sized again at the ratio's density when that changed.
       */
      function followRatio() {
        const next = densityFor(window.devicePixelRatio);
        if (next === p.pixelDensity()) return;
        p.pixelDensity(next);
        wake();
      }

      /** Follows the container's width and the window's height; refits unless the camera moved. */
      function resize() {
        wake();
        followRatio();
        if (Math.abs(window.innerHeight - windowHeight) >= HEIGHT_CHANGE_IGNORED)
          windowHeight = window.innerHeight;
        const { width, height } = canvasSize();
        if (width === p.width && height === p.height) return;
        p.resizeCanvas(width, height);
        if (camera.movedByUser) camera.update();
        else fitView();
      }
      p.windowResized = resize;

      /**
       * What the picture depends on. draw() repaints only when it changed: a paused, untouched
       * sketch costs no rendering (a phone's battery, a slow machine's other work), and the
       * canvas keeps showing the last picture.
       */
      let drawnKey = '';
      /** Pictures drawn since the start (stats.draws). */
      let drawCount = 0;
      /** @param {import('../state/appHandle.js').Store['view']} view */
      function pictureKey(view) {
        const { version } = camera.matrices;
        return (
          `${store.framesVersion}:${store.overlaysVersion}:${version}:${store.time}:` +
          `${store.selected}:${drag.hovered}:${view.path}${view.ghosts}${view.keyframes}` +
          `${view.object}:${p.width}x${p.height}@${p.pixelDensity()}`
        );
      }

      /**
       * Draws the line and mesh layers of the picture (after p5's background) into the bound
       * framebuffer.
       * @param {WebGL2RenderingContext} gl
       * @param {import('./meshLayer.js').MeshLayer} mesh
       */
      function drawLayers(gl, mesh) {
        const view = store.view;
        const density = p.pixelDensity();
        const { viewProj } = camera.matrices;
        lines.draw(batches.grid, viewProj, density);
        if (view.path) lines.draw(batches.path, viewProj, density);
        if (view.ghosts) lines.draw(batches.ghosts, viewProj, density);
        lines.draw(batches.overlays, viewProj, density);
        const poses = writePoses(instances, store, {
          hovered: drag.hovered,
          showKeyframes: view.keyframes,
          showObjects: view.object,
        });
        instances = poses.instances;
        mesh.draw(instances, poses.count, viewProj, LIGHTS);
        if (view.keyframes) misses.draw(lines, gl, viewProj, density);
      }

      /**
       * Draws the picture once into a 1 × 1 framebuffer of the canvas's kind (its samples,
       * colour and depth formats), a frame before the first picture. The GPU builds a
       * program's pipeline for a kind of target at its first draw there (SwiftShader here,
       * many phone drivers too); built meanwhile, it no longer holds up the first picture's
       * commit, which waits for the GPU (a long task at 4× CPU here,
       * docs/benchmarks.json: longTasks.paused.longest).
       * @param {WebGL2RenderingContext} gl
       * @param {import('./meshLayer.js').MeshLayer} mesh
       */
      function warmUp(gl, mesh) {
        const samples = gl.getParameter(gl.SAMPLES);
        const framebuffer = gl.createFramebuffer();
        const color = gl.createRenderbuffer();
        const depth = gl.createRenderbuffer();
        gl.bindRenderbuffer(gl.RENDERBUFFER, color);
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.RGBA8, 1, 1);
        gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH24_STENCIL8, 1, 1);
        gl.bindRenderbuffer(gl.RENDERBUFFER, null);
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, depth); // prettier-ignore
        const viewport = gl.getParameter(gl.VIEWPORT);
        gl.viewport(0, 0, 1, 1);
        refreshBatches();
        drawLayers(gl, mesh);
        gl.viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.deleteFramebuffer(framebuffer);
        gl.deleteRenderbuffer(color);
        gl.deleteRenderbuffer(depth);
      }

      /** 'compiling' → 'warming' (a frame) → 'ready', or 'broken' (a program failed) */
      let layers = 'compiling';
      /**
       * Whether the mesh exists and both layers' programs are linked and warmed up (the first
       * picture waits for them: glProgram.js, warmUp). A program that failed is reported
       * once; nothing is drawn.
       */
      function layersReady() {
        if (layers === 'ready') return true;
        if (layers === 'broken' || !meshes || !gl) return false;
        try {
          if (layers === 'warming') layers = 'ready';
          else if (lines.ready() && meshes.ready()) {
            warmUp(gl, meshes);
            layers = 'warming';
          }
        } catch (err) {
          layers = 'broken';
          console.error(err);
          say?.(`The sketch cannot draw: ${err instanceof Error ? err.message : err}`, 'error');
        }
        return layers === 'ready';
      }

      /**
       * The sketch's own animation loop (p5's is off): it advances playback and has p5 draw
       * only when the picture changed. p5 clears its depth buffer before every draw(), so even
       * an empty draw() makes the browser composite the canvas again (most of a slow
       * machine's time, far more than this loop's own). It asks
       * for the next frame only while something moves (`moving()`), so a paused, untouched
       * page asks for none (a phone's battery); `wake()` starts it again.
       */
      /** @type {number | null} */
      let lastTick = null;
      /** @type {number | null} */
      let pendingFrame = null;
      /** Frames asked for by the loop so far (stats.frames). */
      let frameCount = 0;
      /** Asks for the next frame of the loop, unless one is asked for already. */
      function wake() {
        if (pendingFrame !== null) return;
        frameCount++;
        pendingFrame = requestAnimationFrame(tick);
      }
      /** Whether the loop must go on: playing, the layers getting ready, a picture owed. */
      function moving() {
        if (store.playing) return true;
        if (layers === 'broken') return false;
        return layers !== 'ready' || pictureKey(store.view) !== drawnKey;
      }
      /** @param {DOMHighResTimeStamp} now */
      function tick(now) {
        pendingFrame = null;
        // After a rest the clock starts again from here (no jump by the time it rested).
        const dt = lastTick === null ? 0 : (now - lastTick) / 1000;
        lastTick = now;
        store.advance(dt);
        camera.update();
        // (Until the layers can draw, p5 is not asked to: each redraw shows the canvas again.)
        if (layersReady() && pictureKey(store.view) !== drawnKey) p.redraw();
        if (moving()) wake();
        else lastTick = null;
      }

      p.draw = () => {
        if (!layersReady() || !meshes || !gl) return;
        const view = store.view;
        camera.update();
        const key = pictureKey(view);
        if (key === drawnKey) return;
        drawnKey = key;
        refreshBatches();
        const t1 = performance.now();
        p.background(SKETCH.canvas);
        drawLayers(gl, meshes);
        const labelKey = view.keyframes
          ? `${camera.matrices.version}:${store.framesVersion}:${store.selected}`
          : 'hidden';
        labels.update(
          labelKey,
          () =>
            view.keyframes ? store.keyframes.map((kf) => drag.screenPosition(kf.position)) : [],
          store.selected,
        );
        misses.place(labelKey, (point) => drag.screenPosition(point), view.keyframes);
        drawTimes.add(performance.now() - t1);
        drawCount++;
        if (resolveFirstFrame) {
          performance.mark('first-sketch-frame');
          resolveFirstFrame();
          resolveFirstFrame = null;
        }
      };

      const handle = {
        /** The canvas p5 draws on. */
        get canvas() {
          return canvas;
        },
        /**
         * Keyframe i's centre in CSS pixels relative to the canvas, { x, y }, or null.
         * @param {number} i
         */
        screenPositionOf(i) {
          const kf = store.keyframes[i];
          if (!kf) throw new RangeError(`no keyframe ${i} (there are ${store.keyframeCount})`);
          const s = drag.screenPosition(kf.position);
          return s ? { x: s[0], y: s[1] } : null;
        },
        /**
         * World point [x, y, z] in CSS pixels relative to the canvas, { x, y }, or null.
         * @param {import('./picking.js').Point3} point
         */
        screenPositionOfPoint(point) {
          const s = drag.screenPosition(point);
          return s ? { x: s[0], y: s[1] } : null;
        },
        /** Medians over the last 60 ({ updateMs, drawMs, computeMs, fillMs }), ghostStride, segments, and the pictures drawn so far (draws). */
        get stats() {
          return {
            updateMs: updateTimes.median(),
            drawMs: drawTimes.median(),
            computeMs: store.computeMs,
            fillMs: fillTimes.median(),
            ghostStride: batches.ghostStride,
            draws: drawCount,
            frames: frameCount,
            segments:
              batches.path.count +
              batches.ghosts.count +
              batches.overlays.count +
              batches.grid.count,
          };
        },
        /** Forgets the timings behind `stats` (for benchmarks). */
        resetStats() {
          drawTimes.clear();
          updateTimes.clear();
          fillTimes.clear();
          store.clearComputeTimes();
        },
        /** A copy of the camera's orbit: { yaw, pitch, distance, target }. */
        get camera() {
          return camera.orbit;
        },
        /**
         * Puts the camera at an orbit as `camera` gives it (console experiments, tests).
         * @param {import('./orbitCamera.js').Orbit} orbit
         */
        setCamera(orbit) {
          camera.set(orbit);
        },
        /** The keyframe under the pointer, or −1. */
        get hovered() {
          return drag.hovered;
        },
        /** What dragging a keyframe does: 'move' or 'turn'. */
        get dragMode() {
          return dragMode;
        },
        /**
         * 'move' (Shift turns) or 'turn' (Shift moves).
         * @param {string} mode
         */
        setDragMode(mode) {
          if (mode !== 'move' && mode !== 'turn') refuse(MESSAGES.dragMode(mode));
          dragMode = mode;
        },
        fitView,
        /** Resolves after the first draw(). */
        firstFrame,
        /** The p5 instance, for console experiments. */
        p5: p,
      };
    }, container);
  });
}
