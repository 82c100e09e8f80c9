/**
 * What to tell the student when a file of the self-check (the supervisor's or the worker's
 * script, the engine's WebAssembly) did not load: never that their code failed, since none of
 * it had run. The file is asked for again to tell the cases apart: gone from the site (404,
 * 410: the site has a newer version of the page, installed in another tab perhaps, and this
 * tab is older), out of reach (offline), or there and broken.
 */

/** The kind of error of a file of the self-check that did not load. */
export const LOAD_ERROR = 'load';

/**
 * Resolves to the sentence that explains why `url` did not load as a script of the self-check.
 * @param {string | URL} url
 * @param {(url: string | URL, init?: RequestInit) => Promise<Response>} [fetchFile]
 */
export async function loadFailureMessage(url, fetchFile = globalThis.fetch) {
  const start = 'The self-check could not start (none of your code ran): ';
  let response;
  try {
    response = await fetchFile(url, { cache: 'no-store' });
  } catch {
    return `${start}its files could not be loaded, and this browser has not kept them: you may be offline. Connect, then reload the page.`; // prettier-ignore
  }
  if (response.status === 404 || response.status === 410) {
    return `${start}this tab is an older version of the page, whose files the site no longer has (the page was updated, in another tab perhaps). Reload the page: your code and your discussion are kept.`; // prettier-ignore
  }
  if (!response.ok) return `${start}the site answered ${response.status} for its files. Reload the page.`; // prettier-ignore
  return `${start}its files loaded but did not run in this browser. Reload the page; if it happens again, the page’s copy on the site is broken.`; // prettier-ignore
}
