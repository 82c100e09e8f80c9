/**
 * "Animate with my functions" with the whole student pipeline: for each subdivide function the
 * student wrote, the keyframes go through it `levels` times (it calls their own phiToR and
 * RTophi), and the page compares the result with its own path of the same scheme (protocol.js). Runs in
 * the worker; the answer's paths keep the packed shape of the others, with
 * `source: 'subdivide'` and the function's name added.
 */
import { StudentCodeError } from './bridge.js';
import { packFrames } from './frames.js';
import { SUBDIVIDE_VARIANTS } from './subdivideBridge.js';
import { framesOf } from './subdivideReference.js';

/**
 * @typedef {import('./subdivideChecks.js').Wrapped} Wrapped
 * @typedef {{ type: string, paths: Record<string, object>, subdivideNotes?: string[] }}
 *   PathsMessage the worker's answer to 'animate': packed paths by scheme
 */

/**
 * Returns `{ positions, rotations }` of `keyframes` put through a wrapped student subdivide
 * `levels` times. Throws a StudentCodeError when a pass does not return 2n + 1 frames.
 * @param {Wrapped} wrapped
 * @param {string} fn
 * @param {import('../math/types.js').Keyframe[]} keyframes
 * @param {number} levels
 */
export function subdivideTimes(wrapped, fn, keyframes, levels) {
  /** @type {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} */
  let frames = framesOf(keyframes);
  // The passes in one trip into the engine when it can: only the answer of the last (or of
  // the first that is not 2m − 1 finite frames, checked below as any pass) comes out.
  const inside = levels >= 1 && wrapped.times ? wrapped.times(frames, levels) : null;
  let from = 1;
  if (inside) {
    const m = (frames.positions.length - 1) * 2 ** (inside.level - 1) + 1;
    frames = checkedPass(inside, fn, m, inside.level);
    from = inside.level + 1;
  }
  for (let level = from; level <= levels; level++) {
    const m = frames.positions.length;
    frames = checkedPass(wrapped(frames, { watch: false }), fn, m, level);
  }
  return frames;
}

/**
 * Returns `result`, a pass's answer for `m` frames, or throws a StudentCodeError when it does
 * not have 2m − 1 frames.
 * @template {{ positions: unknown[], rotations: unknown[] }} T
 * @param {T} result
 * @param {string} fn
 * @param {number} m
 * @param {number} level
 * @returns {T}
 */
function checkedPass(result, fn, m, level) {
  const p = result.positions.length;
  const r = result.rotations.length;
  if (p !== 2 * m - 1 || r !== 2 * m - 1) {
    throw new StudentCodeError(
      `${fn} returned ${p} positions and ${r} rotations for ${m} frames at level ${level} (2n + 1 = ${2 * m - 1} expected)`,
      { fn, kind: 'shape' },
    );
  }
  return result;
}

/**
 * Adds the student's own paths to the worker's answer `[message, transfer]` of an 'animate'
 * request: for each written subdivide function, `message.paths[scheme]` becomes its packed
 * frames with `source: 'subdivide'` and the function's name `fn` (the page measures the
 * deviation itself, protocol.js). A function that fails leaves the path made with the page's
 * rule (or none, for direct R) and a sentence in `message.subdivideNotes`. Closed paths keep
 * the page's rule: the assignment's subdivide is for open ones.
 * @param {[PathsMessage, Transferable[]]} answer the message and its transfer list
 * @param {import('./protocol.js').AnimateRequest} request
 * @param {Record<string, Wrapped | undefined> | null | undefined} subdivides
 * @returns {[PathsMessage, Transferable[]]}
 */
export function addStudentSubdividePaths([message, transfer], request, subdivides) {
  if (message?.type !== 'paths') return [message, transfer];
  const notes = [];
  const written = SUBDIVIDE_VARIANTS.filter(({ fn }) => subdivides?.[fn]);
  if (request.closed && written.length > 0) {
    notes.push(
      'Your subdivide functions are for open paths (the ends repeat), so this closed loop is drawn with the page’s rule and your phiToR and RTophi.',
    );
  }
  for (const { fn, scheme } of request.closed ? [] : written) {
    let frames;
    try {
      frames = subdivideTimes(
        /** @type {Wrapped} */ (subdivides?.[fn]),
        fn,
        request.keyframes,
        request.levels,
      );
    } catch (error) {
      if (!(error instanceof StudentCodeError)) throw error;
      const instead = message.paths[scheme] ? ' It is drawn with the page’s rule instead.' : '';
      notes.push(
        `Your ${fn} could not make the path: ${error.message.replace(/\.$/, '')}.${instead}`,
      );
      continue;
    }
    const packed = packFrames(frames);
    transfer.push(packed.positions.buffer, packed.rotations.buffer);
    message.paths[scheme] = { ...packed, source: 'subdivide', fn };
  }
  if (notes.length > 0) message.subdivideNotes = notes;
  return [message, transfer];
}
