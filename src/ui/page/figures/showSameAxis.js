// A button in the text that loads the “Same axis” preset with the 4-point scheme, so that the
// reader sees on the angular-speed plot what the text describes.
import { h } from '../../dom.js';

/** @type {import('../slots.js').MakeFigure} */
export const showSameAxisFigure = ({ app, status }) => ({
  element: h(
    'p',
    {},
    h(
      'button',
      {
        type: 'button',
        id: 'show-same-axis',
        onclick: () => {
          app.loadPreset('same-axis');
          app.setScheme('four-point');
          status.info('Loaded “Same axis” with 4-point: see the angular-speed plot.');
        },
      },
      'Show it: load “Same axis” with 4-point',
    ),
  ),
});
