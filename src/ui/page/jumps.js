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
 * `onRenderAll`.
 * @param {HTMLElement} root
 * @param {{ doc?: Document, win?: Window, onRenderAll?: () => void }} [options]
 */
export function renderSectionsBeforeJumps(
  root,
  { doc = document, win = window, onRenderAll = () => {} } = {},
) {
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
  const renderAll = () => {
    root.classList.add('sections-rendered');
    doc.removeEventListener('click', onClick, true);
    win.removeEventListener('hashchange', onHashChange);
    onRenderAll();
  };
  doc.addEventListener('click', onClick, true);
  win.addEventListener('hashchange', onHashChange);
}
