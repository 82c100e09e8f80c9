// window.app, the handle for the console and the browser tests: the API README.md and
// docs/ARCHITECTURE.md document. src/main.js assigns the real handle (state/appHandle.js) to
// window.app, so tsc checks that handle against this declaration.
/// <reference types="vite/client" />
import type { Frames } from './math/path.js';
import type { Keyframe } from './math/types.js';
import type { Snapshot } from './state/snapshot.js';
import type { KeyframeDistances } from './state/derived.js';
import type { Orbit } from './sketch/orbitCamera.js';
import type { SketchStats } from './sketch/sketch.js';

/** What one change of state was: app.subscribe's callbacks hear it ('gesture': a drag ended). */
export interface Change {
  kind: 'keyframes' | 'settings' | 'view' | 'playback' | 'gesture';
}

/** A keyframe as setKeyframes takes it: a rotation matrix (column-major) or φ = θu. */
export type KeyframeInput =
  | { position: ArrayLike<number>; rotation: ArrayLike<number> }
  | { position: ArrayLike<number>; phi: ArrayLike<number> };

/** Frames for setOverlay: equal lists of positions [x, y, z] and matrices (9 numbers). */
export interface OverlayFrames {
  positions: ArrayLike<number>[];
  rotations: ArrayLike<number>[];
}

/** The layers the sketch shows. */
export interface View {
  keyframes: boolean;
  ghosts: boolean;
  path: boolean;
  object: boolean;
}

export interface PoseApp {
  // The state, read (keyframes and snapshots as copies).
  readonly keyframes: Keyframe[];
  readonly keyframeCount: number;
  readonly frames: Frames;
  readonly scheme: string;
  readonly levels: number;
  readonly closed: boolean;
  readonly compare: string | null;
  readonly view: View;
  readonly selected: number;
  readonly time: number;
  readonly frameIndex: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly loop: boolean;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  readonly inGesture: boolean;
  readonly presets: { id: string; label: string; note: string; closed?: boolean }[];
  readonly overlays: [unknown, unknown][];
  readonly framesVersion: number;
  readonly overlaysVersion: number;
  readonly keyframeDistances: KeyframeDistances | null;
  framesOf(scheme: string, levels?: number): Frames;

  // Changes: each validates and throws an InputError with a sentence, changing nothing.
  setScheme(id: string): unknown;
  setLevels(n: number): unknown;
  setCompare(id: string | null): unknown;
  setClosed(closed: boolean): unknown;
  setView(layer: keyof View, shown: boolean): unknown;
  setKeyframes(keyframes: KeyframeInput[]): unknown;
  select(i: number): unknown;
  updateKeyframe(
    i: number,
    change: { position?: ArrayLike<number>; rotation?: ArrayLike<number>; phi?: ArrayLike<number> },
  ): unknown;
  insertKeyframe(
    after?: number,
    keyframe?: { position: ArrayLike<number>; rotation: ArrayLike<number> },
  ): unknown;
  deleteKeyframe(i?: number): unknown;
  loadPreset(id: string): unknown;
  undo(): boolean;
  redo(): boolean;
  beginGesture(): unknown;
  endGesture(): unknown;
  play(): unknown;
  pause(): unknown;
  setSpeed(speed: number): unknown;
  setLoop(loop: boolean): unknown;
  setTime(t: number): unknown;
  setOverlay(
    id: string,
    frames: OverlayFrames | null,
    options?: { color?: string | number[]; label?: string; closed?: boolean },
  ): unknown;
  getSnapshot(): Snapshot;
  loadSnapshot(snapshot: unknown): unknown;
  restoreSnapshot(snapshot: unknown): unknown;
  subscribe(fn: (app: object, change: Change) => void): () => unknown;

  // What the sketch adds.
  readonly canvas: HTMLCanvasElement | null;
  readonly stats: SketchStats | object;
  readonly camera: Orbit | object | null;
  readonly hovered: number;
  readonly dragMode: string;
  readonly p5: object | null;
  screenPositionOf(i: number): { x: number; y: number } | null;
  screenPositionOfPoint(point: ArrayLike<number>): { x: number; y: number } | null;
  setDragMode(mode: 'move' | 'turn'): unknown;
  setCamera(orbit: Orbit): unknown;
  fitView(): unknown;
  resetStats(): unknown;
}

declare global {
  interface Window {
    /** The page's handle (src/main.js): see PoseApp. */
    app: PoseApp;
  }
}
