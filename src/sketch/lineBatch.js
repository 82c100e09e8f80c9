// A growable array of line segments laid out for one instanced WebGL draw: per segment the
// two end points, a width in CSS pixels (floats) and an RGBA colour (bytes), 32 bytes in all.
// Writers fill it in place, so updating thousands of segments allocates nothing.

/** Bytes per segment: 7 float32 (start, end, width) + 4 uint8 (colour). */
export const SEGMENT_BYTES = 32;
const FLOATS = SEGMENT_BYTES / 4;

const packBytes = new Uint8Array(4);
const packWord = new Uint32Array(packBytes.buffer);

/**
 * @typedef {object} LineBatch
 * @property {number} count segments written
 * @property {number} capacity segments there is room for
 * @property {ArrayBuffer} buffer the segments, SEGMENT_BYTES each
 * @property {Float32Array} f32 `buffer` as floats (ends and width)
 * @property {Uint8Array} u8 `buffer` as bytes (what is uploaded)
 * @property {Uint32Array} u32 `buffer` as words (the packed colours)
 * @property {number} version increases when the batch is rewritten from its start
 * @property {[number, number] | null} dirty segments rewritten in place since the last
 *   upload, [from, to], or null (lineLayer.js)
 */

/**
 * The colour (r, g, b, a) in 0..1 as the 4 bytes the layer reads (premultiplied by alpha),
 * packed into one 32-bit word in the platform's byte order.
 * @param {number} r
 * @param {number} g
 * @param {number} b
 * @param {number} a
 * @returns {number}
 */
export function packColor(r, g, b, a) {
  packBytes[0] = Math.round(r * a * 255);
  packBytes[1] = Math.round(g * a * 255);
  packBytes[2] = Math.round(b * a * 255);
  packBytes[3] = Math.round(a * 255);
  return packWord[0];
}

/**
 * The memory of `capacity` segments and its three views.
 * @param {number} capacity
 */
function allocate(capacity) {
  const buffer = new ArrayBuffer(capacity * SEGMENT_BYTES);
  return {
    capacity,
    buffer,
    u8: new Uint8Array(buffer),
    f32: new Float32Array(buffer),
    u32: new Uint32Array(buffer),
  };
}

/**
 * Creates an empty batch with room for `capacity` segments (it grows when needed).
 * @param {number} [capacity]
 * @returns {LineBatch}
 */
export function createLineBatch(capacity = 1024) {
  return { count: 0, version: 0, dirty: null, ...allocate(capacity) };
}

/**
 * Makes room for at least `capacity` segments, keeping the ones written.
 * @param {LineBatch} batch
 * @param {number} capacity
 */
export function reserve(batch, capacity) {
  if (capacity <= batch.capacity) return;
  const grown = allocate(Math.max(capacity, batch.capacity * 2));
  grown.u8.set(batch.u8.subarray(0, batch.count * SEGMENT_BYTES));
  Object.assign(batch, grown);
}

/**
 * Forgets every segment (the memory stays).
 * @param {LineBatch} batch
 */
export function clearBatch(batch) {
  batch.count = 0;
  batch.version++;
  batch.dirty = null;
}

/**
 * Records that segments from … to were rewritten in place: only they are uploaded again.
 * @param {LineBatch} batch
 * @param {number} from
 * @param {number} to
 */
export function markRewritten(batch, from, to) {
  const d = batch.dirty;
  batch.dirty = d ? [Math.min(d[0], from), Math.max(d[1], to)] : [from, to];
}

/**
 * Appends the segment a→b, `width` CSS pixels wide, colour (r, g, b, a) in 0..1.
 * Colours are stored premultiplied by alpha, as p5's canvas expects.
 * @param {LineBatch} batch
 * @param {number} ax
 * @param {number} ay
 * @param {number} az
 * @param {number} bx
 * @param {number} by
 * @param {number} bz
 * @param {number} width
 * @param {number} r
 * @param {number} g
 * @param {number} b
 * @param {number} a
 */
export function pushSegment(batch, ax, ay, az, bx, by, bz, width, r, g, b, a) {
  if (batch.count === batch.capacity) reserve(batch, batch.count + 1);
  const i = batch.count * FLOATS;
  const f = batch.f32;
  f[i] = ax;
  f[i + 1] = ay;
  f[i + 2] = az;
  f[i + 3] = bx;
  f[i + 4] = by;
  f[i + 5] = bz;
  f[i + 6] = width;
  batch.u32[i + 7] = packColor(r, g, b, a);
  batch.count++;
}
