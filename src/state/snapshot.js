// Snapshots: a JSON-able record of everything the user set, for saving and sharing. The one
// check of a setup, whether it comes from a link, a file, this browser's storage or the
// console: the same mistake gets the same message wherever it is caught.
import { validateKeyframes } from './keyframes.js';
import { MESSAGES, refuse } from './messages.js';
import { isPlainObject } from './objects.js';
import { validateLevels } from '../math/path.js';
import { validateScheme } from '../math/schemes.js';
import { validateBoolean, validateLayer, validateSpeed } from './settings.js';

/**
 * What the user set, as saved and shared (docs/ARCHITECTURE.md).
 * @typedef {{ version?: number, keyframes: import('../math/types.js').Keyframe[], scheme: string,
 *   levels: number, closed: boolean, compare: string | null, view: import('../app.js').Layers,
 *   speed: number, loop: boolean }} Snapshot
 * @typedef {Omit<Snapshot, 'version' | 'keyframes'>} SnapshotDefaults a value for each field
 *   but the keyframes
 * @typedef {Partial<Omit<Snapshot, 'view'>> & { view?: Partial<import('../app.js').Layers> }}
 *   PartialSnapshot a snapshot that may leave fields out (a file that gives only keyframes
 *   and levels)
 */

/** Format version written into every snapshot. */
export const SNAPSHOT_VERSION = 1;

/**
 * @overload
 * @param {unknown} snapshot
 * @param {SnapshotDefaults} defaults
 * @returns {Snapshot & { version: number }}
 */
/**
 * @overload
 * @param {unknown} snapshot
 * @returns {PartialSnapshot & { version: number }}
 */
/**
 * Checks a snapshot and returns a clean copy, or throws an InputError saying what is wrong.
 * A missing field takes its value in `defaults`; with no default it stays missing (so a file
 * that gives only keyframes and levels is read as just that). Fields the page does not know
 * are left out.
 * @param {unknown} snapshot any value (checked here)
 * @param {Partial<SnapshotDefaults>} [defaults]
 * @returns {PartialSnapshot & { version: number }}
 */
export function validateSnapshot(snapshot, defaults = {}) {
  if (!isPlainObject(snapshot)) refuse(MESSAGES.setupNotObject());
  if (snapshot.version !== undefined && snapshot.version !== SNAPSHOT_VERSION) {
    refuse(MESSAGES.setupVersion(snapshot.version, SNAPSHOT_VERSION));
  }
  /**
   * @param {keyof SnapshotDefaults} key
   */
  const has = (key) => snapshot[key] !== undefined || defaults[key] !== undefined;
  /**
   * @param {keyof SnapshotDefaults} key
   */
  const pick = (key) => (snapshot[key] === undefined ? defaults[key] : snapshot[key]);
  if (snapshot.keyframes === undefined) refuse(MESSAGES.noKeyframes());
  /** @type {PartialSnapshot & { version: number }} */
  const clean = { version: SNAPSHOT_VERSION };
  const closed = has('closed') ? validateBoolean(pick('closed'), 'closed') : false;
  clean.keyframes = validateKeyframes(snapshot.keyframes, { closed });
  if (has('scheme')) clean.scheme = validateScheme(pick('scheme'));
  if (has('levels')) clean.levels = validateLevels(pick('levels'));
  if (has('closed')) clean.closed = closed;
  if (has('compare')) {
    const compare = pick('compare');
    clean.compare = compare === null ? null : validateScheme(compare, 'comparison scheme');
  }
  if (has('view')) {
    /** @type {Record<string, boolean>} */
    const view = { ...defaults.view };
    const given = pick('view');
    if (!isPlainObject(given)) refuse(MESSAGES.viewNotObject());
    for (const [layer, on] of Object.entries(given)) {
      validateLayer(layer, on);
      view[layer] = /** @type {boolean} */ (on);
    }
    clean.view = view;
  }
  if (has('speed')) clean.speed = validateSpeed(pick('speed'));
  if (has('loop')) clean.loop = validateBoolean(pick('loop'), 'loop');
  return clean;
}
