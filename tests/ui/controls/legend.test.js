import { describe, expect, it } from 'vitest';
import { missesText } from '../../../src/ui/controls/legend.js';
import { createTestApp } from '../../helpers/app.js';

describe('missesText', () => {
  it('names the B-spline’s marks with the largest distance and angle at the current level', () => {
    const app = createTestApp({ scheme: 'b-spline', levels: 4 });
    const d = app.keyframeDistances;
    const text = missesText(d);
    expect(text).toMatch(/^B-spline misses the keyframes: thin lines from each keyframe/);
    expect(text).toContain(`up to ${d.largestDistance.toFixed(3)} away`);
    expect(text).toContain(`${((d.largestAngle * 180) / Math.PI).toFixed(1)}° turned`);
    expect(text).toContain(`passes up to ${d.largestNearest.toFixed(3)} from a keyframe`);
    expect(text).toContain('(at 4 levels)');
  });

  it('is empty when no approximating scheme is shown or compared', () => {
    expect(missesText(createTestApp({ scheme: 'log-exp-6' }).keyframeDistances)).toBe('');
  });
});
