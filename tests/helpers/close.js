import { expect } from 'vitest';

/** Asserts |actual − expected| ≤ tolerance entrywise, for numbers or arrays of numbers. */
export function expectClose(actual, expected, tolerance) {
  const a = typeof actual === 'number' ? [actual] : Array.from(actual);
  const e = typeof expected === 'number' ? [expected] : Array.from(expected);
  expect(a.length, 'length').toBe(e.length);
  const worst = maxAbsDiff(a, e);
  if (!(worst <= tolerance)) {
    expect.fail(`max |difference| ${worst} > ${tolerance}\n actual:   ${a}\n expected: ${e}`);
  }
}

/** Returns max |a_k − b_k| over two equal-length lists. */
export function maxAbsDiff(a, b) {
  let worst = 0;
  for (let k = 0; k < a.length; k++) worst = Math.max(worst, Math.abs(a[k] - b[k]));
  return worst;
}
