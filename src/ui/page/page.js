// The class page around the sketch: "Save and share", the live views (plots, φ-ball) and the
// write-up (sections 1–7, writeup/*.md typeset by the build: build/writeup.js) with its live
// figures. One entry point, initPage(app), called from src/main.js once `app` exists. The
// figures follow the store's events (src/ui/page/liveFigures.js has their one contract).
import { afterNextFrame, nextTask } from '../../tasks.js';
import 'katex/dist/katex.min.css';
import '../../styles/page.css';
// The live figures' own formulas (the step-through's matrices, table headers) are typeset in
// the browser; the write-up's text comes typeset from the build.
import './tex.js';
import sections from 'virtual:writeup';
import { browserStorage } from '../../state/storage.js';
import { messageOf } from '../../state/messages.js';
import { createSharingToolbar, createStatus } from '../sharing/index.js';
import { h } from '../dom.js';
import { slowFactsSteps } from './facts.js';
import { renderSectionsBeforeJumps } from './jumps.js';
import { PART_BREAK } from './parts.js';
import { watchShownSections } from './shownSections.js';
import { idle } from '../lazy.js';
import { createLiveFigures } from './liveFigures.js';
import { createPresentToggle } from './present.js';

/**
 * @typedef {import('../sharing/sharing.js').Status} Status
 * @typedef {ReturnType<typeof createLiveFigures>} LiveFigures
 */

/** Milliseconds of quiet after a change before the slower figures are recomputed. */
const SLOW_DELAY = 150;
/**
 * A refresh of the live views that took longer than this (ms) is too slow to repeat at every
 * animation frame of a drag (a long path's takes far longer, mostly diagnosing the direct-R
 * frames: docs/benchmarks.json: limits.16x8.writeup); the views then wait for the end of the
 * drag (the store's 'gesture' event) or, outside a drag, for a pause of PAUSE_DELAY ms in the
 * changes, and the sketch keeps its frame rate.
 */
const FRAME_BUDGET = 6;
const PAUSE_DELAY = 150;

/**
 * A pass over the figures yields to the browser once it has run this long (ms), so that no
 * task of the write-up holds the main thread for long (the bench: bench/longTasks.js).
 */
const SLICE = 12;
/** Milliseconds without a change after which far figures catch up anyway (catchUpLater). */
const CATCH_UP = 5000;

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
function createFieldHold() {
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
 * Which of the figures that follow the playback time are on the screen. While playing, only
 * those are drawn each frame: a canvas redrawn near but off the screen (the φ-ball's) adds to
 * every playing frame (at 4× CPU it added a large share to a playing load's total blocking
 * time, docs/benchmarks.json: longTasks.page.blocking). `onShown(figure)` is called when one
 * comes into view.
 * @param {(figure: import('./liveFigures.js').Figure) => void} onShown
 */
function watchOnScreen(onShown) {
  /** @type {WeakSet<import('./liveFigures.js').Figure>} */
  const visible = new WeakSet();
  /** @type {WeakMap<Element, import('./liveFigures.js').Figure>} */
  const figureOf = new WeakMap();
  const observer =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver((entries) => {
          for (const entry of entries) {
            const figure = figureOf.get(entry.target);
            if (!figure) continue;
            // A figure without a box of its own (display: contents, the plots) is taken as
            // on the screen: its parts are not watched.
            const { width, height } = entry.boundingClientRect;
            if (!entry.isIntersecting && (width > 0 || height > 0)) visible.delete(figure);
            else if (!visible.has(figure)) {
              visible.add(figure);
              onShown(figure);
            }
          }
        });
  return {
    /** @param {import('./liveFigures.js').Figure} figure */
    watch(figure) {
      if (figureOf.has(figure.element)) return;
      figureOf.set(figure.element, figure);
      if (observer) observer.observe(figure.element);
      else visible.add(figure);
    },
    /** @param {import('./liveFigures.js').Figure} figure */
    has: (figure) => visible.has(figure),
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
async function appendSection(article, section, shown, fields) {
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
function mathFontsLoaded() {
  if (!document.fonts?.load) return Promise.resolve();
  const loads = Promise.all(MATH_FONTS.map((font) => document.fonts.load(font).catch(() => [])));
  return Promise.race([loads, new Promise((resolve) => setTimeout(resolve, FONT_WAIT))]);
}

/**
 * Resolves to the element of a rendered section (the build's HTML: the course's own text,
 * typeset by KaTeX at build time, so it is parsed as HTML) with each `[data-figure]` slot
 * replaced by its figure's element; a figure is made the first time its slot goes in, and kept
 * in `figures`. Each part of the HTML (PART_BREAK) is parsed in a task, and each figure is
 * made in a task (a section's in one task were a long task at 4× CPU: docs/benchmarks.json:
 * longTasks.writeupShare.longest).
 * @param {{ html: string }} section
 * @param {Record<string, () => import('./liveFigures.js').Figure>} factories
 * @param {Map<string, import('./liveFigures.js').Figure>} figures
 */
async function sectionElement(section, factories, figures) {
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
  for (const slot of Array.from(element.querySelectorAll('[data-figure]'))) {
    const name = /** @type {HTMLElement} */ (slot).dataset.figure ?? '';
    const make = factories[name];
    if (!make) throw new Error(`The write-up places a figure "${name}" the page does not have`);
    if (!figures.has(name)) {
      await nextTask();
      figures.set(name, make());
    }
    const figure = /** @type {import('./liveFigures.js').Figure} */ (figures.get(name));
    LIVE.add(figure.element);
    slot.replaceWith(figure.element);
  }
  return element;
}

/**
 * Computes the write-up's slower figures in small batches between frames, so the page stays
 * responsive, once the reader comes near either of their notes (a page load never pays for
 * them), and fills the notes; sets `root.dataset.slowFacts` to 'ready' when done.
 * @param {HTMLElement} root
 * @param {LiveFigures['notes']} notes
 * @param {Status} status
 */
function fillSlowFactsWhenNear(root, notes, status) {
  const targets = [notes.crossingsNote.element, notes.reDerivingNote.element];
  if (typeof IntersectionObserver !== 'function') {
    fillSlowFacts(root, notes, status);
    return;
  }
  const observer = new IntersectionObserver(
    (entries) => {
      if (!entries.some((e) => e.isIntersecting)) return;
      observer.disconnect();
      fillSlowFacts(root, notes, status);
    },
    { rootMargin: '600px 0px' },
  );
  for (const target of targets) observer.observe(target);
}

/**
 * Computes the slower figures in batches between frames and fills their notes.
 * @param {HTMLElement} root
 * @param {LiveFigures['notes']} notes
 * @param {Status} status
 */
function fillSlowFacts(root, { crossingsNote, reDerivingNote }, status) {
  const steps = slowFactsSteps();
  const next = () => {
    try {
      const step = steps.next();
      if (!step.done) {
        setTimeout(next, 0);
        return;
      }
      const { crossings, reDeriving, angles, sets } = step.value;
      if (!crossings || !reDeriving) throw new Error('the experiments gave no result');
      crossingsNote.fill(crossings, angles);
      reDerivingNote.fill(reDeriving, sets);
      root.dataset.slowFacts = 'ready';
    } catch (err) {
      status.error(
        `The write-up's figures on random keyframes could not be computed: ${messageOf(err)}`,
      );
    }
  };
  setTimeout(next, 0);
}

/**
 * Builds the page into `root` (default #writeup) and keeps every live part in step with `app`;
 * `savedWork` is the saved-work session main.js started before the write-up (startSavedWork). The sections go in one task each, those near the
 * viewport in several (appendSection); resolves, once they
 * are all in, to the parts and `stats` ({ updateMs, slowMs }).
 * @param {import('../../app.js').PoseApp} app the store
 * @param {{ root?: HTMLElement, storage?: any, location?: Location, status?: Status,
 *   savedWork: ReturnType<typeof import('../sharing/session.js').startSavedWork> }} options
 */
export async function initPage(
  app,
  {
    root = /** @type {HTMLElement} */ (document.getElementById('writeup')),
    storage = browserStorage(),
    location = window.location,
    status = createStatus(),
    savedWork,
  },
) {
  // The chunk's evaluation, the page's making and the fonts' loading are tasks of their own
  // (one task of them was a long task at 4× CPU:
  // docs/benchmarks.json: longTasks.writeupShare.longest).
  await nextTask();
  const toolbar = createSharingToolbar(app, {
    status,
    location,
    savingOff: !storage,
    extras: [createPresentToggle(storage)],
  });
  const {
    live: views,
    factories,
    notes,
  } = createLiveFigures(app, {
    status,
    onShowSameAxis: () => {
      app.loadPreset('same-axis');
      app.setScheme('four-point');
      status.info('Loaded “Same axis” with 4-point: see the angular-speed plot.');
    },
  });
  /** @type {Map<string, import('./liveFigures.js').Figure>} */
  const figures = new Map(Object.entries(views));

  const live = h(
    'section',
    { id: 'live', class: 'live', 'aria-labelledby': 'live-title' },
    h('h2', { id: 'live-title' }, 'Live views'),
    h(
      'p',
      { class: 'toolbar-note' },
      'For the scheme shown in the sketch (and the comparison scheme in compare mode). ',
      'The lines follow the animation; dashed lines mark jumps across θ = π.',
    ),
    h('div', { class: 'live-grid' }, views.plots.element, views.ball.element),
  );
  const contents = h(
    'nav',
    { class: 'contents', 'aria-label': 'Sections' },
    h(
      'ol',
      {},
      sections.map((s) => h('li', {}, h('a', { href: `#${s.id}` }, s.title))),
    ),
  );
  const article = h('article', { class: 'writeup' }, contents);
  /**
   * The figure passes owed by figures in sections the browser skips, paid when the section
   * nears the viewport (shownSections.js): figure → the methods owed.
   * @type {Map<import('./liveFigures.js').Figure, Set<'update' | 'updateSlow'>>}
   */
  const owed = new Map();
  const fields = createFieldHold();
  const onScreen = watchOnScreen((figure) => {
    if (app.playing && shown.isShown(figure.element)) figure.setTime?.(playbackTime());
  });
  const shown = watchShownSections(article, {
    onShown: (section) => {
      fields.release(section);
      payOwed(section);
    },
  });
  root.replaceChildren(toolbar, live, article);
  renderSectionsBeforeJumps(root, { onRenderAll: () => shown.showAll() });
  // Printing renders every section: the figures are brought up to date first.
  window.addEventListener('beforeprint', () => {
    fields.release(null);
    payOwed(null, { now: true });
  });

  if (import.meta.hot) {
    // `npm run dev`: a saved section file comes back typeset (build/writeup.js); its figures
    // move into the new text, still live. Heard from before the first section goes in, so a
    // save while the sections are still going in is not missed: one not yet in goes in as saved.
    import.meta.hot.on('writeup:section', (/** @type {{ id: string, html: string }} */ s) => {
      const k = sections.findIndex((x) => x.id === s.id);
      if (k >= 0) sections[k] = { ...sections[k], ...s };
      const old = document.getElementById(s.id);
      if (old) fields.release(old);
      sectionElement(s, factories, figures).then((element) => old?.replaceWith(element));
    });
  }
  // One section a task, its figures made with it: no task of the write-up holds the main
  // thread for the whole text.
  // The bench's mark (bench/longTasks.js): where the write-up's own tasks begin.
  performance.mark('writeup-sections');
  await nextTask();
  await mathFontsLoaded();
  for (const section of sections) {
    await nextTask();
    await appendSection(article, await sectionElement(section, factories, figures), shown, fields);
    for (const figure of figures.values()) if (figure.setTime) onScreen.watch(figure);
  }
  fillSlowFactsWhenNear(root, notes, status);

  const stats = { updateMs: 0, slowMs: 0 };
  /** @type {Record<'update' | 'updateSlow', number>} */
  const generation = { update: 0, updateSlow: 0 };
  /**
   * Runs `method` of every figure, yielding between figures once a slice of SLICE ms is used
   * (a new pass of the same method started meanwhile replaces this one). Resolves to the
   * milliseconds the figures took, or null when replaced.
   * @param {'update' | 'updateSlow'} method
   */
  const runPass = async (method) => {
    const id = ++generation[method];
    let slice = performance.now();
    let total = 0;
    for (const figure of [...figures.values()]) {
      const run = figure[method];
      if (!run) continue;
      if (!shown.isShown(figure.element)) {
        owe(figure, method);
        continue;
      }
      if (performance.now() - slice > SLICE) {
        await nextTask();
        if (id !== generation[method]) return null;
        slice = performance.now();
      }
      const start = performance.now();
      runFigure(figure, method);
      total += performance.now() - start;
    }
    return id === generation[method] ? total : null;
  };

  /**
   * The playback time in keyframe intervals, as the figures' setTime takes it. (A declaration:
   * payOwed, which calls it, runs from the first section on, before this line.)
   */
  function playbackTime() {
    return (app.frameIndex ?? 0) / 2 ** app.levels;
  }
  /**
   * Runs `method` of `figure`; it is then no longer owed.
   * @param {import('./liveFigures.js').Figure} figure
   * @param {'update' | 'updateSlow'} method
   */
  function runFigure(figure, method) {
    owed.get(figure)?.delete(method);
    try {
      figure[method]?.(app);
    } catch (err) {
      status.error(`The live figures could not be updated. ${messageOf(err)}`);
    }
  }
  /**
   * Records that `figure`, in a skipped section, has not run `method`.
   * @param {import('./liveFigures.js').Figure} figure
   * @param {'update' | 'updateSlow'} method
   */
  function owe(figure, method) {
    const methods = owed.get(figure) ?? new Set();
    owed.set(figure, methods.add(method));
    figure.element.closest('.writeup-section')?.setAttribute('data-figures-owed', '');
    catchUpLater();
  }
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let catchUpTimer;
  /**
   * After CATCH_UP ms without a change, the figures still owed are brought up to date anyway,
   * one when the browser is idle, so that a far figure's text is true for a reader who does
   * not scroll to it (a screen reader, find-in-page); loading and drags do not pay for it.
   */
  function catchUpLater() {
    clearTimeout(catchUpTimer);
    catchUpTimer = setTimeout(() => idle(catchUpOne), CATCH_UP);
  }
  function catchUpOne() {
    const [figure] = owed.keys();
    if (!figure) {
      if (fields.releaseNext()) idle(catchUpOne);
      return;
    }
    const section = figure.element.closest('.writeup-section');
    if (section) fields.release(section);
    payFigures([figure], { now: true }).then(() => {
      figure.setTime?.(playbackTime());
      // On until no figure is owed and no section holds fields.
      idle(catchUpOne);
    });
  }
  /**
   * Brings the figures of `section` (of every section: null) up to date and gives them the
   * playback time, yielding between figures once a slice of SLICE ms is used (`now`: at once,
   * for printing). A section with no figure owed left loses its `data-figures-owed`.
   * @param {Element | null} section
   * @param {{ now?: boolean }} [options]
   */
  async function payOwed(section, { now = false } = {}) {
    const inSection = (/** @type {import('./liveFigures.js').Figure} */ f) =>
      !section || section.contains(f.element);
    await payFigures([...owed.keys()].filter(inSection), { now });
    const t = playbackTime();
    for (const figure of figures.values()) if (inSection(figure)) figure.setTime?.(t);
  }
  /**
   * Runs what each of `due` owes, yielding as payOwed says; then the sections with no figure
   * owed lose their `data-figures-owed`.
   * @param {import('./liveFigures.js').Figure[]} due
   * @param {{ now: boolean }} options
   */
  async function payFigures(due, { now }) {
    let slice = performance.now();
    for (const method of /** @type {const} */ (['update', 'updateSlow'])) {
      for (const figure of due) {
        if (!owed.get(figure)?.has(method)) continue;
        if (!now && performance.now() - slice > SLICE) {
          await nextTask();
          slice = performance.now();
          if (!owed.get(figure)?.has(method)) continue;
        }
        runFigure(figure, method);
      }
    }
    for (const figure of due) if (owed.get(figure)?.size === 0) owed.delete(figure);
    for (const s of Array.from(article.querySelectorAll('[data-figures-owed]'))) {
      if (![...owed.keys()].some((f) => s.contains(f.element))) s.removeAttribute('data-figures-owed'); // prettier-ignore
    }
  }

  /** Brings every figure up to date with the keyframes and settings. */
  const refresh = async () => {
    const ms = await runPass('update');
    if (ms === null) return;
    stats.updateMs = ms;
    root.dataset.updateMs = ms.toFixed(2);
    showTime();
  };
  /** The slower figures: invariance for every scheme, the repaired direct-R, smoothness. */
  const refreshSlow = async () => {
    const ms = await runPass('updateSlow');
    if (ms === null) return;
    stats.slowMs = ms;
    root.dataset.slowMs = ms.toFixed(2);
    root.dataset.updated = String(Number(root.dataset.updated ?? 0) + 1);
  };
  /** Playback time, in keyframe intervals, to every figure that follows it. */
  const showTime = () => {
    timeDue = false;
    const t = playbackTime();
    const playing = app.playing;
    for (const figure of figures.values()) {
      // A figure in a skipped section is given the time when its section is shown (payOwed);
      // while playing, one off the screen when it comes on it, or when playback stops.
      if (!figure.setTime || !shown.isShown(figure.element)) continue;
      if (!playing || onScreen.has(figure)) figure.setTime(t);
    }
  };

  let fastDue = false;
  let slowDue = false;
  let frameRequested = false;
  let timeDue = false;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let fastTimer;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let slowTimer;
  const heavy = () => Math.max(stats.updateMs, stats.slowMs) > FRAME_BUDGET;
  // At most one animation frame is requested at a time, and only when something is due.
  const onFrame = () => {
    frameRequested = false;
    if (fastDue && !(app.inGesture && stats.updateMs > FRAME_BUDGET)) {
      fastDue = false;
      clearTimeout(fastTimer);
      refresh();
    } else if (timeDue) showTime();
  };
  const requestFrame = () => {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(onFrame);
  };
  const scheduleSlow = () => {
    clearTimeout(slowTimer);
    slowDue = true;
    slowTimer = setTimeout(() => {
      // Held until the gesture's end when it would cost the drag its frame rate.
      if (app.inGesture && heavy()) return;
      slowDue = false;
      refreshSlow();
    }, SLOW_DELAY);
  };
  const markDirty = () => {
    fastDue = true;
    if (stats.updateMs <= FRAME_BUDGET) requestFrame();
    else if (!app.inGesture) {
      // A slow refresh outside a drag (keys held down, a slider) waits for a pause.
      clearTimeout(fastTimer);
      fastTimer = setTimeout(requestFrame, PAUSE_DELAY);
    }
    scheduleSlow();
  };
  const gestureEnded = () => {
    if (fastDue) requestFrame();
    if (slowDue) scheduleSlow();
  };

  // Only keyframes and settings change what the figures show; view changes include the page's
  // own overlays, which must not trigger a recomputation of themselves.
  app.subscribe((_app, change) => {
    if (change.kind === 'keyframes' || change.kind === 'settings') markDirty();
    else if (change.kind === 'playback') {
      timeDue = true;
      requestFrame();
    } else if (change.kind === 'gesture') gestureEnded();
  });
  markDirty();

  return { status, figures, stats, refresh, savedWork };
}
