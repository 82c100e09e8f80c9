// The shader program of a raw WebGL2 layer (lineLayer.js, meshLayer.js), compiled and linked
// without waiting for the result. Every question about a program (its link status, its
// uniforms' and attributes' locations) makes the page's thread wait until the GPU process has
// compiled it; asked in the task that started the compile, that wait was most of the task
// (tens of milliseconds on a slow phone). So the layers ask `ready()` when they are first to
// draw: with KHR_parallel_shader_compile it answers without waiting; without it, the first
// call says "not yet" and a later one (the next frame) waits for what is left.

/**
 * Compiles `vertex` and `fragment` (GLSL ES 3.00 sources) and links them into a program on
 * `gl`. Returns { program, ready() }: ready() is false until the program may be used (see
 * above), then true; where compiling or linking failed it throws an Error naming `name` with
 * the compiler's or linker's log.
 * @param {WebGL2RenderingContext} gl
 * @param {string} vertex
 * @param {string} fragment
 * @param {string} name what the program draws, for the error message ('line', 'mesh')
 * @returns {{ program: WebGLProgram, ready: () => boolean }}
 */
export function createProgram(gl, vertex, fragment, name) {
  const program = gl.createProgram();
  const shaders = /** @type {const} */ ([
    [gl.VERTEX_SHADER, vertex],
    [gl.FRAGMENT_SHADER, fragment],
  ]).map(([type, source]) => {
    const shader = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    gl.attachShader(program, shader);
    return shader;
  });
  gl.linkProgram(program);
  const parallel = gl.getExtension('KHR_parallel_shader_compile');
  /** 'started' → 'asked' (without the extension) → 'ready' */
  let state = 'started';

  function ready() {
    if (state === 'ready') return true;
    const finished = parallel
      ? gl.getProgramParameter(program, parallel.COMPLETION_STATUS_KHR)
      : state === 'asked';
    if (!finished) {
      state = 'asked';
      return false;
    }
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      for (const shader of shaders) {
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
          throw new Error(`${name} shader: ${gl.getShaderInfoLog(shader)}`);
        }
      }
      throw new Error(`${name} program: ${gl.getProgramInfoLog(program)}`);
    }
    state = 'ready';
    return true;
  }
  return { program, ready };
}
