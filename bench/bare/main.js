// The first-frame baseline of bench/firstFrame.js: the same p5 build as the page
// (src/sketch/p5.js), a WEBGL canvas of the page's size (p5's default context attributes:
// one context, made once), one box, one frame; with ?loop, the box turning every frame, as p5
// draws by default (bench/longTasks.js compares the playing page with it too).
import { p5WithModules } from '../../src/sketch/p5.js';

const p5 = p5WithModules();

const loop = new URLSearchParams(location.search).has('loop');

new p5((p) => {
  p.setup = () => {
    p.createCanvas(1200, 540, p.WEBGL);
  };
  p.draw = () => {
    p.background(248, 249, 250);
    p.normalMaterial();
    p.rotateX(0.5);
    p.rotateY(0.7 + (loop ? p.frameCount * 0.02 : 0));
    p.box(120);
    if (p.frameCount === 1) performance.mark('first-sketch-frame');
    if (!loop) p.noLoop();
  };
}, document.getElementById('sketch'));
