import { describe, expect, it } from 'vitest';
import { MAX_LEVELS } from '../../../../src/math/limits.js';
import { densify } from '../../../../src/math/path.js';
import { angularAcceleration } from '../../../../src/math/smoothness.js';
import { accelerationAt } from '../../../../src/ui/page/figures/accelerationPlot.js';
import { createTestApp, defaultKeyframes } from '../../../helpers/app.js';

describe('accelerationAt', () => {
  it('measures the shown scheme at the level asked for, not the sketch’s', () => {
    const app = createTestApp({ scheme: 'four-point', levels: 2 });
    const a = accelerationAt(app, 6);
    expect(a.frames.levels).toBe(6);
    expect(a.frames).toBe(app.framesOf('four-point', 6));
    const direct = angularAcceleration(
      densify(defaultKeyframes(), { scheme: 'four-point', levels: 6 }),
    );
    expect(a.largest).toBe(direct.largest);
    expect(app.levels).toBe(2);
  });

  it('shows spikes that double with the level for linear and stay bounded for the C² rules', () => {
    const app = createTestApp();
    const largest = (scheme, L) => {
      app.setScheme(scheme);
      return accelerationAt(app, L).largest;
    };
    // A corner: |ω̇| there is (jump in ω)/h, so it doubles with each level.
    expect(largest('linear', 8) / largest('linear', 7)).toBeGreaterThan(1.9);
    expect(largest('four-point', 8)).toBeGreaterThan(1.1 * largest('four-point', 6));
    for (const scheme of ['six-point', 'log-exp-6', 'b-spline']) {
      expect(largest(scheme, MAX_LEVELS), scheme).toBeLessThan(1.1 * largest(scheme, 6));
    }
  });

  it('refuses a level past MAX_LEVELS with the store’s message', () => {
    const app = createTestApp();
    expect(() => accelerationAt(app, MAX_LEVELS + 1)).toThrow(/levels must be a whole number/);
  });
});
