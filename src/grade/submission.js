/**
 * What a grader reads of one submission, from its zip's entries (zip.js): the student's code
 * (the shallowest `student.js`), the discussion inside the `index.html` beside it (the
 * `<div class="discussion">` that "Download my project" writes, turned back into plain text),
 * and the captures (`images/*.png` beside it that really are PNGs). Nothing is read from the
 * zip's own check results: the checks are run again (grade.js).
 */
import { MAX_DISCUSSION_SHOWN } from './limits.js';
import { ZipRefused } from './zip.js';

const PNG_SIGNATURE = [137, 80, 78, 71, 13, 10, 26, 10];

/** The entities "Download my project" writes, and the usual named ones of a hand edit. */
const NAMED = /** @type {Record<string, string>} */ ({ amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0' }); // prettier-ignore

/**
 * `html` as plain text: tags dropped, character references decoded. The text is data: every
 * view escapes it again.
 * @param {string} html
 */
export function htmlToText(html) {
  return withoutTags(html.replace(/<br\s*\/?>/gi, '\n')).replace(
    /&(#x[0-9a-f]+|#[0-9]+|[a-z]+);/gi,
    (whole, ref) => {
      if (ref[0] !== '#') return NAMED[ref.toLowerCase()] ?? whole;
      const code = ref[1] === 'x' || ref[1] === 'X' ? parseInt(ref.slice(2), 16) : Number(ref.slice(1)); // prettier-ignore
      return code > 0 && code <= 0x10ffff && !(code >= 0xd800 && code <= 0xdfff) ? String.fromCodePoint(code) : '\ufffd'; // prettier-ignore
    },
  );
}

/**
 * `html` with its tags (from a `<` to the next `>`) dropped; a `<` with no `>` after it
 * stays. One pass: the regular expression /<[^>]*>/g takes time growing as the square of a
 * run of `<` without `>` (a submission's 16 MB of them would never end).
 * @param {string} html
 */
function withoutTags(html) {
  const parts = [];
  let at = 0;
  for (;;) {
    const open = html.indexOf('<', at);
    const close = open < 0 ? -1 : html.indexOf('>', open);
    if (close < 0) break;
    parts.push(html.slice(at, open));
    at = close + 1;
  }
  parts.push(html.slice(at));
  return parts.join('');
}

/**
 * The discussion of a project's index.html, as plain text ('' when there is none): from the
 * first `<div class="discussion">` to the `</div>` after it, found in one pass each (a lazy
 * regular expression across both retries from every opening tag when no `</div>` follows).
 * @param {string} html
 */
export function discussionOf(html) {
  const open = /<div\s+class="discussion"\s*>/i.exec(html);
  if (!open) return '';
  const from = open.index + open[0].length;
  const close = /<\/div>/gi;
  close.lastIndex = from;
  const end = close.exec(html);
  return end ? htmlToText(html.slice(from, end.index)).trim() : '';
}

/**
 * The number of words of `text`: runs of letters, digits and joining marks.
 * @param {string} text
 */
export function countWords(text) {
  return text.split(/\s+/).filter((word) => /[\p{L}\p{N}]/u.test(word)).length;
}

/**
 * @param {Uint8Array} bytes
 */
function isPng(bytes) {
  return PNG_SIGNATURE.every((b, i) => bytes[i] === b);
}

/**
 * Returns the submission of a zip's `entries`: `{ root, code, discussion, discussionShown,
 * words, captures: [{ path, bytes }] }` (root the folder of student.js, '' or ending in '/'),
 * or throws a ZipRefused when there is no student.js or it is not UTF-8 text.
 * @param {Map<string, Uint8Array>} entries
 */
export function readSubmission(entries) {
  const candidates = [...entries.keys()]
    .filter(
      (path) =>
        (path === 'student.js' || path.endsWith('/student.js')) && !path.startsWith('__MACOSX/'),
    ) // prettier-ignore
    .sort((a, b) => a.split('/').length - b.split('/').length || (a < b ? -1 : 1));
  if (candidates.length === 0) {
    throw new ZipRefused('It holds no student.js: it is not a project made by “Download my project”, nor a zip of one.'); // prettier-ignore
  }
  const path = candidates[0];
  const root = path.slice(0, path.length - 'student.js'.length);
  let code;
  try {
    code = new TextDecoder('utf-8', { fatal: true }).decode(entries.get(path));
  } catch {
    throw new ZipRefused(`${path} is not UTF-8 text.`);
  }
  const index = entries.get(`${root}index.html`);
  const discussion = index ? discussionOf(new TextDecoder().decode(index)) : '';
  const captures = [...entries.entries()]
    .filter(([p, bytes]) => p.startsWith(`${root}images/`) && /\.png$/i.test(p) && isPng(bytes))
    .map(([p, bytes]) => ({ path: p, bytes }))
    .sort((a, b) => (a.path < b.path ? -1 : 1));
  return {
    root,
    code,
    discussion,
    discussionShown: discussion.length > MAX_DISCUSSION_SHOWN ? `${discussion.slice(0, MAX_DISCUSSION_SHOWN)}…` : discussion, // prettier-ignore
    words: countWords(discussion),
    captures,
  };
}
