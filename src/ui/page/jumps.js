// Jumps within the write-up. Its sections far from the viewport are skipped and hold an
// estimated height (content-visibility: auto in src/styles/page.css), so a jump to an in-page
// link's target would land where the estimates put it, sections away on a phone. A `#state=`
// fragment is a shared setup (src/state/links.js, opened by the saved-work session), not a
// section to jump to.
import { isLinkHash } from '../../state/links.js';

/**
 * The element a `#fragment` names, or null (also for a fragment that is not valid %-encoding).
 * @param {Document} doc
 * @param {string} hash
 */
function targetOf(doc, hash) {
  if (isLinkHash(hash)) return null;
  let id = hash.slice(1);
  try {
    id = decodeURIComponent(id);
  } catch {
    // Not %-encoded text: the id is the fragment as it is written.
  }
  return id ? doc.getElementById(id) : null;
}

/**
 * Before the first jump (an in-page link followed by click or Enter, or a new #fragment in
 * the address), renders every section of `root` for good (`root.sections-rendered`, one
 * layout of the whole write-up), so that the jump lands on its target; then calls
 * `onRenderAll`. The page opened at a section's address (`page#smoothness`) has no section
 * yet when the browser looks for it: `arrived(section)`, called once a section is in, makes
 * that jump when the section holds the address's target and the reader has not scrolled.
 * @param {HTMLElement} root
 * @param {{ doc?: Document, win?: Window, onRenderAll?: () => void }} [options]
 * @returns {{ arrived: (section: Element) => void }}
 */
export function renderSectionsBeforeJumps(
  root,
  { doc = document, win = window, onRenderAll = () => {} } = {},
) {
  /** The address's target is still to be jumped to (the page was opened at it). */
  let opening = Boolean(win.location.hash) && !isLinkHash(win.location.hash);
  const onClick = (/** @type {Event} */ event) => {
    const target = /** @type {{ closest?: (selector: string) => unknown } | null} */ (event.target);
    if (target?.closest?.('a[href^="#"]')) renderAll();
  };
  const onHashChange = () => {
    if (isLinkHash(win.location.hash)) return;
    renderAll();
    // The browser has already scrolled by the estimates: scroll again, now that they are gone.
    targetOf(doc, win.location.hash)?.scrollIntoView();
  };
  let rendered = false;
  const renderAll = () => {
    opening = false;
    if (rendered) return;
    rendered = true;
    root.classList.add('sections-rendered');
    doc.removeEventListener('click', onClick, true);
    win.removeEventListener('hashchange', onHashChange);
    onRenderAll();
  };
  doc.addEventListener('click', onClick, true);
  win.addEventListener('hashchange', onHashChange);
  return {
    arrived(section) {
      if (!opening) return;
      const target = targetOf(doc, win.location.hash);
      if (!target || !section.contains(target)) return;
      // A reader who scrolled meanwhile has gone elsewhere: the page stays where they are.
      if (win.scrollY > 0) opening = false;
      else {
        renderAll();
        target.scrollIntoView();
        holdInView(target, root, win);
      }
    },
  };
}

/** How long (ms) a target jumped to on arrival is kept in view while the page settles. */
const SETTLE = 10_000;
/** What the reader does to move elsewhere. */
const READER_INPUT = ['wheel', 'touchstart', 'keydown', 'pointerdown'];

/**
 * Keeps `target` at the top of the view while the page above it settles (held form fields
 * going back, figures drawn for the first time, sections below going in), which the browser's
 * scroll anchoring does not always make up for, until the reader does something or SETTLE ms
 * have passed.
 * @param {Element} target
 * @param {HTMLElement} root
 * @param {Window} win
 */
function holdInView(target, root, win) {
  // (Node, where the unit tests run, has none.)
  if (typeof ResizeObserver === 'undefined') return;
  const observer = new ResizeObserver(() => target.scrollIntoView());
  const stop = () => {
    observer.disconnect();
    clearTimeout(timer);
    for (const type of READER_INPUT) win.removeEventListener(type, stop, true);
  };
  const timer = setTimeout(stop, SETTLE);
  for (const type of READER_INPUT) win.addEventListener(type, stop, { capture: true, passive: true }); // prettier-ignore
  for (const element of Array.from(root.children)) observer.observe(element);
}
