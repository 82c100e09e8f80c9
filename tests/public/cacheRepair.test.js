// public/cache-repair.js run in a sandbox: its window, caches and fetch are stand-ins, so
// that what it puts in the kept copy and what it tells the page can be read.
import { readFileSync } from 'node:fs';
import { runInNewContext } from 'node:vm';
import { afterEach, describe, expect, it, vi } from 'vitest';

const SOURCE = readFileSync(new URL('../../public/cache-repair.js', import.meta.url), 'utf8');
const SITE = 'https://course.example/pi/';
const ENTRY = `${SITE}assets/index-AbCdEf12.js`;

/**
 * Runs the script with a precache holding `kept` (url → text) and a site answering
 * `site(url)` ({ status, type, body }), or none `offline`, or never (`silent`); returns its window, the cache and
 * the text put in the page's message (`said`).
 */
function load(kept, site, { full = false, blocked = false, offline = false, silent = false } = {}) {
  const cache = new Map(Object.entries(kept));
  const response = (body, status = 200, type = 'text/javascript') => ({
    status,
    ok: status >= 200 && status < 300,
    headers: { get: (name) => (name.toLowerCase() === 'content-type' ? type : null) },
    arrayBuffer: async () => new TextEncoder().encode(body).buffer,
    clone() {
      return this;
    },
    body,
  });
  const caches = {
    keys: async () => {
      if (blocked) throw new Error('SecurityError');
      return ['workbox-precache-v2'];
    },
    open: async () => ({
      keys: async () => [...cache.keys()].map((url) => ({ url })),
      match: async (request) => (cache.has(request.url) ? response(cache.get(request.url)) : undefined), // prettier-ignore
      put: async (request, r) => {
        if (full) throw new Error('QuotaExceededError');
        cache.set(request.url, r.body);
      },
    }),
  };
  const fetch = async (url) => {
    if (offline) throw new TypeError('Failed to fetch');
    // A site that accepts the connection and never answers.
    if (silent) return new Promise(() => {});
    const plain = new URL(url);
    plain.searchParams.delete('cache-check');
    const { status = 200, type = 'text/javascript', body = '' } = site(plain.href);
    return response(body, status, type);
  };
  const window = {
    caches,
    sessionStorage: { getItem: () => null, setItem() {}, removeItem() {} },
    addEventListener() {},
  };
  const said = [];
  const document = {
    body: null,
    documentElement: { dataset: {} },
    addEventListener() {},
    querySelector: () => ({ src: ENTRY }),
    getElementById: () => ({ replaceChildren: (text) => said.push(text) }),
  };
  runInNewContext(SOURCE, { window, document, caches, fetch, URL, location: { reload() {} }, Date, JSON, Promise, Uint8Array, String, setTimeout, clearTimeout }); // prettier-ignore
  return { repairer: window.poseCacheRepair, cache, said };
}

afterEach(() => {
  vi.useRealTimers();
});

describe('cache-repair.js', () => {
  it('puts the site’s copy in place of a damaged kept file', async () => {
    const { repairer, cache } = load({ [ENTRY]: '' }, () => ({ body: 'code' }));
    expect(await repairer.repair()).toEqual({ repaired: ['/pi/assets/index-AbCdEf12.js'], missing: [], unreached: [] }); // prettier-ignore
    expect(cache.get(ENTRY)).toBe('code');
  });
  it('takes a web page served in place of a built file as missing: never kept, the tab older', async () => {
    // A host that answers every unknown path with its index.html (status 200), after a new
    // version replaced this tab's files.
    const page = () => ({ type: 'text/html; charset=utf-8', body: '<!doctype html>' });
    const { repairer, cache } = load({ [ENTRY]: 'code' }, page);
    expect(await repairer.repair()).toEqual({ repaired: [], missing: ['/pi/assets/index-AbCdEf12.js'], unreached: [] }); // prettier-ignore
    expect(cache.get(ENTRY)).toBe('code');
    expect(await repairer.isOlderTab()).toBe(true);
  });
  it('resolves with nothing repaired when the cache refuses the site’s copy (storage full)', async () => {
    const { repairer, cache } = load({ [ENTRY]: '' }, () => ({ body: 'code' }), { full: true });
    expect(await repairer.repair()).toEqual({ repaired: [], missing: [], unreached: [] });
    expect(cache.get(ENTRY)).toBe('');
  });
  it('resolves with nothing repaired when the caches cannot be opened (storage blocked)', async () => {
    const { repairer } = load({ [ENTRY]: '' }, () => ({ body: 'code' }), { blocked: true });
    expect(await repairer.repair()).toEqual({ repaired: [], missing: [], unreached: [] });
  });
  it('takes the files of a site that never answers as out of reach after 30 s, and changes none', async () => {
    vi.useFakeTimers();
    const other = `${SITE}assets/worker-AbCdEf12.js`;
    const { repairer, cache } = load({ [ENTRY]: '', [other]: 'x' }, () => ({ body: 'code' }), { silent: true }); // prettier-ignore
    let result = null;
    repairer.repair().then((r) => (result = r));
    await vi.advanceTimersByTimeAsync(29_000);
    expect(result).toBe(null);
    // (The second file is asked for once the first is given up, and given up at once.)
    for (let k = 0; k < 3 && result === null; k++) await vi.advanceTimersByTimeAsync(1_000);
    expect(result).toEqual({ repaired: [], missing: [], unreached: ['/pi/assets/index-AbCdEf12.js', '/pi/assets/worker-AbCdEf12.js'] }); // prettier-ignore
    expect(cache.get(ENTRY)).toBe('');
  });
  it('names the files it could not ask the site for (offline), and changes none', async () => {
    const { repairer, cache } = load({ [ENTRY]: '' }, () => ({ body: 'code' }), { offline: true });
    expect(await repairer.repair()).toEqual({ repaired: [], missing: [], unreached: ['/pi/assets/index-AbCdEf12.js'] }); // prettier-ignore
    expect(cache.get(ENTRY)).toBe('');
  });
  it('says the page could not start and the site could not be reached, offline', async () => {
    const { repairer, said } = load({ [ENTRY]: '' }, () => ({ body: 'code' }), { offline: true });
    await repairer.checkStart();
    expect(said).toEqual(['The page’s code could not be started, and the site could not be reached to check the copy kept in this browser: you may be offline. Connect, then reload the page.']); // prettier-ignore
  });
  it('says the page could not start when the site has the same broken copy as the one kept', async () => {
    const { repairer, said } = load({ [ENTRY]: 'garbage(' }, () => ({ body: 'garbage(' }));
    await repairer.checkStart();
    expect(said).toEqual(['The page’s code could not be started. Reload the page to try again.']); // prettier-ignore
  });
  it('says a tab is not older while the site has its entry', async () => {
    const { repairer } = load({}, () => ({ body: 'code' }));
    expect(await repairer.isOlderTab()).toBe(false);
  });
});
