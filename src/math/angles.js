/** Degrees per radian and radians per degree: the page's one pair of angle-unit constants. */

/** Multiply radians by this to get degrees. */
export const RAD2DEG = 180 / Math.PI;

/** Multiply degrees by this to get radians. */
export const DEG2RAD = Math.PI / 180;
