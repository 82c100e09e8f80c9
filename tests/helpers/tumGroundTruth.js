// A stand-in for a TUM RGB-D ground-truth file (the benchmark's own files, as evo's test data
// ships them, are not copied here): a handheld camera's smooth motion at 100 Hz, about a metre
// across, written as the benchmark writes it: three comment lines, then
// `timestamp tx ty tz qx qy qz qw` with every number rounded to 4 decimals, so that the
// quaternions' lengths are off 1 by up to about 10⁻⁴ as in fr1/xyz and fr2/desk (8.4·10⁻⁵ and
// 8.6·10⁻⁵ there).

/**
 * The file's text: `rows` poses from t0, 0.01 s apart.
 * @param {{ rows?: number, t0?: number }} [options]
 */
export function tumGroundTruth({ rows = 3000, t0 = 1305031098.6659 } = {}) {
  const lines = [
    '# ground truth trajectory',
    "# file: 'rgbd_dataset_stand_in.bag'",
    '# timestamp tx ty tz qx qy qz qw',
  ];
  for (let i = 0; i < rows; i++) {
    const s = i / 100;
    const position = [
      1.3 + 0.25 * Math.sin(0.31 * s),
      0.6 + 0.35 * Math.sin(0.23 * s + 1),
      1.6 + 0.2 * Math.cos(0.17 * s),
    ];
    // A turn about a slowly wandering axis, as a hand holds a camera.
    const axis = [Math.sin(0.05 * s), Math.cos(0.07 * s), 0.6];
    const n = Math.hypot(...axis);
    const half = (2.1 + 0.4 * Math.sin(0.11 * s)) / 2;
    const q = [...axis.map((a) => (a / n) * Math.sin(half)), Math.cos(half)];
    const fields = [t0 + s, ...position, ...q].map((x) => x.toFixed(4));
    lines.push(fields.join(' '));
  }
  return `${lines.join('\n')}\n`;
}
