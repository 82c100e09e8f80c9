// The playback time as the figures that follow it take it.

/**
 * The frame index of the shown path at time t (keyframe intervals).
 * @param {{ levels: number }} app the store
 * @param {number} t
 */
export const frameAt = (app, t) => Math.round(t * 2 ** app.levels);
