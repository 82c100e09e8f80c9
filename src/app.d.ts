// window.app, the handle for the console and the browser tests: the API README.md and
// docs/ARCHITECTURE.md document. src/main.js assigns the real handle (state/appHandle.js) to
// window.app, so tsc checks that handle against this declaration.
/// <reference types="vite/client" />
import type { Frames } from './math/path.js';
import type { Keyframe } from './math/types.js';
import type { Snapshot } from './state/snapshot.js';
import type { Diagnostics, KeyframeDistances } from './state/derived.js';
import type { keyframeDetours } from './math/diagnostics.js';

/** What keyframeDetours says of two consecutive keyframes. */
export type KeyframeDetour = ReturnType<typeof keyframeDetours>[number];
import type { Orbit } from './sketch/orbitCamera.js';
import type { SketchStats } from './sketch/sketch.js';
import type { DragMode } from './sketch/keyframeDrag.js';
import type p5 from 'p5';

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

/**
 * An overlay as the store keeps it (app.overlays), checked by src/state/overlays.js: its
 * frames as given (densify's frames also carry their flat arrays), [r, g, b] in 0..1.
 */
export interface Overlay {
  frames: OverlayFrames & { positionData?: Float64Array; rotationData?: Float64Array };
  color: number[];
  label: string;
  closed: boolean;
}

/** The layers the sketch shows (app.view, app.setView). */
export interface Layers {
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
  readonly view: Layers;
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
  readonly overlays: [string, Overlay][];
  readonly framesVersion: number;
  readonly overlaysVersion: number;
  readonly keyframeDistances: KeyframeDistances | null;
  framesOf(scheme: string, levels?: number): Frames;
  /** The diagnostics (src/math/diagnostics.js) of framesOf(scheme), the shown scheme by default. */
  diagnosticsOf(scheme?: string): Diagnostics;
  /** For each two consecutive keyframes, whether φ takes the long way there. */
  readonly keyframeDetours: KeyframeDetour[];

  // Changes: each validates and throws an InputError with a sentence, changing nothing; none
  // returns a value but undo and redo (whether anything changed).
  setScheme(id: string): void;
  setLevels(n: number): void;
  setCompare(id: string | null): void;
  setClosed(closed: boolean): void;
  setView(layer: keyof Layers, shown: boolean): void;
  setKeyframes(keyframes: KeyframeInput[]): void;
  select(i: number): void;
  updateKeyframe(
    i: number,
    change: { position?: ArrayLike<number>; rotation?: ArrayLike<number>; phi?: ArrayLike<number> },
  ): void;
  insertKeyframe(
    after?: number,
    keyframe?: { position: ArrayLike<number>; rotation: ArrayLike<number> },
  ): void;
  deleteKeyframe(i?: number): void;
  loadPreset(id: string): void;
  undo(): boolean;
  redo(): boolean;
  beginGesture(): void;
  endGesture(): void;
  play(): void;
  pause(): void;
  setSpeed(speed: number): void;
  setLoop(loop: boolean): void;
  setTime(t: number): void;
  setOverlay(
    id: string,
    frames: OverlayFrames | null,
    options?: { color?: string | number[]; label?: string; closed?: boolean },
  ): void;
  getSnapshot(): Snapshot;
  loadSnapshot(snapshot: unknown): void;
  restoreSnapshot(snapshot: unknown): void;
  /** `fn(app, change)` after every change; `app` is this handle (the bare store before main.js binds it). */
  subscribe(fn: (app: object, change: Change) => void): () => boolean;

  // What the sketch adds.
  readonly canvas: HTMLCanvasElement;
  readonly stats: SketchStats;
  /** A copy of the orbit. */
  readonly camera: Orbit;
  readonly hovered: number;
  readonly dragMode: DragMode;
  /** The p5 instance, for console experiments. */
  readonly p5: p5;
  screenPositionOf(i: number): { x: number; y: number } | null;
  screenPositionOfPoint(point: ArrayLike<number>): { x: number; y: number } | null;
  setDragMode(mode: DragMode): void;
  setCamera(orbit: Orbit): void;
  /** Frames every keyframe and the whole path; returns whether the camera moved. */
  fitView(): boolean;
  resetStats(): void;
}

declare global {
  interface Window {
    /** The page's handle (src/main.js): see PoseApp. */
    app: PoseApp;
  }
}
