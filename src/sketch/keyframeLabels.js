// Keyframe numbers over the canvas (HTML, so they stay sharp and match the keyframe table),
// moved only when the keyframes, the camera or the canvas size change.

/**
 * Creates the labels in `container` (which must be positioned); returns { update }.
 * @param {HTMLElement} container
 */
export function createKeyframeLabels(container) {
  const layer = document.createElement('div');
  layer.className = 'keyframe-labels';
  layer.setAttribute('aria-hidden', 'true');
  container.append(layer);
  /** @type {HTMLSpanElement[]} */
  const labels = [];
  let key = '';

  return {
    /**
     * Places label i at the i-th of `positionsNow()` ([x, y] in CSS pixels, or null to hide
     * it). `version` identifies the inputs; nothing is done when it has not changed.
     * @param {string} version
     * @param {() => (ArrayLike<number> | null)[]} positionsNow
     * @param {number} selected the selected keyframe's index, or −1
     */
    update(version, positionsNow, selected) {
      if (version === key) return;
      key = version;
      const screenPositions = positionsNow();
      while (labels.length < screenPositions.length) {
        const span = document.createElement('span');
        span.className = 'keyframe-label';
        span.textContent = String(labels.length + 1);
        layer.append(span);
        labels.push(span);
      }
      labels.forEach((span, i) => {
        const s = screenPositions[i];
        span.hidden = !s;
        if (!s) return;
        span.style.transform = `translate(${Math.round(s[0] + 14)}px, ${Math.round(s[1] - 30)}px)`;
        span.classList.toggle('selected', i === selected);
      });
    },
  };
}
