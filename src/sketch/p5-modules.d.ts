// p5 2.4 types only its whole bundle ('p5'); src/sketch/p5.js assembles p5 from its modules.
declare module 'p5/core' {
  import p5 from 'p5';
  export default p5;
}

/** Each of p5's add-on modules ('p5/shape', 'p5/webgl', …) installs itself on the p5 class. */
declare module 'p5/*' {
  import p5 from 'p5';
  const addon: (p5Class: typeof p5) => void;
  export default addon;
}
