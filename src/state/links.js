// Links that carry a setup: the state file's JSON, base64url-encoded into the fragment of the
// page's address (`#state=…`), so a link works from any static server with no back end. The
// fragment is never sent to the server: a long setup cannot make the request too long for
// it (nginx and Apache refuse request lines over 8 KiB), and no setup ends in its logs.
// Links made before it carry the setup in the query (`?state=…`): they are still read.
import { MAX_TEXT_LENGTH } from './limits.js';
import { parseState, serializeState } from './formats.js';
import { refuse } from './messages.js';

/** The name that carries a shared setup: `#state=…` (and, in old links, `?state=…`). */
export const LINK_PARAM = 'state';
const LINK_HASH = `#${LINK_PARAM}=`;

/**
 * Longest link "Copy link" offers: beyond it, chats, mail and forms often cut a link short
 * (and servers refused the old `?state=` form), so the page offers the setup as a file.
 */
export const MAX_LINK_LENGTH = 8000;

/**
 * Whether a `#fragment` (location.hash, with its #) carries a setup rather than a section.
 * @param {string} hash
 */
export function isLinkHash(hash) {
  return typeof hash === 'string' && hash.startsWith(LINK_HASH);
}

/**
 * UTF-8 text → base64url (no padding).
 * @param {string} text
 */
export function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/**
 * base64url → UTF-8 text, or throws an InputError.
 * @param {string} code
 */
export function fromBase64Url(code, what = 'The link') {
  if (!/^[A-Za-z0-9_-]*$/.test(code) || code.length % 4 === 1) {
    refuse(`${what} is damaged: its state part has characters or a length base64 cannot have.`);
  }
  const binary = atob(code.replace(/-/g, '+').replace(/_/g, '/'));
  const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return refuse(`${what} is damaged: its state part is not text.`);
  }
}

/**
 * The shareable address of `snapshot` on the page at `pageUrl` (its query kept).
 * @param {import('./snapshot.js').Snapshot} snapshot
 * @param {string} pageUrl
 */
export function linkFor(snapshot, pageUrl) {
  const url = new URL(withoutLink(pageUrl));
  url.hash = `${LINK_PARAM}=${toBase64Url(serializeState(snapshot))}`;
  return url.href;
}

/**
 * The setup part of an address (fragment first, then an old link's query), or null.
 * @param {string} pageUrl
 */
function codeOf(pageUrl) {
  const url = new URL(pageUrl);
  if (isLinkHash(url.hash)) return url.hash.slice(LINK_HASH.length);
  return url.searchParams.get(LINK_PARAM);
}

/**
 * Reads the setup carried by a page address. Returns null when there is none, the clean
 * snapshot when it is good, and throws an InputError saying what is wrong otherwise.
 * @param {string} pageUrl
 */
export function readLink(pageUrl) {
  const code = codeOf(pageUrl);
  if (code === null) return null;
  // base64 makes 4 characters of 3 bytes: longer than this cannot be a setup's text.
  if (code.length > Math.ceil((MAX_TEXT_LENGTH * 4) / 3)) {
    refuse('The link is too long to be a setup of this page.');
  }
  return parseState(fromBase64Url(code), 'The link');
}

/**
 * Whether the address carries its setup in the query, as links made before the fragment.
 * @param {string} pageUrl
 */
export function isOldLink(pageUrl) {
  return new URL(pageUrl).searchParams.has(LINK_PARAM);
}

/**
 * The address without the setup (what the address bar shows once it is applied): the
 * `#state=` fragment and an old link's `?state=` go; other parameters and a #section stay.
 * @param {string} pageUrl
 */
export function withoutLink(pageUrl) {
  const url = new URL(pageUrl);
  url.searchParams.delete(LINK_PARAM);
  if (isLinkHash(url.hash)) url.hash = '';
  // An empty fragment would leave a bare # in the address.
  return url.href.replace(/#$/, '');
}
