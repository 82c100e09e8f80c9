// A raw WebGL2 layer drawing line batches as screen-space quads (any width, anti-aliased
// edges) with one instanced draw call per batch. It shares p5's canvas and depth buffer but
// keeps its own program and vertex array object, so p5's attribute bookkeeping (which lives in
// the default vertex array) is untouched. p5 caches the program it last bound and the blend
// switch, so both are restored after drawing.
import { createProgram } from './glProgram.js';
import { SEGMENT_BYTES } from './lineBatch.js';

/** @typedef {import('./lineBatch.js').LineBatch} LineBatch */

const VERTEX = `#version 300 es
in vec2 aCorner;      // x: 0 at the start, 1 at the end; y: -1 or +1 across the line
in vec3 aStart;
in vec3 aEnd;
in float aWidth;      // CSS pixels
in vec4 aColor;       // premultiplied
uniform mat4 uViewProj;
uniform vec2 uViewport;  // drawing-buffer pixels
uniform float uDensity;  // drawing-buffer pixels per CSS pixel
out vec4 vColor;
out float vAcross;
out float vHalf;
void main() {
  vec4 p0 = uViewProj * vec4(aStart, 1.0);
  vec4 p1 = uViewProj * vec4(aEnd, 1.0);
  // Keep both ends in front of the camera so the screen direction stays defined.
  p0.w = max(p0.w, 1e-4);
  p1.w = max(p1.w, 1e-4);
  vec2 s0 = p0.xy / p0.w * uViewport * 0.5;
  vec2 s1 = p1.xy / p1.w * uViewport * 0.5;
  vec2 dir = s1 - s0;
  float len = length(dir);
  dir = len > 1e-5 ? dir / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  float halfWidth = 0.5 * aWidth * uDensity;
  float reach = halfWidth + 1.0;  // one more pixel for the soft edge
  vec4 p = mix(p0, p1, aCorner.x);
  vec2 offset = normal * aCorner.y * reach + dir * (aCorner.x * 2.0 - 1.0) * halfWidth;
  p.xy += offset / (uViewport * 0.5) * p.w;
  gl_Position = p;
  vColor = aColor;
  vAcross = aCorner.y * reach;
  vHalf = halfWidth;
}`;

const FRAGMENT = `#version 300 es
precision mediump float;
in vec4 vColor;
in float vAcross;
in float vHalf;
out vec4 outColor;
void main() {
  float coverage = clamp(vHalf + 0.5 - abs(vAcross), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  outColor = vColor * coverage;
}`;

/**
 * Creates the layer on a WebGL2 context. Returns { ready(), draw(batch, viewProj, density) }:
 * uploads the batch when its version changed since the last draw, then draws it.
 * @param {WebGL2RenderingContext | WebGLRenderingContext} context p5's drawingContext
 */
export function createLineLayer(context) {
  if (
    typeof WebGL2RenderingContext === 'undefined' ||
    !(context instanceof WebGL2RenderingContext)
  ) {
    throw new Error('the line layer needs a WebGL2 context');
  }
  const gl = context;
  const { program, ready } = createProgram(gl, VERTEX, FRAGMENT, 'line');
  /** @param {string} name */
  const loc = (name) => gl.getAttribLocation(program, name);
  // Looked up at the first draw, once the program is linked (glProgram.js).
  /** @type {{ viewProj: WebGLUniformLocation | null, viewport: WebGLUniformLocation | null, density: WebGLUniformLocation | null } | null} */
  let uniforms = null;
  const corners = new Float32Array([0, -1, 1, -1, 1, 1, 0, -1, 1, 1, 0, 1]);
  const cornerBuffer = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, cornerBuffer);
  gl.bufferData(gl.ARRAY_BUFFER, corners, gl.STATIC_DRAW);
  const viewProj32 = new Float32Array(16);

  // One vertex array and instance buffer per batch, created on first use.
  /** @type {WeakMap<LineBatch, { vao: WebGLVertexArrayObject, buffer: WebGLBuffer, version: number, capacity: number }>} */
  const slots = new WeakMap();
  /** @param {LineBatch} batch */
  function slotFor(batch) {
    let slot = slots.get(batch);
    if (slot) return slot;
    const vao = gl.createVertexArray();
    const buffer = gl.createBuffer();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, cornerBuffer);
    gl.enableVertexAttribArray(loc('aCorner'));
    gl.vertexAttribPointer(loc('aCorner'), 2, gl.FLOAT, false, 0, 0);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    /**
     * @param {string} name
     * @param {number} size
     * @param {number} type
     * @param {boolean} normalized
     * @param {number} offset
     */
    const attrib = (name, size, type, normalized, offset) => {
      const l = loc(name);
      gl.enableVertexAttribArray(l);
      gl.vertexAttribPointer(l, size, type, normalized, SEGMENT_BYTES, offset);
      gl.vertexAttribDivisor(l, 1);
    };
    attrib('aStart', 3, gl.FLOAT, false, 0);
    attrib('aEnd', 3, gl.FLOAT, false, 12);
    attrib('aWidth', 1, gl.FLOAT, false, 24);
    attrib('aColor', 4, gl.UNSIGNED_BYTE, true, 28);
    gl.bindVertexArray(null);
    slot = { vao, buffer, version: -1, capacity: 0 };
    slots.set(batch, slot);
    return slot;
  }

  return {
    /** Whether the layer can draw (false while its program compiles; see glProgram.js). */
    ready,
    /**
     * Draws `batch` with the camera's projection · view matrix (column-major).
     * @param {LineBatch} batch
     * @param {ArrayLike<number>} viewProj
     * @param {number} [density] drawing-buffer pixels per CSS pixel
     */
    draw(batch, viewProj, density = 1) {
      if (batch.count === 0) return;
      uniforms ??= {
        viewProj: gl.getUniformLocation(program, 'uViewProj'),
        viewport: gl.getUniformLocation(program, 'uViewport'),
        density: gl.getUniformLocation(program, 'uDensity'),
      };
      const slot = slotFor(batch);
      const blending = gl.isEnabled(gl.BLEND);
      const previousProgram = gl.getParameter(gl.CURRENT_PROGRAM);
      gl.useProgram(program);
      gl.bindVertexArray(slot.vao);
      if (slot.version !== batch.version) {
        gl.bindBuffer(gl.ARRAY_BUFFER, slot.buffer);
        const bytes = batch.count * SEGMENT_BYTES;
        if (bytes > slot.capacity) {
          gl.bufferData(gl.ARRAY_BUFFER, batch.buffer, gl.DYNAMIC_DRAW);
          slot.capacity = batch.buffer.byteLength;
        } else {
          gl.bufferSubData(gl.ARRAY_BUFFER, 0, batch.u8, 0, bytes);
        }
        slot.version = batch.version;
        batch.dirty = null;
      } else if (batch.dirty) {
        // Segments rewritten in place (a drag): only their bytes go to the GPU.
        const [from, to] = batch.dirty;
        gl.bindBuffer(gl.ARRAY_BUFFER, slot.buffer);
        gl.bufferSubData(
          gl.ARRAY_BUFFER,
          from * SEGMENT_BYTES,
          batch.u8,
          from * SEGMENT_BYTES,
          (to - from + 1) * SEGMENT_BYTES,
        );
        batch.dirty = null;
      }
      viewProj32.set(viewProj);
      gl.uniformMatrix4fv(uniforms.viewProj, false, viewProj32);
      gl.uniform2f(uniforms.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.uniform1f(uniforms.density, density);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, batch.count);
      gl.bindVertexArray(null);
      gl.useProgram(previousProgram);
      if (!blending) gl.disable(gl.BLEND);
    },
  };
}
