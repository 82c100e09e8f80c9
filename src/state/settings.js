// The settings a user picks, with their allowed values (limits from src/math/limits.js).
import { MAX_LEVELS, SPEED_RANGE } from '../math/limits.js';
import { SCHEME_IDS } from '../math/schemes.js';
import { MESSAGES, refuse } from './messages.js';

/** Scheme ids, in the order the controls list them (the registry, src/math/schemes.js). */
export { SCHEME_IDS };
/** The layers a user can show or hide. */
export const VIEW_LAYERS = ['keyframes', 'ghosts', 'path', 'object'];
export { MAX_LEVELS, SPEED_RANGE };

/** Throws an InputError unless `id` is a scheme id; `what` is 'scheme' or 'comparison scheme'. */
export function validateScheme(id, what = 'scheme') {
  if (!SCHEME_IDS.includes(id)) refuse(MESSAGES.unknownScheme(what, id, SCHEME_IDS));
  return id;
}

/** Throws an InputError unless `n` is an integer from 0 to MAX_LEVELS; returns it. */
export function validateLevels(n) {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 0 || n > MAX_LEVELS) {
    refuse(MESSAGES.levels(MAX_LEVELS));
  }
  return n;
}

/** Throws an InputError unless `speed` is a number within SPEED_RANGE; returns it. */
export function validateSpeed(speed) {
  if (typeof speed !== 'number' || !(speed >= SPEED_RANGE[0] && speed <= SPEED_RANGE[1])) {
    refuse(MESSAGES.speed(SPEED_RANGE));
  }
  return speed;
}

/** Throws an InputError unless `value` is true or false; `name` is the setting's name. */
export function validateBoolean(value, name) {
  if (typeof value !== 'boolean') refuse(MESSAGES.trueOrFalse(name));
  return value;
}

/** Throws an InputError unless `layer` is a view layer and `on` true or false. */
export function validateLayer(layer, on) {
  if (!VIEW_LAYERS.includes(layer)) refuse(MESSAGES.unknownLayer(layer, VIEW_LAYERS));
  if (typeof on !== 'boolean') refuse(MESSAGES.layerOnOff(layer));
}
