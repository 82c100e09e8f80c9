// The text of the write-up, sections 1–6, with the assignment's equations and their numbers.
// `slots` holds the live parts (step-through, direct-R figures, …) placed inside the sections.
import { h, m, M } from '../../dom.js';
import { smoother } from './smoother.js';

const sec = (id, number, title, ...body) =>
  h(
    'section',
    { id, class: 'writeup-section', 'aria-labelledby': `${id}-title` },
    h(
      'h2',
      { id: `${id}-title` },
      h('span', { class: 'section-number' }, `${number}.`),
      ' ',
      title,
    ),
    ...body,
  );

const p = (...children) => h('p', {}, ...children);
const a = (href, ...children) => h('a', { href }, ...children);

/** 1. The problem. */
function problem() {
  return sec(
    'problem',
    1,
    'The problem',
    p(
      'An object moves through space. At the keyframes ',
      m('t = 0, 1, \\dots, n'),
      ' we know its centre ',
      m('\\mathbf{x}(t)'),
      ' and its orientation, a rotation matrix ',
      m('\\mathbf{R}(t)'),
      '. We want both in between, densely enough to animate: first at ',
      m('t = 0.5, 1.5, \\dots, n - 0.5'),
      ', then at the quarters, and so on.',
    ),
    p(
      'Positions are easy: the midpoint of two points is a point. Orientations are not. A rotation ',
      'matrix must keep two promises, ',
      m('\\mathbf{R}^\\mathsf{T}\\mathbf{R} = \\mathbf{I}'),
      ' (lengths and angles are kept) and ',
      m('\\det \\mathbf{R} = 1'),
      ' (no mirror image). The rotations form a curved, three-dimensional set inside the ',
      'nine-dimensional space of 3×3 matrices, and an average of points on a curved set falls ',
      'off it, as the midpoint of two points on a circle lies inside the circle.',
    ),
    p(
      'The assignment therefore does not average matrices. It turns each ',
      m('\\mathbf{R}'),
      ' into its rotation vector ',
      m('\\vec\\phi = \\theta\\mathbf{u}'),
      ' (axis ',
      m('\\mathbf{u}'),
      ', angle ',
      m('\\theta'),
      '), averages the vectors, and turns the result back into a matrix. ',
      'Section 2 is the conversion, section 3 the averaging, sections 4 and 5 what goes wrong.',
    ),
  );
}

/** 2. Rotation matrix ⇄ rotation vector. */
function rodrigues(slots) {
  return sec(
    'rodrigues',
    2,
    'Rotation matrix ⇄ rotation vector',
    p(
      'Write ',
      m('[\\mathbf{u}]_\\times'),
      ' for the cross-product matrix, so that ',
      m('[\\mathbf{u}]_\\times \\mathbf{v} = \\mathbf{u} \\times \\mathbf{v}'),
      ' (the assignment’s code calls it ',
      h('code', {}, 'hat'),
      ', and its inverse ',
      h('code', {}, 'vee'),
      '):',
    ),
    M(
      '[\\mathbf{u}]_\\times = \\begin{pmatrix} 0 & -u_3 & u_2 \\\\ u_3 & 0 & -u_1 \\\\ -u_2 & u_1 & 0 \\end{pmatrix}.',
    ),
    p(
      'The rotation by ',
      m('\\theta'),
      ' about the unit axis ',
      m('\\mathbf{u}'),
      ' is Rodrigues’ formula (the course’s eq. 6.2), the ',
      h('code', {}, 'phiToR'),
      ' of the assignment, with ',
      m('\\theta = \\lVert\\vec\\phi\\rVert'),
      ' and ',
      m('\\mathbf{u} = \\vec\\phi/\\theta'),
      ':',
    ),
    M(
      '\\begin{aligned}\\mathbf{R} &= \\mathbf{I} + \\sin\\theta\\,[\\mathbf{u}]_\\times + (1-\\cos\\theta)\\,[\\mathbf{u}]_\\times^2 \\\\ ' +
        '&= \\mathbf{I} + \\frac{\\sin\\theta}{\\theta}[\\vec\\phi]_\\times + \\frac{1-\\cos\\theta}{\\theta^2}[\\vec\\phi]_\\times^2.\\end{aligned} \\tag{6.2}',
    ),
    p(
      'Going back (',
      h('code', {}, 'RTophi'),
      '), the trace gives the angle and the skew-symmetric part gives the axis:',
    ),
    M('\\cos\\theta = \\frac{\\operatorname{tr}\\mathbf{R} - 1}{2}, \\tag{5.8}'),
    M(
      '\\mathbf{u} = \\frac{1}{2\\sin\\theta}\\begin{pmatrix} R_{32} - R_{23} \\\\ R_{13} - R_{31} \\\\ R_{21} - R_{12} \\end{pmatrix}, ' +
        '\\qquad \\vec\\phi = \\theta\\mathbf{u}. \\tag{6.8}',
    ),
    p(
      'Both directions are exact in theory and treacherous in floating point at the two ends of ',
      'the range of ',
      m('\\theta \\in [0, \\pi]'),
      '.',
    ),
    h(
      'ul',
      {},
      h(
        'li',
        {},
        h('strong', {}, 'Near θ = 0. '),
        'In (6.2) ',
        m('\\sin\\theta/\\theta'),
        ' and ',
        m('(1-\\cos\\theta)/\\theta^2'),
        ' are 0/0 at ',
        m('\\vec\\phi = \\mathbf{0}'),
        ': below a small threshold use their Taylor series ',
        m('1 - \\theta^2/6'),
        ' and ',
        m('1/2 - \\theta^2/24'),
        ', and elsewhere compute ',
        m('1-\\cos\\theta'),
        ' as ',
        m('2\\sin^2(\\theta/2)'),
        ', which does not cancel. In (5.8), ',
        m('\\arccos'),
        ' has an infinite slope at 1: ',
        m('\\operatorname{tr}\\mathbf{R} = 3 - \\theta^2 + \\dots'),
        ', so a rounding error of ',
        m('10^{-16}'),
        ' in the trace becomes an error of about ',
        m('10^{-8}'),
        ' in θ, and every angle below ',
        m('10^{-8}'),
        ' comes out as 0 or as noise. Take the angle from both parts instead, ',
        m(
          '\\theta = \\operatorname{atan2}\\bigl(\\tfrac12\\lVert \\operatorname{vee}(\\mathbf{R}-\\mathbf{R}^\\mathsf{T})\\rVert,\\ \\tfrac12(\\operatorname{tr}\\mathbf{R}-1)\\bigr)',
        ),
        ', which is accurate for small angles, and ',
        m(
          '\\vec\\phi = \\tfrac{\\theta}{\\sin\\theta}\\,\\tfrac12\\operatorname{vee}(\\mathbf{R}-\\mathbf{R}^\\mathsf{T})',
        ),
        ' with the series ',
        m('\\theta/\\sin\\theta \\approx 1 + \\theta^2/6'),
        '.',
      ),
      h(
        'li',
        { id: 'near-pi' },
        h('strong', {}, 'Near θ = π. '),
        'Now ',
        m('\\sin\\theta \\to 0'),
        ' and the skew part ',
        m('\\mathbf{R}-\\mathbf{R}^\\mathsf{T}'),
        ' vanishes with it: (6.8) divides one small, error-laden number by another, and at ',
        m('\\theta = \\pi'),
        ' exactly it is 0/0. The axis is then in the symmetric part: ',
        m(
          '\\tfrac12(\\mathbf{R}+\\mathbf{R}^\\mathsf{T}) - \\cos\\theta\\,\\mathbf{I} = (1-\\cos\\theta)\\,\\mathbf{u}\\mathbf{u}^\\mathsf{T}',
        ),
        ', so take ',
        m('\\mathbf{u}'),
        ' from its largest column (normalised), and its sign from the skew part while ',
        m('\\sin\\theta'),
        ' is not zero. At exactly π, ',
        m('\\vec\\phi'),
        ' and ',
        m('-\\vec\\phi'),
        ' are the same rotation, and either answer is correct (',
        a('#strange-movements', 'section 5'),
        ' shows why this matters).',
      ),
    ),
    slots.rodriguesTable,
  );
}

/** 3. Subdivision. */
function subdivision(slots) {
  return sec(
    'subdivision',
    3,
    'Subdivision: the linear and 4-point rules',
    p(
      'One pass of subdivision keeps every frame and inserts one between each pair. The linear ',
      'rule takes the midpoint, for positions and for rotation vectors alike:',
    ),
    M(
      '\\mathbf{x}(i+\\tfrac12) = \\frac{\\mathbf{x}(i) + \\mathbf{x}(i+1)}{2}, \\qquad ' +
        '\\vec\\phi(i+\\tfrac12) = \\frac{\\vec\\phi(i) + \\vec\\phi(i+1)}{2}. \\tag{1, 2}',
    ),
    p(
      'The 4-point rule also looks one frame further on each side. Its weights are those of the ',
      'cubic through the four points, evaluated at the middle, so it reproduces cubic motion ',
      'exactly. Equation (4) is the same rule for ',
      m('\\vec\\phi'),
      ':',
    ),
    M(
      '\\mathbf{x}(i+\\tfrac12) = \\frac{-\\mathbf{x}(i-1) + 9\\,\\mathbf{x}(i) + 9\\,\\mathbf{x}(i+1) - \\mathbf{x}(i+2)}{16}, ' +
        '\\tag{3}',
    ),
    p(
      'At the ends the missing neighbour is the end frame itself: the first line of (3) reads ',
      m('(-\\mathbf{x}(0) + 9\\mathbf{x}(0) + 9\\mathbf{x}(1) - \\mathbf{x}(2))/16'),
      '. (The assignment’s last line of (3) and (4) writes ',
      m('\\mathbf{x}(n+1)'),
      '; that is a typo for ',
      m('\\mathbf{x}(n)'),
      ', as the last line of (6) shows.) For a closed loop the indices wrap around instead.',
    ),
    p(
      h('strong', {}, 'Repeating it. '),
      'The next pass works on the new, denser list: its neighbours are the frames of the ',
      'previous pass, not the keyframes. For instance',
    ),
    M(
      '\\mathbf{x}(1.75) = \\frac{-\\mathbf{x}(1) + 9\\,\\mathbf{x}(1.5) + 9\\,\\mathbf{x}(2) - \\mathbf{x}(2.5)}{16}. \\tag{5}',
    ),
    p(
      'After ',
      m('L'),
      ' passes the ',
      m('n + 1'),
      ' keyframes have become ',
      m('n\\,2^L + 1'),
      ' frames. As in the assignment’s ',
      h('code', {}, 'subdivide()'),
      ', each pass converts every ',
      m('\\mathbf{R}'),
      ' to ',
      m('\\vec\\phi'),
      ', applies the rule, and converts back with (6.2).',
    ),
    h('h3', { id: 'step-through-title' }, 'Step through one inserted frame'),
    p(
      'Pick any frame of the current path. If it was inserted, you see the pass that made it, its ',
      'parents in the previous pass, the weights, the values that were combined, and the result, ',
      'checked against the frame the sketch draws.',
    ),
    slots.stepThrough,
  );
}

/** 4. Direct-R. */
function directR(slots) {
  return sec(
    'direct-r',
    4,
    'What goes wrong with direct-R',
    p(
      'The second copy of the project applies the 4-point rule to the nine entries of the ',
      'matrices directly:',
    ),
    M(
      '\\mathbf{R}(i+\\tfrac12) = \\frac{-\\mathbf{R}(i-1) + 9\\,\\mathbf{R}(i) + 9\\,\\mathbf{R}(i+1) - \\mathbf{R}(i+2)}{16}. \\tag{6}',
    ),
    p(
      'A weighted sum of rotations is not a rotation. Two rotations by ',
      m('\\pm\\alpha'),
      ' about the same axis average to',
    ),
    M(
      '\\tfrac12\\bigl(\\mathbf{R}_z(\\alpha) + \\mathbf{R}_z(-\\alpha)\\bigr) = ' +
        '\\begin{pmatrix} \\cos\\alpha & 0 & 0 \\\\ 0 & \\cos\\alpha & 0 \\\\ 0 & 0 & 1 \\end{pmatrix},',
    ),
    p(
      'which does not turn the object at all but squashes it by ',
      m('\\cos\\alpha'),
      ' across the axis: ',
      m('\\det = \\cos^2\\alpha < 1'),
      ', and at ',
      m('\\alpha = 90^\\circ'),
      ' the object is flattened onto a line. When the rotations do not share an axis the ',
      'squashing has different amounts in different directions that are not the object’s own ',
      'axes, so a box becomes a sheared parallelepiped: the singular values of ',
      m('\\mathbf{R}'),
      ' (the stretch factors along its principal directions, all 1 for a rotation) spread apart. ',
      'The negative weights of the 4-point rule can also overshoot, giving singular values ',
      'above 1.',
    ),
    h('h3', {}, 'Live figures for the current keyframes'),
    p(
      'These are computed from the current keyframes and subdivision levels with direct-R, ',
      'whatever scheme the sketch shows. Select “Direct R” in the sketch to see the object shrink ',
      'and shear.',
    ),
    slots.directR,
    h('h3', {}, 'The repair, and why it is still not the answer'),
    p(
      'One can push each matrix back to the nearest rotation. In the Frobenius norm the nearest ',
      'rotation to ',
      m('\\mathbf{M} = \\mathbf{U}\\boldsymbol\\Sigma\\mathbf{V}^\\mathsf{T}'),
      ' (its singular value decomposition) is the orthogonal polar factor ',
      m('\\mathbf{U}\\mathbf{V}^\\mathsf{T}'),
      ' (with the last column of ',
      m('\\mathbf{U}'),
      ' negated if that has determinant −1). That removes the shrinking and shearing you can ',
      'see, but:',
    ),
    h(
      'ul',
      {},
      h(
        'li',
        {},
        'It fails exactly where the error is largest. Keyframes half a turn apart average to a ',
        'singular matrix (',
        m('\\tfrac12(\\mathbf{I} + \\mathbf{R}_z(\\pi)) = \\operatorname{diag}(0, 0, 1)'),
        '), whose nearest rotation is not unique: the repaired path can flip or jump.',
      ),
      h(
        'li',
        {},
        'It does not say how far to turn. The projection fixes the shape of each frame, not where ',
        'along the turn it lies: that follows the average of the entries, which drifts from the ',
        'average of the angles when neighbouring keyframes are far apart or unevenly spaced ',
        '(measured below against log-exp).',
      ),
      h(
        'li',
        {},
        'It hides the mistake rather than removing it: the rule still averages points of a curved ',
        'set as if it were flat. The log-exp rule below averages the ',
        h('em', {}, 'relative'),
        ' rotations ',
        m('\\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_j)'),
        ' in the flat space where averaging is meaningful, and maps back with ',
        m('\\exp'),
        ' (6.2):',
      ),
    ),
    M(
      '\\mathbf{R}(i+\\tfrac12) = \\mathbf{R}_i \\exp\\Bigl(\\textstyle\\sum_j w_j \\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_j)\\Bigr), ' +
        '\\qquad w = \\bigl(-\\tfrac1{16}, \\tfrac9{16}, \\tfrac9{16}, -\\tfrac1{16}\\bigr).',
    ),
    slots.repair,
  );
}

/** 5. Strange movements. */
function strange(slots) {
  return sec(
    'strange-movements',
    5,
    'Strange movements: θ = π and the world frame',
    p(
      h('strong', {}, 'The jump at θ = π. '),
      'Every rotation has a rotation vector in the ball ',
      m('\\lVert\\vec\\phi\\rVert \\le \\pi'),
      ', but on its boundary opposite points ',
      m('\\vec\\phi'),
      ' and ',
      m('-\\vec\\phi'),
      ' are the same rotation. Take keyframes at 170° and 190° about ',
      m('z'),
      '. The second is reported as ',
      m('-170^\\circ'),
      ' (',
      m('\\theta \\le \\pi'),
      '), so the φ-average of the two is ',
      m('0^\\circ'),
      ': the object swings back through 340° instead of turning on by 20°. In the φ-ball view ',
      'the path dives through the centre of the ball instead of stepping across its surface. ',
      'Because every pass converts to φ again, the same happens between dense frames whenever ',
      'a path comes near θ = π. The plots mark each such crossing. (Computing φ itself near ',
      'θ = π, where dividing by sin θ fails, is in ',
      a('#near-pi', 'section 2'),
      '.)',
    ),
    slots.detours,
    p(
      'The cure is to pick, for each frame, the representative ',
      m('\\vec\\phi - 2\\pi\\,\\vec\\phi/\\lVert\\vec\\phi\\rVert'),
      ' when it is closer to its neighbour, or, better, to average relative rotations ',
      '(SLERP and log-exp), which stay below π between neighbouring frames as long as ',
      'consecutive keyframes are less than π apart.',
    ),
    p(
      h('strong', {}, 'Where each guarantee ends. '),
      'Linear and 4-point on φ hold only while consecutive φ are near each other in the ball. ',
      'SLERP follows the shortest arc, and log-exp reproduces a uniform turn about a fixed axis ',
      'exactly, at any turn below 180° per interval: two keyframes apart, ',
      m('\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_{i+2}'),
      ' may be turned by more than π, so its logarithm is taken on the branch that continues ',
      'the two short arcs (',
      m('\\vec\\psi - 2\\pi\\,\\vec\\psi/\\lVert\\vec\\psi\\rVert'),
      ' where that is the continuation). Both need consecutive keyframes less than π apart: at a ',
      'half turn the shortest arc is not unique, and within a few degrees of it a small turn of a ',
      'keyframe can send the path round the other side. The note above and the shaded bands ',
      'of the plots say where.',
    ),
    p(
      h('strong', {}, 'Dependence on the world frame. '),
      'Turning the whole scene by a rotation ',
      m('\\mathbf{G}'),
      ' (every keyframe ',
      m('\\mathbf{x}_i \\mapsto \\mathbf{G}\\mathbf{x}_i'),
      ', ',
      m('\\mathbf{R}_i \\mapsto \\mathbf{G}\\mathbf{R}_i'),
      ') should turn the animation with it: a scheme ',
      m('S'),
      ' should satisfy ',
      m('S(\\mathbf{G}\\mathbf{R}) = \\mathbf{G}\\,S(\\mathbf{R})'),
      '. Averaging φ does not: the rotation vector of ',
      m('\\mathbf{G}\\mathbf{R}'),
      ' is not a simple function of that of ',
      m('\\mathbf{R}'),
      ' unless they share an axis, so the path depends on where the world axes happen to point. ',
      'The relative rotations ',
      m(
        '(\\mathbf{G}\\mathbf{R}_i)^\\mathsf{T}\\mathbf{G}\\mathbf{R}_j = \\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_j',
      ),
      ' do not change, so SLERP and log-exp are exactly invariant; direct-R is too, being linear ',
      'in ',
      m('\\mathbf{R}'),
      ', but it does not give rotations.',
    ),
    slots.invariance,
  );
}

/** 6. Linear vs 4-point. */
function smoothness(slots) {
  return sec(
    'smoothness',
    6,
    'Linear vs 4-point: smoothness',
    p(
      'Repeated linear subdivision converges to the polygon through the keyframes (in ',
      m('\\vec\\phi'),
      ' as in ',
      m('\\mathbf{x}'),
      '): the path has a corner at every keyframe, and the angular speed jumps there. The 4-point rule converges to a curve with a continuous tangent (it is ',
      m('C^1'),
      ', Dubuc and Deslauriers), so both the path and the angular speed flow through the ',
      'keyframes. The price: the curve can overshoot, because of the negative weights.',
    ),
    p(
      'In the angular-speed plot, a linear path shows a step at each keyframe; a 4-point path ',
      'is a smooth curve. Capture the two side by side for your report:',
    ),
    slots.sideBySide,
  );
}

/** All six sections, in order, with the live parts placed. */
export function buildSections(slots) {
  return [
    problem(),
    rodrigues(slots),
    subdivision(slots),
    directR(slots),
    strange(slots),
    smoothness(slots),
    smoother(slots),
  ];
}
