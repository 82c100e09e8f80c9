/**
 * Telling copies apart from independent work: a student's code with its whitespace and
 * comments taken out, by acorn's tokenizer (the tokens of the language, so that `//` or `/*`
 * inside a string, a template or a regular expression stays part of it), and the SHA-256 of
 * each. Two submissions whose tokens are the same, in the same order, have the same key.
 */
import { tokenizer } from 'acorn';

/**
 * The tokens of `source`, as a JSON list of their texts (so that no two lists read the same),
 * or null when it does not tokenize (the checks then say where it does not parse).
 * @param {string} source
 */
export function strippedCode(source) {
  try {
    const parts = [];
    for (const token of tokenizer(source, { ecmaVersion: 'latest', allowHashBang: true })) {
      parts.push(source.slice(token.start, token.end));
    }
    return JSON.stringify(parts);
  } catch {
    return null;
  }
}

/**
 * The SHA-256 of `text` (UTF-8) in hexadecimal, with the platform's Web Crypto (the page's
 * and Node's).
 * @param {string | Uint8Array} text
 */
export async function sha256(text) {
  const bytes = typeof text === 'string' ? new TextEncoder().encode(text) : text;
  const digest = await crypto.subtle.digest('SHA-256', /** @type {Uint8Array<ArrayBuffer>} */ (bytes)); // prettier-ignore
  return Array.from(new Uint8Array(digest), (b) => b.toString(16).padStart(2, '0')).join('');
}

/**
 * The key of a student's code for finding copies: the SHA-256 of its tokens, or of the code
 * as it is when it does not tokenize (then only an exact copy has the same key).
 * @param {string} source
 */
export async function codeKey(source) {
  const stripped = strippedCode(source);
  return stripped === null ? `raw:${await sha256(source)}` : sha256(stripped);
}

/**
 * The SHA-256 of `text` (UTF-8) in base64, as a content security policy names a script.
 * @param {string} text
 */
export async function sha256Base64(text) {
  const digest = await crypto.subtle.digest('SHA-256', new TextEncoder().encode(text));
  return btoa(String.fromCharCode(...new Uint8Array(digest)));
}
