// The class page around the sketch: "Save and share", the live views (plots, φ-ball) and the
// write-up (sections 1–7, writeup/*.md typeset by the build: build/writeup.js) with its live
// figures. One entry point, initPage(app), called from src/main.js once `app` exists. The
// sections go in as sections.js puts them; the figures (the registry: slots.js) are made and
// follow the store's events as scheduler.js runs them.
import { nextTask } from '../../tasks.js';
import 'katex/dist/katex.min.css';
import '../../styles/page.css';
// The live figures' own formulas (the step-through's matrices, table headers) are typeset in
// the browser; the write-up's text comes typeset from the build.
import './tex.js';
import sections from 'virtual:writeup';
import { browserStorage } from '../../state/storage.js';
import { createSharingToolbar, createStatus } from '../sharing/index.js';
import { h } from '../dom.js';
import { renderSectionsBeforeJumps } from './jumps.js';
import { returnToPlace } from './place.js';
import { watchShownSections } from './shownSections.js';
import { createPresentToggle } from './present.js';
import { createScheduler } from './scheduler.js';
import { appendSection, createFieldHold, mathFontsLoaded, sectionElement } from './sections.js';
import { LIVE_NAMES } from './slots.js';
// The live views are made as the page starts: their module is fetched with this one, not
// after it starts.
import './figures/liveViews.js';

/** @typedef {import('../sharing/sharing.js').Status} Status */

/**
 * Builds the page into `root` (default #writeup) and keeps every live part in step with `app`;
 * `savedWork` is the saved-work session main.js started before the write-up (startSavedWork).
 * The sections go in one task each, those near the viewport in several (appendSection);
 * resolves, once they are all in, to the parts and `stats` ({ updateMs, slowMs }).
 * @param {import('../../app.js').PoseApp} app the store
 * @param {{ root?: HTMLElement, storage?: Storage | null, location?: Location, status?: Status,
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
  const contents = h(
    'nav',
    { class: 'contents', id: 'contents', 'aria-label': 'Sections' },
    h(
      'ol',
      {},
      sections.map((s) => h('li', {}, h('a', { href: `#${s.id}` }, s.title))),
    ),
  );
  const article = h('article', { class: 'writeup' }, contents);
  const fields = createFieldHold();
  // The parts' events are heard on `root`: the live views are outside the article.
  const shown = watchShownSections(root, {
    onShown: (section) => {
      fields.release(section);
      scheduler.payOwed(section);
    },
  });
  const scheduler = createScheduler({ app, status, root, shown, fields });
  // The write-up's figures' modules are asked for now, so that they load while the live
  // views and the first sections go in: one a task, as each asks for its own files (a
  // `modulepreload` link each); all in one task, they were a long task of the load in
  // Lighthouse's mobile traces (bench/lighthouse.js --save).
  (async () => {
    for (const name of sections.flatMap((section) => section.figures)) {
      scheduler.preload(name);
      await nextTask();
    }
  })();
  const views = await Promise.all(LIVE_NAMES.map((name) => scheduler.figureOf(name)));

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
    h(
      'div',
      { class: 'live-grid' },
      views.map((view) => view.element),
    ),
  );
  root.replaceChildren(toolbar, live, article);
  scheduler.placed();
  const jumps = renderSectionsBeforeJumps(root, { onRenderAll: () => shown.showAll() });
  // Reloaded or returned to: the reader's place comes back once its part is in.
  const place = returnToPlace(root, {
    tabStorage: browserStorage(window, 'sessionStorage'),
    renderAll: jumps.renderAll,
  });
  // Opened at the live views' address, or left in the toolbar or the live views: they are in.
  jumps.arrived(root);
  place.arrived(root);
  // Printing renders every section: the figures are brought up to date first.
  window.addEventListener('beforeprint', () => {
    fields.release(null);
    scheduler.payOwed(null, { now: true });
  });

  if (import.meta.hot) {
    // `npm run dev`: a saved section file comes back typeset (build/writeup.js); its figures
    // move into the new text, still live. Heard from before the first section goes in, so a
    // save while the sections are still going in is not missed: one not yet in goes in as saved.
    import.meta.hot.on('writeup:section', (/** @type {(typeof sections)[number]} */ s) => {
      const k = sections.findIndex((x) => x.id === s.id);
      if (k >= 0) sections[k] = { ...sections[k], ...s };
      const old = document.getElementById(s.id);
      if (old) fields.release(old);
      sectionElement(s, scheduler).then((element) => {
        old?.replaceWith(element);
        scheduler.placed();
      });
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
    const element = await sectionElement(section, scheduler);
    await appendSection(article, element, shown, fields);
    scheduler.placed();
    // Opened at the address of this section or of something in it (or left there): the page
    // goes to it.
    jumps.arrived(element);
    place.arrived(element);
  }
  scheduler.start();
  // Opened at the address of a part below the write-up (or left there): the write-up has
  // pushed it down.
  jumps.arrived(document.body);
  place.allIn();
  place.arrived(document.body);
  const { figures, stats, refresh } = scheduler;
  return { status, figures, stats, refresh, savedWork };
}
