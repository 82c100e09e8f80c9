// Repairs the copy of the page that the service worker keeps (src/ui/offline/), and tells an
// older tab that the course site has a newer version. A classic script, loaded before the
// page's modules, so that it runs even when their code is damaged in the cache; the class page
// (index.html) and the instructors' page (grade.html) load it:
// - once the page has loaded, if its code never started (no data-started on <html>: an empty
//   or broken entry kept in the cache, or a module it imports), it checks the kept copy and
//   reloads once; the class page's entry (src/boot.js) asks for the same check,
//   `checkStart()`, when the rest of the page's code does not start; when nothing could be
//   repaired, the page says why its code did not start;
// - `window.poseCacheRepair.repair()`, called by the page when a chunk fails to load (or the
//   self-check's engine fails to start), compares every hashed file of the kept copy with the
//   site's (fetched past the cache) and puts the site's copy in place of a damaged one; a
//   hashed file is never changed by a new build, so a difference can only be damage;
// - `window.poseCacheRepair.isOlderTab()` tells whether the site no longer has this tab's
//   code (a new version was put on it, or taken by another tab).
// The page reloads once after a repair (not again within a minute for the same files), and
// says why after the reload.
(() => {
  const REPAIRED_KEY = 'pose-interpolation:cache-repaired';
  const RELOADED_KEY = 'pose-interpolation:cache-repair-reload';
  /** No second reload within this time of the first: a repair that did not help says so. */
  const RELOAD_GUARD_MS = 60_000;
  /** Built files whose names carry a hash of their content (Vite's `assets/`). */
  const HASHED = /\/assets\/[^/]+-[A-Za-z0-9_-]{8,}\.(js|css|wasm|woff2|svg)$/;

  /** The tab's sessionStorage, read and written without throwing (it may be blocked). */
  const session = {
    getItem(key) {
      try {
        return window.sessionStorage.getItem(key);
      } catch {
        return null;
      }
    },
    setItem(key, value) {
      try {
        window.sessionStorage.setItem(key, value);
      } catch {
        // Without it a repair reloads and says nothing after; the next load finds the kept
        // copy equal to the site's, so it does not reload again.
      }
    },
    removeItem(key) {
      try {
        window.sessionStorage.removeItem(key);
      } catch {
        // As above.
      }
    },
  };

  /** Shows `text` in a status line at the end of the page (the update notice's style). */
  function say(text) {
    const show = () => {
      const note = document.createElement('p');
      note.className = 'update-notice cache-repair-notice';
      note.setAttribute('role', 'status');
      note.textContent = text;
      document.body.append(note);
    };
    if (document.body) show();
    else document.addEventListener('DOMContentLoaded', show);
  }

  /** The same bytes? */
  function same(a, b) {
    if (a.byteLength !== b.byteLength) return false;
    const x = new Uint8Array(a);
    const y = new Uint8Array(b);
    for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
    return true;
  }

  /**
   * Whether the site's `response` for the built file `path` says the site no longer has it:
   * a 404, or a web page in its place (a host that answers every unknown path with its
   * index.html), which is never put in the cache.
   */
  function gone(response, path) {
    if (response.status === 404) return true;
    const type = response.headers.get('content-type') ?? '';
    return response.ok && /text\/html/i.test(type) && !/\.html?$/i.test(path);
  }

  /**
   * The longest a check of the kept copy takes, in ms: a site that accepts connections and
   * never answers (a bad Wi-Fi) would otherwise hold it, and what waits for it, for good; the
   * files not compared by then are taken as out of reach.
   */
  const CHECK_LIMIT_MS = 30_000;

  /**
   * `url` fetched from the site itself, past the service worker's copy and the HTTP cache, its
   * body read, before `deadline` (a Date.now() time); rejects after it. Resolves to
   * { response, body }.
   */
  function fromSite(url, deadline) {
    if (Date.now() >= deadline) return Promise.reject(new Error('No time left to ask the site.'));
    const fresh = new URL(url);
    fresh.searchParams.set('cache-check', String(Date.now()));
    const controller = typeof AbortController === 'function' ? new AbortController() : null;
    return new Promise((resolve, reject) => {
      const timer = setTimeout(
        () => {
          controller?.abort();
          reject(new Error('The site did not answer in time.'));
        },
        Math.max(0, deadline - Date.now()),
      );
      fetch(fresh, { cache: 'no-store', signal: controller?.signal })
        .then((response) =>
          response
            .clone()
            .arrayBuffer()
            .then((body) => ({ response, body })),
        )
        .then(resolve, reject)
        .finally(() => clearTimeout(timer));
    });
  }

  /** The precaches of this page's service worker. */
  async function precaches() {
    if (!('caches' in window)) return [];
    const names = await caches.keys();
    return Promise.all(names.filter((n) => n.includes('precache')).map((n) => caches.open(n)));
  }

  /**
   * Compares every hashed file kept in the precache with the site's and replaces the damaged
   * ones. Resolves to { repaired, missing, unreached }: the paths put back, those the site no
   * longer has (a newer version is on it), and those it could not be asked for (offline).
   * Without a cache, nothing is compared.
   */
  async function repair() {
    const repaired = [];
    const missing = [];
    const unreached = [];
    /** @type {[Cache, readonly Request[]][]} */
    let kept = [];
    try {
      kept = await Promise.all((await precaches()).map(async (c) => [c, await c.keys()]));
    } catch {
      // Storage blocked (a private window's policy): there is no kept copy to compare.
    }
    const deadline = Date.now() + CHECK_LIMIT_MS;
    for (const [cache, requests] of kept) {
      for (const request of requests) {
        const path = new URL(request.url).pathname;
        if (!HASHED.test(path)) continue;
        let response;
        let now;
        try {
          ({ response, body: now } = await fromSite(request.url, deadline));
        } catch {
          unreached.push(path);
          continue;
        }
        if (gone(response, path)) {
          missing.push(path);
          continue;
        }
        if (!response.ok) continue;
        const kept = await cache.match(request);
        const before = kept ? await kept.arrayBuffer() : null;
        if (before && same(now, before)) continue;
        try {
          await cache.put(request, response);
        } catch {
          // The browser's storage is full or blocked: the damaged file stays; the page says
          // its code could not start.
          continue;
        }
        repaired.push(path);
      }
    }
    return { repaired, missing, unreached };
  }

  /** Whether the site no longer has this tab's code (its entry script). */
  async function isOlderTab() {
    const entry = document.querySelector('script[type="module"][src]');
    if (!entry) return false;
    const src = /** @type {HTMLScriptElement} */ (entry).src;
    try {
      const { response } = await fromSite(src, Date.now() + CHECK_LIMIT_MS);
      return gone(response, new URL(src).pathname);
    } catch {
      return false;
    }
  }

  /**
   * Reloads once to use what `repair` put back; false when the page reloaded for a repair of
   * one of these files in the last minute (the repair did not help, so no loop).
   */
  function reloadOnce(repaired) {
    let last = { at: 0, files: [] };
    try {
      last = JSON.parse(session.getItem(RELOADED_KEY) ?? '') ?? last;
    } catch {
      // None kept, or not readable: reload.
    }
    const again = repaired.some((file) => last.files?.includes(file));
    if (again && Date.now() - last.at < RELOAD_GUARD_MS) return false;
    session.setItem(RELOADED_KEY, JSON.stringify({ at: Date.now(), files: repaired }));
    session.setItem(REPAIRED_KEY, JSON.stringify(repaired));
    location.reload();
    return true;
  }

  const repaired = session.getItem(REPAIRED_KEY);
  if (repaired) {
    session.removeItem(REPAIRED_KEY);
    let files = [];
    try {
      files = JSON.parse(repaired);
    } catch {
      // Not written by this script: say it without the file's name.
    }
    say(
      `Part of this page kept in this browser was damaged (${files.length === 1 ? String(files[0]).replace(/.*\//, '') : `${files.length} files`}); ` +
        'it was fetched again from the site, and the page was reloaded.',
    );
  }

  /**
   * What is done when the page's code did not start: the kept copy is repaired and the page
   * reloaded once, or it says why the code could not start.
   */
  async function checkStart() {
    const result = await repair();
    if (result.repaired.length && reloadOnce(result.repaired)) return;
    let text = 'The page’s code could not be started. Reload the page to try again.';
    if (await isOlderTab()) {
      text = 'This tab is an older version of the page: reload to use the new version.';
    } else if (result.unreached.length) {
      text =
        'The page’s code could not be started, and the site could not be reached to check ' +
        'the copy kept in this browser: you may be offline. Connect, then reload the page.';
    }
    say(text);
    // The first screen's pointer hints (in the HTML) speak of a sketch that is not there.
    document.getElementById('app-message')?.replaceChildren(text);
  }

  window.poseCacheRepair = { repair, isOlderTab, reloadOnce, checkStart };

  window.addEventListener('load', () => {
    // The page's entry module never ran (src/boot.js, which checks the rest of the page's
    // code itself once it has loaded it).
    if (!document.documentElement.dataset.started) checkStart();
  });
})();
