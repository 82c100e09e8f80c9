// The shader program of a raw WebGL2 layer (lineLayer.js, meshLayer.js), compiled and linked
// once when the layer is made.

/**
 * Compiles `vertex` and `fragment` (GLSL ES 3.00 sources) and links them into a program on
 * `gl`; throws an Error naming `name` with the compiler's or linker's log when either fails.
 * @param {WebGL2RenderingContext} gl
 * @param {string} vertex
 * @param {string} fragment
 * @param {string} name what the program draws, for the error message ('line', 'mesh')
 * @returns {WebGLProgram}
 */
export function createProgram(gl, vertex, fragment, name) {
  const program = gl.createProgram();
  for (const [type, source] of /** @type {const} */ ([
    [gl.VERTEX_SHADER, vertex],
    [gl.FRAGMENT_SHADER, fragment],
  ])) {
    const shader = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      throw new Error(`${name} shader: ${gl.getShaderInfoLog(shader)}`);
    }
    gl.attachShader(program, shader);
  }
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    throw new Error(`${name} program: ${gl.getProgramInfoLog(program)}`);
  }
  return program;
}
