// A decimal number as people type it and as trajectory files write it.

/**
 * Digits with one optional decimal point, then an optional exponent (case-blind). Written so
 * that a long run of digits that is not a number fails at once: `\d+\.?\d*` can split the
 * digits between its two runs in as many ways as there are digits, so 40 000 digits and an
 * `x` took seconds, and a 4 MB line hours.
 */
export const DECIMAL_NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
