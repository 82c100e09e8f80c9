import { describe, expect, it } from 'vitest';
import { createProgram } from '../../src/sketch/glProgram.js';

const COMPLETION_STATUS_KHR = 0x91b1;

/**
 * A WebGL2 context that records the calls the page's thread would wait on (every status
 * query), with or without KHR_parallel_shader_compile, whose compile finishes after `polls`
 * completion queries; `fails` is 'compile', 'link' or null.
 */
function fakeGl({ parallel = false, polls = 2, fails = null } = {}) {
  const waits = [];
  let asked = 0;
  const gl = {
    VERTEX_SHADER: 1,
    FRAGMENT_SHADER: 2,
    COMPILE_STATUS: 3,
    LINK_STATUS: 4,
    createProgram: () => ({ kind: 'program' }),
    createShader: (type) => ({ type }),
    shaderSource() {},
    compileShader() {},
    attachShader() {},
    linkProgram() {},
    getExtension: (name) =>
      parallel && name === 'KHR_parallel_shader_compile' ? { COMPLETION_STATUS_KHR } : null,
    getProgramParameter(_program, what) {
      if (what === COMPLETION_STATUS_KHR) return ++asked > polls;
      waits.push('link status');
      return fails === null;
    },
    getShaderParameter(shader, what) {
      waits.push('compile status');
      expect(what).toBe(3);
      return !(fails === 'compile' && shader.type === 2);
    },
    getShaderInfoLog: () => "ERROR: 0:3: 'vColour' : undeclared identifier",
    getProgramInfoLog: () => 'varying vNormal not written by the vertex shader',
  };
  return { gl, waits };
}

describe('createProgram', () => {
  it('asks nothing while compiling; without the extension, ready() is false once, then true', () => {
    const { gl, waits } = fakeGl();
    const { ready } = createProgram(gl, 'v', 'f', 'line');
    expect(waits).toEqual([]);
    expect(ready()).toBe(false);
    expect(waits).toEqual([]);
    expect(ready()).toBe(true);
    expect(waits).toEqual(['link status']);
    expect(ready()).toBe(true);
    expect(waits).toEqual(['link status']); // asked once
  });

  it('with KHR_parallel_shader_compile, polls without waiting until the compile is done', () => {
    const { gl, waits } = fakeGl({ parallel: true, polls: 3 });
    const { ready } = createProgram(gl, 'v', 'f', 'mesh');
    expect([ready(), ready(), ready()]).toEqual([false, false, false]);
    expect(waits).toEqual([]);
    expect(ready()).toBe(true);
    expect(waits).toEqual(['link status']);
  });

  it('throws the failing shader’s compiler log, naming the program', () => {
    const { gl } = fakeGl({ fails: 'compile' });
    const { ready } = createProgram(gl, 'v', 'f', 'mesh');
    ready();
    expect(() => ready()).toThrow("mesh shader: ERROR: 0:3: 'vColour' : undeclared identifier");
  });

  it('throws the linker’s log when both shaders compiled but the link failed', () => {
    const { gl } = fakeGl({ fails: 'link', parallel: true, polls: 0 });
    const { ready } = createProgram(gl, 'v', 'f', 'line');
    expect(() => ready()).toThrow('line program: varying vNormal not written by the vertex shader');
  });
});
