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
 * `onRenderAll`. The page opened at an address whose target is not in the page yet (a
 * section, `page#smoothness`, or the live views) or lies below the write-up (the self-check,
 * which the write-up going in pushes down) is not where the browser left the reader:
 * `arrived(part)`, called once a part of the page is in, jumps to the target when `part` holds
 * it, unless the reader has scrolled or pressed anything meanwhile, or the browser is putting
 * them back where they were (a reload, a return).
 * @param {HTMLElement} root
 * @param {{ doc?: Document, win?: Window, onRenderAll?: () => void }} [options]
 * @returns {{ arrived: (part: Element) => void, renderAll: () => void }} (renderAll: every
 *   section rendered for good now)
 */
export function renderSectionsBeforeJumps(
  root,
  { doc = document, win = window, onRenderAll = () => {} } = {},
) {
  const opened = win.location.hash;
  // The address's target when the page opened, outside what the write-up's code puts in
  // `root`: the browser has scrolled to it.
  const found = opened ? targetOf(doc, opened) : null;
  const there = found && !root.contains(found) ? found : null;
  /** The address's target is still to be jumped to. */
  let opening =
    Boolean(opened) &&
    !isLinkHash(opened) &&
    !restoring(win) &&
    (there ? below(root, there) : win.scrollY === 0);
  const stopOpening = () => {
    opening = false;
    for (const type of READER_INPUT) win.removeEventListener(type, stopOpening, true);
  };
  if (opening) for (const type of READER_INPUT) win.addEventListener(type, stopOpening, { capture: true, passive: true }); // prettier-ignore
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
    stopOpening();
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
    arrived(part) {
      if (!opening) return;
      const target = targetOf(doc, opened);
      if (!target || !part.contains(target)) return;
      // The browser never scrolled to a target that was not there: a reader did.
      if (!there && win.scrollY > 0) {
        stopOpening();
        return;
      }
      renderAll();
      target.scrollIntoView();
      holdInView(() => target.scrollIntoView(), root.children, win);
    },
    renderAll,
  };
}

/** Whether the browser is putting the reader back where they were (a reload, a return). */
export function restoring(/** @type {Window} */ win) {
  const navigation = win.performance?.getEntriesByType?.('navigation')[0];
  const type = /** @type {{ type?: string } | undefined} */ (navigation)?.type;
  return type === 'reload' || type === 'back_forward';
}

/** Whether `element` comes after `root` in the page, outside it. */
function below(/** @type {Element} */ root, /** @type {Element} */ element) {
  // Node.DOCUMENT_POSITION_FOLLOWING
  return Boolean(root.compareDocumentPosition(element) & 4) && !root.contains(element);
}

/** How long (ms) a target jumped to on arrival is kept in view while the page settles. */
export const SETTLE = 10_000;
/** What the reader does to move elsewhere. */
export const READER_INPUT = ['wheel', 'touchstart', 'keydown', 'pointerdown'];

/**
 * Keeps a target where `keep()` puts it (at the top of the view for a jump) while the page
 * above it settles (held form fields going back, figures drawn for the first time, sections
 * below going in), which the browser's scroll anchoring does not always make up for: `keep`
 * runs whenever one of `elements` changes size, until the reader does something or SETTLE ms
 * have passed. Returns stop(), which ends it sooner.
 * @param {() => void} keep
 * @param {ArrayLike<Element>} elements
 * @param {Window} win
 * @returns {() => void}
 */
export function holdInView(keep, elements, win) {
  // (Node, where the unit tests run, has none.)
  if (typeof ResizeObserver === 'undefined') return () => {};
  const observer = new ResizeObserver(keep);
  const stop = () => {
    observer.disconnect();
    clearTimeout(timer);
    for (const type of READER_INPUT) win.removeEventListener(type, stop, true);
  };
  const timer = setTimeout(stop, SETTLE);
  for (const type of READER_INPUT) win.addEventListener(type, stop, { capture: true, passive: true }); // prettier-ignore
  for (const element of Array.from(elements)) observer.observe(element);
  return stop;
}
