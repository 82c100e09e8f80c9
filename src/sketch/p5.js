// p5 assembled from its modules without the friendly-error system: the page must make no
// request off its origin (the FES fetches translations from a CDN, see build/p5-offline.js),
// and in a bundled build the FES stack parser can throw inside calls it wants to warn about.
// The module list follows p5/dist/app.js, less friendly_errors and the WebGPU renderer.
import { nextTask } from '../tasks.js';
import p5 from 'p5/core';
import shape from 'p5/shape';
import accessibility from 'p5/accessibility';
import color from 'p5/color';
import data from 'p5/data';
import dom from 'p5/dom';
import events from 'p5/events';
import image from 'p5/image';
import io from 'p5/io';
import math from 'p5/math';
import utilities from 'p5/utilities';
import webgl from 'p5/webgl';
import type from 'p5/type';

/** p5's modules, added to it in this order. */
const MODULES = [shape, accessibility, color, data, dom, events, image, io, math, utilities, webgl, type]; // prettier-ignore
let added = 0;
p5.disableFriendlyErrors = true;

/**
 * Resolves to p5 with all its modules, each added in a task of its own (all in one task, they
 * were most of the page's longest task at load under Lighthouse's mobile audit, 4× CPU:
 * bench/lighthouse.js).
 * @returns {Promise<typeof p5>}
 */
export async function loadP5() {
  while (added < MODULES.length) {
    await nextTask();
    if (added < MODULES.length) MODULES[added++](p5);
  }
  return p5;
}

/** p5 with all its modules, added now (the bare p5 page of the benchmarks, bench/bare). */
export function p5WithModules() {
  while (added < MODULES.length) MODULES[added++](p5);
  return p5;
}
