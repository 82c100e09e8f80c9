// p5 assembled from its modules without the friendly-error system: the page must make no
// request off its origin (the FES fetches translations from a CDN, see build/p5-offline.js),
// and in a bundled build the FES stack parser can throw inside calls it wants to warn about.
// The module list follows p5/dist/app.js, less friendly_errors and the WebGPU renderer.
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

for (const addon of [
  shape,
  accessibility,
  color,
  data,
  dom,
  events,
  image,
  io,
  math,
  utilities,
  webgl,
  type,
]) {
  addon(p5);
}
p5.disableFriendlyErrors = true;

export default p5;
