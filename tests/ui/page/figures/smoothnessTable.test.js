// The smoothness table's label for how the largest |ω̇| behaves as the levels grow.
import { describe, expect, it } from 'vitest';
import { densify } from '../../../../src/math/path.js';
import { summarizeSmoothness } from '../../../../src/math/smoothness.js';
import { PRESETS } from '../../../../src/state/presets.js';
import {
  growthLabel,
  ROUNDING_ACCELERATION,
} from '../../../../src/ui/page/figures/smoothnessTable.js';

const summary = (presetId, scheme) => {
  const preset = PRESETS.find((p) => p.id === presetId);
  const keyframes = preset.keyframes();
  return summarizeSmoothness(keyframes, (levels) =>
    densify(keyframes, { scheme, levels, closed: preset.closed }),
  );
};

describe('growthLabel', () => {
  it('calls rounding what the exact rules give on “Same axis” and “Closed loop”', () => {
    for (const [preset, scheme] of [
      ['same-axis', 'six-point'],
      ['same-axis', 'b-spline'],
      ['same-axis', 'slerp'],
      ['closed-loop', 'log-exp'],
      ['closed-loop', 'log-exp-6'],
      ['closed-loop', 'b-spline'],
    ]) {
      const s = summary(preset, scheme);
      // Rounding grows with the level, so summarizeSmoothness alone says "grows".
      expect(Math.max(...s.largest), `${preset} ${scheme}`).toBeLessThan(1.5e-10);
      expect(growthLabel(s), `${preset} ${scheme}`).toBe('0 (rounding)');
    }
  });
  it('keeps “bounded” and “grows” for real accelerations, far above the floor', () => {
    const six = summary('closed-loop', 'six-point');
    expect(Math.min(...six.largest)).toBeGreaterThan(1e4 * ROUNDING_ACCELERATION);
    expect(growthLabel(six)).toBe('bounded');
    expect(growthLabel(summary('default', 'four-point'))).toBe('grows');
  });
  it('uses the floor as a strict bound', () => {
    expect(growthLabel({ largest: [ROUNDING_ACCELERATION], grows: true })).toBe('grows');
    expect(growthLabel({ largest: [ROUNDING_ACCELERATION * 0.999], grows: true })).toBe(
      '0 (rounding)',
    );
  });
});
