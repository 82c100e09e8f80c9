// The solid models (keyframes, the moving object, overlay objects) in one instanced WebGL2
// draw call: p5's push / applyMatrix / model / pop, one model at a time, took most of a frame's
// budget at 20 keyframes. The mesh is the plane of poseModel.js
// (buildPoseMesh), uploaded once; each instance carries its 3×3 matrix (which
// need not be a rotation: direct-R frames show their shear), its position and body colour.
// Lighting follows p5's lighting shader for the lights of sketch.js (an ambient light and two
// directional lights): colour = base · (ambient + DIFFUSE_FACTOR · Σ max(0, −L·N) · C),
// computed in world space. Like lineLayer.js it keeps its own program and vertex array, and
// restores what p5 caches.
import { createProgram } from './glProgram.js';

const VERTEX = `#version 300 es
in vec3 aPosition;
in vec3 aNormal;
in vec3 aColor;       // the fixed colour (the axis arrows)
in float aTint;       // 0: aColor, 1: the body colour, 2: the body's trim (darker)
in vec3 aCol0;
in vec3 aCol1;
in vec3 aCol2;
in vec3 aOffset;
in vec3 aBody;
uniform mat4 uViewProj;
out vec3 vNormal;
out vec3 vColor;
void main() {
  mat3 M = mat3(aCol0, aCol1, aCol2);
  gl_Position = uViewProj * vec4(M * aPosition + aOffset, 1.0);
  vNormal = transpose(inverse(M)) * aNormal;
  vColor = aTint < 0.5 ? aColor : (aTint < 1.5 ? aBody : aBody * 0.55);
}`;

const FRAGMENT = `#version 300 es
precision mediump float;
// p5 2.4's diffuseFactor (its lighting shader, src/webgl/shaders/lighting.glsl), by which p5
// scales the sum of its diffuse lights: the models are lit as p5's own lights would light them.
const float DIFFUSE_FACTOR = 0.73;
in vec3 vNormal;
in vec3 vColor;
uniform vec3 uAmbient;
uniform vec3 uLightDir[2];
uniform vec3 uLightColor[2];
out vec4 outColor;
void main() {
  vec3 n = normalize(gl_FrontFacing ? vNormal : -vNormal);
  vec3 diffuse = vec3(0.0);
  for (int j = 0; j < 2; j++) diffuse += max(0.0, dot(-uLightDir[j], n)) * uLightColor[j];
  outColor = vec4(vColor * (uAmbient + DIFFUSE_FACTOR * diffuse), 1.0);
}`;

/** Floats per instance: the matrix's three columns, the position, the body colour. */
export const INSTANCE_FLOATS = 15;
/** Floats per vertex: position, normal, fixed colour, tint. */
export const VERTEX_FLOATS = 10;
/**
 * @typedef {{ vertices: Float32Array, indices: Uint16Array | Uint32Array }} Mesh VERTEX_FLOATS
 *   floats a vertex (position, normal, fixed colour, tint), and the triangles' indices
 * @typedef {object} Lights in 0..1
 * @property {number[]} ambient [r, g, b]
 * @property {number[][]} directions two [x, y, z], any length
 * @property {number[][]} colors two [r, g, b]
 */

/**
 * Writes instance k of `out` (a Float32Array of INSTANCE_FLOATS per instance): the 3×3
 * column-major R scaled by `scale`, at `position`, with `body` colour ([r, g, b] in 0..1).
 * `rotations` and `positions` may be flat arrays read at offsets ro and po.
 * @param {Float32Array} out
 * @param {number} k
 * @param {ArrayLike<number>} R
 * @param {number} ro
 * @param {ArrayLike<number>} position
 * @param {number} po
 * @param {number} scale
 * @param {ArrayLike<number>} body
 */
export function writeInstance(out, k, R, ro, position, po, scale, body) {
  const o = k * INSTANCE_FLOATS;
  for (let j = 0; j < 9; j++) out[o + j] = R[ro + j] * scale;
  out[o + 9] = position[po];
  out[o + 10] = position[po + 1];
  out[o + 11] = position[po + 2];
  out[o + 12] = body[0];
  out[o + 13] = body[1];
  out[o + 14] = body[2];
}

/** @typedef {ReturnType<typeof createMeshLayer>} MeshLayer */

/**
 * Creates the layer on WebGL2 context `gl` for `mesh` (poseModel.js's buildPoseMesh). Returns
 * { ready(), draw(instances, count, viewProj, lights) }; `lights` is { ambient: [r, g, b],
 * directions: [[x, y, z] × 2], colors: [[r, g, b] × 2] } in 0..1.
 * @param {WebGL2RenderingContext} gl
 * @param {Mesh} mesh
 */
export function createMeshLayer(gl, mesh) {
  const { program, ready } = createProgram(gl, VERTEX, FRAGMENT, 'mesh');
  const vertexBuffer = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, vertexBuffer);
  gl.bufferData(gl.ARRAY_BUFFER, mesh.vertices, gl.STATIC_DRAW);
  const instanceBuffer = gl.createBuffer();
  const indexBuffer = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, null);

  /**
   * The vertex array and uniform locations, made at the first draw: asking for a location
   * waits for the program's link (glProgram.js).
   */
  function bind() {
    /** @param {string} name */
    const loc = (name) => gl.getAttribLocation(program, name);
    /** @param {string} name */
    const uniform = (name) => gl.getUniformLocation(program, name);
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, vertexBuffer);
    /** @param {string} name @param {number} size @param {number} offset */
    const perVertex = (name, size, offset) => {
      gl.enableVertexAttribArray(loc(name));
      gl.vertexAttribPointer(loc(name), size, gl.FLOAT, false, VERTEX_FLOATS * 4, offset * 4);
    };
    perVertex('aPosition', 3, 0);
    perVertex('aNormal', 3, 3);
    perVertex('aColor', 3, 6);
    perVertex('aTint', 1, 9);
    gl.bindBuffer(gl.ARRAY_BUFFER, instanceBuffer);
    /** @param {string} name @param {number} offset */
    const perInstance = (name, offset) => {
      gl.enableVertexAttribArray(loc(name));
      gl.vertexAttribPointer(loc(name), 3, gl.FLOAT, false, INSTANCE_FLOATS * 4, offset * 4);
      gl.vertexAttribDivisor(loc(name), 1);
    };
    perInstance('aCol0', 0);
    perInstance('aCol1', 3);
    perInstance('aCol2', 6);
    perInstance('aOffset', 9);
    perInstance('aBody', 12);
    // The element buffer belongs to the vertex array: bound while it is.
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    return {
      vao,
      viewProj: uniform('uViewProj'),
      ambient: uniform('uAmbient'),
      lightDir: uniform('uLightDir'),
      lightColor: uniform('uLightColor'),
    };
  }
  /** @type {ReturnType<typeof bind> | null} */
  let bound = null;
  const indexType = mesh.indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
  let capacity = 0;
  const viewProj32 = new Float32Array(16);
  const lightData = { dir: new Float32Array(6), color: new Float32Array(6) };

  return {
    /** Whether the layer can draw (false while its program compiles; see glProgram.js). */
    ready,
    /**
     * Draws the first `count` instances of `instances` (see writeInstance).
     * @param {Float32Array} instances
     * @param {number} count
     * @param {ArrayLike<number>} viewProj
     * @param {Lights} lights
     */
    draw(instances, count, viewProj, lights) {
      if (count === 0) return;
      bound ??= bind();
      const { vao } = bound;
      const previousProgram = gl.getParameter(gl.CURRENT_PROGRAM);
      const depth = gl.isEnabled(gl.DEPTH_TEST);
      const blending = gl.isEnabled(gl.BLEND);
      const culling = gl.isEnabled(gl.CULL_FACE);
      gl.useProgram(program);
      gl.bindVertexArray(vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, instanceBuffer);
      if (instances.byteLength > capacity) {
        gl.bufferData(gl.ARRAY_BUFFER, instances.byteLength, gl.DYNAMIC_DRAW);
        capacity = instances.byteLength;
      }
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, instances, 0, count * INSTANCE_FLOATS);
      viewProj32.set(viewProj);
      gl.uniformMatrix4fv(bound.viewProj, false, viewProj32);
      gl.uniform3fv(bound.ambient, lights.ambient);
      lights.directions.forEach((d, j) => {
        const length = Math.hypot(d[0], d[1], d[2]);
        for (let k = 0; k < 3; k++) lightData.dir[j * 3 + k] = d[k] / length;
        lightData.color.set(lights.colors[j], j * 3);
      });
      gl.uniform3fv(bound.lightDir, lightData.dir);
      gl.uniform3fv(bound.lightColor, lightData.color);
      gl.enable(gl.DEPTH_TEST);
      gl.disable(gl.BLEND);
      gl.disable(gl.CULL_FACE);
      gl.drawElementsInstanced(gl.TRIANGLES, mesh.indices.length, indexType, 0, count);
      gl.bindVertexArray(null);
      gl.useProgram(previousProgram);
      if (!depth) gl.disable(gl.DEPTH_TEST);
      if (blending) gl.enable(gl.BLEND);
      if (culling) gl.enable(gl.CULL_FACE);
    },
  };
}
