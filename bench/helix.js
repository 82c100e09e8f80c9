// The benchmarks' setup in the page: n keyframes on a helix with sizeable, varied turns
// (deterministic), as window.app.setKeyframes takes them.

/** The keyframes [{ position, phi }] of a helix of `count` keyframes. */
export function helixKeyframes(count) {
  return Array.from({ length: count }, (_, k) => {
    const a = k * 0.55;
    return {
      position: [4 * Math.cos(a), 4 * Math.sin(a), 0.3 + k * 0.12],
      phi: [0.9 * Math.sin(k), 0.7 * Math.cos(1.3 * k), 1.1 + 0.1 * k],
    };
  });
}

/** Puts a helix of `count` keyframes × `levels` in the page, paused at t = 0.4. */
export function showHelix(page, count, levels = 8) {
  return page.evaluate(
    ({ list, lv }) => {
      window.app.setKeyframes(list);
      window.app.setLevels(lv);
      window.app.pause();
      window.app.setTime(0.4);
    },
    { list: helixKeyframes(count), lv: levels },
  );
}
