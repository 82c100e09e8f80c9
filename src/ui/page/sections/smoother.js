// Section 7 of the write-up: "Smoother than 4-point": the 6-point and B-spline rules, why the
// 6-point rule is C², interpolating versus approximating, and the live smoothness table.
import { h, m, M } from '../../dom.js';

const p = (...children) => h('p', {}, ...children);

/** 7. Smoother than 4-point. `slots.smoothnessTable` is the live table. */
export function smoother(slots) {
  const id = 'smoother';
  return h(
    'section',
    { id, class: 'writeup-section', 'aria-labelledby': `${id}-title` },
    h(
      'h2',
      { id: `${id}-title` },
      h('span', { class: 'section-number' }, '7.'),
      ' ',
      'Smoother than 4-point',
    ),
    p(
      'The 4-point rule is ',
      m('C^1'),
      ': the velocity is continuous, but the angular acceleration is not, and its largest ',
      'value keeps growing as the levels grow. Two rules are ',
      m('C^2'),
      '. The 6-point rule inserts',
    ),
    M(
      '\\mathbf{x}_{i+\\frac12} = \\tfrac{1}{256}\\left(3\\mathbf{x}_{i-2} - 25\\mathbf{x}_{i-1} + 150\\mathbf{x}_i + 150\\mathbf{x}_{i+1} - 25\\mathbf{x}_{i+2} + 3\\mathbf{x}_{i+3}\\right)',
    ),
    p(
      'and keeps the old points: it is interpolating, the path passes through every keyframe. ',
      'Its weights are the values at the midpoint of the quintic through the six points, so it ',
      'reproduces polynomials up to degree 5. It is ',
      m('C^2'),
      ' because its refinement mask ',
      m('a(z) = (1+z)^6\\, b(z) / z^5'),
      ' has the factor ',
      m('(1+z)^6'),
      ' and the scheme of third differences that ',
      m('b'),
      ' leaves contracts, so third divided differences stay bounded as the levels grow.',
    ),
    p(
      'The cubic B-spline moves the old points as well: new even points ',
      m('(\\mathbf{x}_{i-1} + 6\\mathbf{x}_i + \\mathbf{x}_{i+1})/8'),
      ', new odd points ',
      m('(\\mathbf{x}_i + \\mathbf{x}_{i+1})/2'),
      ' (mask ',
      m('(1+z)^4/8'),
      '). Every new point is an average with positive weights, so the path never overshoots ',
      'the keyframes, and it is ',
      m('C^2'),
      '. The price: it is approximating, it does not pass through the inner keyframes. Each ',
      'pass moves every old point, so the frame at a keyframe’s time ',
      m('t = k'),
      ' is not the keyframe: show the B-spline in the sketch (or compare with it) and a thin ',
      'grape line joins each keyframe to the frame at its time, with the distance and the angle ',
      'between the two orientations beside the keyframe; the open ends stay on their keyframes. ',
      'The table gives the largest miss at 8 levels; the step-through (section 3) shows, for any ',
      'frame, the even rule that moved it or the odd rule that inserted it.',
    ),
    p(
      'On rotations the same weights act on relative rotations: log-exp 6-point turns from ',
      m('\\mathbf{M}'),
      ', the SLERP midpoint of ',
      m('\\mathbf{R}_i'),
      ' and ',
      m('\\mathbf{R}_{i+1}'),
      ', by ',
      m('\\exp\\bigl(\\sum_j w_j \\log(\\mathbf{M}^\\mathsf{T}\\mathbf{R}_j)\\bigr)'),
      '; the midpoint is the same seen from either keyframe, so playing the keyframes ',
      'backwards gives the same path backwards (log-exp 4-point is anchored there too). The ',
      'B-spline takes geodesic averages: ',
      m(
        '\\mathbf{R}_i \\exp\\bigl((\\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_{i-1}) + \\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_{i+1}))/8\\bigr)',
      ),
      ' and the SLERP midpoints. At an open end the wider stencils read ghost points, the ',
      'reflections ',
      m('\\mathbf{x}_{-k} = 2\\mathbf{x}_0 - \\mathbf{x}_k'),
      ' (for rotations ',
      m(
        '\\mathbf{R}_0^\\mathsf{T}\\mathbf{R}_{-k} = (\\mathbf{R}_0^\\mathsf{T}\\mathbf{R}_k)^{-1}',
      ),
      '), which continue a straight line, so the B-spline starts and ends at the end keyframes.',
    ),
    p(
      'The plots and the table measure ',
      m('|\\dot{\\boldsymbol\\omega}|'),
      ', with ',
      m('\\boldsymbol\\omega_k = \\log(\\mathbf{R}_k^\\mathsf{T}\\mathbf{R}_{k+1})/h'),
      ', for the scheme shown in the sketch. The plots have their own level slider, which follows ',
      'the sketch’s level until you move it (“Follow the sketch’s level” brings it back); move ',
      'it and watch the largest value beside it: it doubles with each level for linear and SLERP (the corners at the keyframes), grows ',
      'more slowly for the 4-point rules, and settles for the ',
      m('C^2'),
      ' rules.',
    ),
    slots.acceleration,
    slots.smoothnessTable,
  );
}
