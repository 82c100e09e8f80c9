// The settings a user picks, with their allowed values (the page's limits in limits.js). The
// scheme and the levels are checked by the math's own validators, validateScheme
// (src/math/schemes.js) and validateLevels (src/math/path.js), the one check of each, which
// densify calls too.
import { SPEED_RANGE } from './limits.js';
import { MESSAGES, refuse } from './messages.js';

/** The layers a user can show or hide. */
export const VIEW_LAYERS = ['keyframes', 'ghosts', 'path', 'object'];

/**
 * Throws an InputError unless `speed` is a number within SPEED_RANGE; returns it.
 * @param {unknown} speed any value (checked here)
 */
export function validateSpeed(speed) {
  if (typeof speed !== 'number' || !(speed >= SPEED_RANGE[0] && speed <= SPEED_RANGE[1])) {
    refuse(MESSAGES.speed(SPEED_RANGE));
  }
  return speed;
}

/**
 * Throws an InputError unless `value` is true or false; `name` is the setting's name.
 * @param {unknown} value any value (checked here)
 * @param {string} name
 */
export function validateBoolean(value, name) {
  if (typeof value !== 'boolean') refuse(MESSAGES.trueOrFalse(name));
  return value;
}

/**
 * Throws an InputError unless `layer` is a view layer and `on` true or false.
 * @param {string} layer
 * @param {unknown} on
 * @returns {asserts layer is keyof import('../app.js').Layers}
 */
export function validateLayer(layer, on) {
  if (!VIEW_LAYERS.includes(layer)) refuse(MESSAGES.unknownLayer(layer, VIEW_LAYERS));
  if (typeof on !== 'boolean') refuse(MESSAGES.layerOnOff(layer));
}
