// The write-up's sections going into the page: each section's HTML (the build's, typeset) parsed
// a part a task, its figure slots replaced by the figures' elements, then the section appended
// in pieces between frames; a section the browser skips goes in with its form fields held out
// of the page. The figures themselves are made and driven by the scheduler (scheduler.js).
import { afterNextFrame, nextTask } from '../../tasks.js';
import { messageOf } from '../../state/messages.js';
import { PART_BREAK } from './parts.js';
import { FIGURES } from './slots.js';

/**
 * About how many elements of a section go into the page between two frames: `near` for a
 * section near the viewport, which the browser lays out as it goes in (the typeset math most
 * of it; see docs/benchmarks.json: longTasks.page.longest), `far` for one it skips
 * (`content-visibility: auto`), which costs only its insertion. A section is up to 4,400
 * elements.
 */
const PIECE = { near: 50, far: 1500 };

/** The number of elements in `node`, itself included. @param {Node} node */
const sizeOf = (node) => (node instanceof Element ? 1 + node.getElementsByTagName('*').length : 0); // prettier-ignore

/** The elements of the build's text that may go in a child at a time (a `.katex` is a span). */
const SPLIT = new Set(['UL', 'OL', 'DL', 'P', 'BLOCKQUOTE', 'TABLE', 'TBODY']);
/** The live figures' elements (sectionElement), which go in whole. */
const LIVE = new WeakSet();

/**
 * The insertions that put `nodes` back into `parent`, in order, each with its size: an element
 * of the text (SPLIT) larger than `piece` elements goes in empty, then its children, so that a
 * long list, table or paragraph is split too.
 * @param {Node} parent
 * @param {Node[]} nodes
 * @param {number} piece
 * @returns {Generator<{ parent: Node, node: Node, size: number }>}
 */
function* insertions(parent, nodes, piece) {
  for (const node of nodes) {
    const size = sizeOf(node);
    if (size > piece && SPLIT.has(node.nodeName) && !LIVE.has(node)) {
      const children = Array.from(node.childNodes);
      /** @type {Element} */ (node).replaceChildren();
      yield { parent, node, size: 1 };
      yield* insertions(node, children, piece);
    } else yield { parent, node, size };
  }
}

/**
 * The form fields (input, select, textarea) of the sections the browser skips, kept out of the
 * page behind stand-ins until their section is shown. Fields that go into the page have
 * Chromium look over the page's forms about 100 ms later (its autofill), and that look lays
 * out the whole section a field is in, skipped or not: a long task a section at 4× CPU
 * (docs/benchmarks.json: longTasks.page.longest), for controls not yet seen. They go back when
 * their section nears the viewport, before a jump or printing, or at the catch-up.
 */
export function createFieldHold() {
  /** @type {Map<Element, [Element, Element][]>} section → [stand-in, field] */
  const held = new Map();
  return {
    /**
     * Puts a stand-in in place of each field of `nodes`, the contents of `section`.
     * @param {Element} section
     * @param {Node[]} nodes
     */
    hold(section, nodes) {
      /** @type {[Element, Element][]} */
      const pairs = [];
      for (const node of nodes) {
        if (!(node instanceof Element)) continue;
        for (const field of Array.from(node.querySelectorAll('input, select, textarea'))) {
          const standIn = document.createElement('span');
          standIn.className = 'field-stand-in';
          field.replaceWith(standIn);
          pairs.push([standIn, field]);
        }
      }
      if (pairs.length) held.set(section, pairs);
    },
    /**
     * Puts back the fields of `section` (of every section: null).
     * @param {Element | null} section
     */
    release(section) {
      for (const [s, pairs] of held) {
        if (section && s !== section) continue;
        for (const [standIn, field] of pairs) standIn.replaceWith(field);
        held.delete(s);
      }
    },
    /** Puts back the fields of one section; returns false when none was held. */
    releaseNext() {
      const [section] = held.keys();
      if (section) this.release(section);
      return Boolean(section);
    },
  };
}

/**
 * Appends `section` to `article` in pieces (PIECE), a frame after each. Its id is in the page
 * from the first piece. A section the browser skips goes in with its fields held (`fields`).
 * @param {HTMLElement} article
 * @param {HTMLElement} section
 * @param {import('./shownSections.js').ShownSections} shown
 * @param {ReturnType<typeof createFieldHold>} fields
 */
export async function appendSection(article, section, shown, fields) {
  const children = Array.from(section.childNodes);
  section.replaceChildren();
  article.append(section);
  // The browser lays a `content-visibility: auto` element's contents out in the frame that
  // first finds whether it is near the viewport: the section goes in empty for that frame,
  // and the frame after, when the browser has said what it found (shownSections.js).
  await afterNextFrame();
  await afterNextFrame();
  const near = shown.isShown(section);
  const piece = near ? PIECE.near : PIECE.far;
  if (!near) fields.hold(section, children);
  let size = 0;
  for (const step of insertions(section, children, piece)) {
    if (size > 0 && size + step.size > piece) {
      await afterNextFrame();
      size = 0;
    }
    step.parent.appendChild(step.node);
    size += step.size;
  }
  await afterNextFrame();
}

/**
 * The faces of KaTeX's fonts the write-up's text uses (its CSS loads a face at its first use).
 * Loaded before the first section goes in: a face that arrived later would have the browser
 * lay the typeset sections out again, all in one frame.
 */
const MATH_FONTS = [
  '400 1em KaTeX_Main',
  '700 1em KaTeX_Main',
  'italic 400 1em KaTeX_Math',
  'italic 700 1em KaTeX_Math',
  '400 1em KaTeX_SansSerif',
  '400 1em KaTeX_Size1',
  '400 1em KaTeX_Size2',
];
/** The longest wait (ms) for the fonts: without them the sections still go in. */
const FONT_WAIT = 3000;

/** Resolves once MATH_FONTS are loaded, have failed, or FONT_WAIT ms have passed. */
export function mathFontsLoaded() {
  if (!document.fonts?.load) return Promise.resolve();
  const loads = Promise.all(MATH_FONTS.map((font) => document.fonts.load(font).catch(() => [])));
  return Promise.race([loads, new Promise((resolve) => setTimeout(resolve, FONT_WAIT))]);
}

/**
 * Resolves to the element of a rendered section (the build's HTML: the course's own text,
 * typeset by KaTeX at build time, so it is parsed as HTML) with each `[data-figure]` slot
 * replaced by its figure's element, from `figures.figureOf(name)` (which makes a figure the
 * first time and then gives the same one). Each part of the HTML (PART_BREAK) is parsed in a
 * task, and each figure is made in a task (a section's in one task were a long task at 4× CPU:
 * docs/benchmarks.json: longTasks.writeupShare.longest); the modules of the section's figures
 * are asked for at once (`figures.preload(name)`).
 * @param {{ html: string }} section
 * @param {{ preload: (name: string) => void,
 *   figureOf: (name: string) => Promise<import('./slots.js').Figure> }} figures
 */
export async function sectionElement(section, figures) {
  const [first, ...rest] = section.html.split(PART_BREAK);
  const template = document.createElement('template');
  template.innerHTML = first;
  const element = /** @type {HTMLElement} */ (template.content.firstElementChild);
  for (const part of rest) {
    await nextTask();
    // The section's other blocks (the last part ends with its stray `</section>`).
    const more = document.createElement('template');
    more.innerHTML = part;
    element.append(more.content);
  }
  const slots = /** @type {HTMLElement[]} */ (
    Array.from(element.querySelectorAll('[data-figure]'))
  );
  for (const slot of slots) figures.preload(slot.dataset.figure ?? '');
  for (const slot of slots) {
    await nextTask();
    const name = slot.dataset.figure ?? '';
    try {
      const figure = await figures.figureOf(name);
      LIVE.add(figure.element);
      slot.replaceWith(figure.element);
    } catch (err) {
      // A figure that cannot be made (its module not fetched: offline after an update, a
      // file gone from the site) says so in its place; the rest of the section goes in.
      slot.replaceWith(missingFigure(name, err));
    }
  }
  return element;
}

/**
 * What stands in the place of figure `name` when it could not be made (`err`): a sentence
 * naming the figure and why. It carries `data-figure-error` (the name).
 * @param {string} name
 * @param {unknown} err
 */
export function missingFigure(name, err) {
  const what = Object.hasOwn(FIGURES, name) ? FIGURES[name].description : name;
  const note = document.createElement('p');
  note.className = 'part-error';
  note.setAttribute('role', 'note');
  note.dataset.figureError = name;
  note.textContent = `The figure “${what}” could not be loaded (${messageOf(err)}). Reload the page to try again.`; // prettier-ignore
  return note;
}
