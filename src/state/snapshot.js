// Snapshots: a JSON-able record of everything the user set, for saving and sharing.
import { InputError } from '../math/errors.js';
import { validateKeyframes } from './keyframes.js';
import { VIEW_LAYERS, validateLevels, validateScheme, validateSpeed } from './settings.js';

/**
 * What the user set, as saved and shared (docs/ARCHITECTURE.md).
 * @typedef {{ version?: number, keyframes: import('../math/types.js').Keyframe[], scheme: string,
 *   levels: number, closed: boolean, compare: string | null, view: Record<string, boolean>,
 *   speed: number, loop: boolean }} Snapshot
 */

/** Format version written into every snapshot. */
export const SNAPSHOT_VERSION = 1;

/**
 * Checks a snapshot and returns it normalised (every field present), or throws an Error with
 * a message naming the bad field. Missing optional fields take the values in `defaults`.
 * @param {*} snapshot any value
 * @param {Omit<Snapshot, 'keyframes'>} defaults
 * @returns {Snapshot & { version: number }}
 */
export function validateSnapshot(snapshot, defaults) {
  if (snapshot === null || typeof snapshot !== 'object' || Array.isArray(snapshot)) {
    throw new InputError('a snapshot must be an object');
  }
  if (snapshot.version !== undefined && snapshot.version !== SNAPSHOT_VERSION) {
    throw new InputError(
      `snapshot version ${snapshot.version} is not supported (expected ${SNAPSHOT_VERSION})`,
    );
  }
  const pick = (key) => (snapshot[key] === undefined ? defaults[key] : snapshot[key]);
  const keyframes = validateKeyframes(snapshot.keyframes);
  const scheme = validateScheme(pick('scheme'));
  const levels = validateLevels(pick('levels'));
  const closed = pick('closed');
  if (typeof closed !== 'boolean') throw new InputError('snapshot.closed must be true or false');
  const compare = pick('compare');
  if (compare !== null) validateScheme(compare, 'snapshot.compare');
  const view = { ...defaults.view };
  const given = pick('view');
  if (given === null || typeof given !== 'object')
    throw new InputError('snapshot.view must be an object');
  for (const [layer, on] of Object.entries(given)) {
    if (!VIEW_LAYERS.includes(layer))
      throw new InputError(`snapshot.view: unknown layer '${layer}'`);
    if (typeof on !== 'boolean')
      throw new InputError(`snapshot.view.${layer} must be true or false`);
    view[layer] = on;
  }
  const speed = validateSpeed(pick('speed'));
  const loop = pick('loop');
  if (typeof loop !== 'boolean') throw new InputError('snapshot.loop must be true or false');
  return {
    version: SNAPSHOT_VERSION,
    keyframes,
    scheme,
    levels,
    closed,
    compare,
    view,
    speed,
    loop,
  };
}
