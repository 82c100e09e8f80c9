// Links that carry a setup: the state file's JSON, base64url-encoded into one query
// parameter of the page's address, so a link works from any static server with no back end.
import { MAX_TEXT_LENGTH } from '../math/limits.js';
import { parseState, serializeState } from './formats.js';
import { refuse } from './messages.js';

/** The URL query parameter that carries a shared setup. */
export const LINK_PARAM = 'state';

/** UTF-8 text → base64url (no padding). */
export function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** base64url → UTF-8 text, or throws an InputError. */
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

/** The shareable address of `snapshot` on the page at `pageUrl` (other parameters kept). */
export function linkFor(snapshot, pageUrl) {
  const url = new URL(pageUrl);
  url.hash = '';
  url.searchParams.set(LINK_PARAM, toBase64Url(serializeState(snapshot)));
  return url.href;
}

/**
 * Reads the setup carried by a page address. Returns null when there is none, the clean
 * snapshot when it is good, and throws an InputError saying what is wrong otherwise.
 */
export function readLink(pageUrl) {
  const code = new URL(pageUrl).searchParams.get(LINK_PARAM);
  if (code === null) return null;
  // base64 makes 4 characters of 3 bytes: longer than this cannot be a setup's text.
  if (code.length > Math.ceil((MAX_TEXT_LENGTH * 4) / 3)) {
    refuse('The link is too long to be a setup of this page.');
  }
  return parseState(fromBase64Url(code), 'The link');
}

/** The address without the setup parameter (what the address bar shows once it is applied). */
export function withoutLink(pageUrl) {
  const url = new URL(pageUrl);
  url.searchParams.delete(LINK_PARAM);
  return url.href;
}
