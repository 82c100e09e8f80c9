// Medians over the last few samples, for app.stats (robust to the odd garbage-collection pause).

/**
 * Creates a window of the last `size` samples; `add(x)` stores one, `median()` reads them.
 * @param {number} [size]
 */
export function createRollingMedian(size = 60) {
  /** @type {number[]} */
  const samples = [];
  return {
    /** @param {number} x */
    add(x) {
      samples.push(x);
      if (samples.length > size) samples.shift();
    },
    /** The median of the stored samples, or NaN when there are none. */
    median() {
      if (samples.length === 0) return NaN;
      const sorted = [...samples].sort((a, b) => a - b);
      const mid = sorted.length >> 1;
      return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
    },
    /** Forgets every sample. */
    clear() {
      samples.length = 0;
    },
    get count() {
      return samples.length;
    },
  };
}
