import p5 from './sketch/p5.js';

new p5((p) => {
  p.setup = () => {
    p.createCanvas(640, 400, p.WEBGL);
  };
  p.draw = () => {
    p.background(240);
    p.rotateY(p.frameCount * 0.01);
    p.box(100);
  };
}, document.getElementById('sketch'));
