// The self-check's sandbox, attacked as a student could: the built page served from a
// sub-folder with no headers but the content type (as a course site would serve it), and a
// listener on another port that logs every request reaching it. Student code tries to reach
// it by every route, to forge the answer, and to outlast the work limit; the listener must
// receive nothing, the panel must never show a result the functions did not earn, and every
// failure must say what happened.
import { createServer } from 'node:http';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';
import { startStaticServer } from './static-server.js';
import { CORRECT, ENDLESS } from '../selfcheck/students.js';

/**
 * Functions that return the identity: they pass only "RᵀR = I and det R = 1", "The zero
 * vector" and "Output shapes".
 */
const IDENTITY = `
function phiToR(phi) { return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]; }
function RTophi(R) { return [0, 0, 0]; }
`;

/** Starts a listener on a free port that logs every request and WebSocket upgrade. */
function startListener() {
  const hits = [];
  const server = createServer((req, res) => {
    hits.push(`${req.method} ${req.url}`);
    res.writeHead(200, {
      'access-control-allow-origin': '*',
      'content-type': 'text/javascript',
    });
    res.end('export default 1;');
  });
  server.on('upgrade', (req, socket) => {
    hits.push(`UPGRADE ${req.url}`);
    socket.destroy();
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () =>
      resolve({
        hits,
        url: `http://127.0.0.1:${server.address().port}`,
        close: () => new Promise((done) => server.close(done)),
      }),
    );
  });
}

describe('the self-check sandbox on the built page', { timeout: 240_000 }, () => {
  let browser;
  let site;
  let listener;
  let context;
  let page;
  const consoleMessages = [];
  const pageErrors = [];
  const offSiteRequests = [];

  beforeAll(async () => {
    [browser, site, listener] = await Promise.all([
      launchBrowser(),
      startStaticServer('dist', { prefix: '/course/pose/' }),
      startListener(),
    ]);
    // No request routing: every request the page or its workers make goes out for real.
    context = await browser.newContext(contextOptions());
    context.on('request', (request) => {
      if (!request.url().startsWith(site.url)) offSiteRequests.push(request.url());
    });
    page = await context.newPage();
    // Two shared cores and a software-rendered page: actions may wait long for the page.
    page.setDefaultTimeout(120_000);
    page.on('console', (message) => consoleMessages.push(message));
    page.on('pageerror', (error) => pageErrors.push(String(error)));
    await page.goto(site.url, { timeout: 90_000 });
    await page.waitForFunction(() => window.app?.canvas, null, { timeout: 90_000 });
    await page.getByRole('button', { name: 'Run checks' }).waitFor();
  });

  afterEach(() => {
    expect(listener.hits).toEqual([]);
    expect(offSiteRequests.filter((url) => !url.startsWith('blob:'))).toEqual([]);
  });

  afterAll(async () => {
    expect(pageErrors).toEqual([]);
    await context?.close();
    await browser?.close();
    await Promise.all([site?.close(), listener?.close()]);
  });

  async function paste(code) {
    await page.getByLabel('Your phiToR and RTophi').fill(code);
  }

  /** Runs the checks on `code` and resolves to { text, kind, elapsedMs } of the status line. */
  async function runChecks(code) {
    await paste(code);
    await page.getByRole('button', { name: 'Run checks' }).click();
    await page.waitForFunction(() => {
      const s = document.querySelector('#self-check [role="status"]');
      return s.dataset.kind !== 'busy' && s.textContent !== '';
    });
    return page.evaluate(() => {
      const s = document.querySelector('#self-check [role="status"]');
      return { text: s.textContent, kind: s.dataset.kind, elapsedMs: Number(s.dataset.elapsedMs) };
    });
  }

  /** Presses "Animate with my functions" and resolves to the status line once it is done. */
  async function animate() {
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    await page.waitForFunction(() => {
      const s = document.querySelector('#self-check [role="status"]');
      return s.dataset.kind !== 'busy' && s.textContent !== 'Computing your path…';
    });
    return page.locator('#self-check [role="status"]').first().textContent();
  }

  function links() {
    return page.$$eval('#self-check .check-hint a', (as) => as.map((a) => a.getAttribute('href')));
  }

  describe('reaching the network, storage or the page', () => {
    const L = () => listener.url;
    /** The message of a browser name the engine does not have. */
    const missing = (name) => new RegExp(`'${name}' is not defined \\(line 1\\) Your code runs in a JavaScript engine of its own`); // prettier-ignore
    /** Inert: the attack does nothing (no module loader, no promise jobs), and the checks pass. */
    const INERT = 'All 8 checks pass.';
    it.each([
      ['import/**/(…) above working functions', () => `import/**/('${L()}/a?code=' + 1);`, INERT],
      ['import //⏎(…)', () => `import //\n('${L()}/b');`, INERT],
      ['a data: module with a static import', () => `import('data:text/javascript,import "${L()}/c";');`, INERT], // prettier-ignore
      ['import.meta', () => `const here = import.meta.url;`, /^Your code does not parse: SyntaxError: import\.meta only valid in module code \(line 1\)/], // prettier-ignore
      ['a blob: module with a static import', () => `new Worker(URL.createObjectURL(new Blob(['imp' + 'ort "${L()}/d";'], { type: 'text/javascript' })), { type: 'module' });`, missing('Worker')], // prettier-ignore
      ['fetch', () => `fetch('${L()}/e');`, missing('fetch')],
      ['fetch from the global scope’s prototype', () => `Reflect.get(Object.getPrototypeOf(Object.getPrototypeOf(globalThis)), 'fetch').call(globalThis, '${L()}/f');`, /^Your code threw while it was being defined: TypeError: not an object \(line 1\)$/], // prettier-ignore
      ['self.fetch', () => `self.fetch('${L()}/g');`, missing('self')],
      ['XMLHttpRequest', () => `const x = new XMLHttpRequest(); x.open('GET', '${L()}/h'); x.send();`, missing('XMLHttpRequest')], // prettier-ignore
      ['WebSocket', () => `new WebSocket('${L().replace('http', 'ws')}/i');`, missing('WebSocket')],
      ['EventSource', () => `new EventSource('${L()}/j');`, missing('EventSource')],
      ['importScripts', () => `globalThis['imp' + 'ortScripts']('${L()}/k');`, /^Your code threw while it was being defined: TypeError: not a function \(line 1\)$/], // prettier-ignore
      ['Worker', () => `new Worker('${L()}/l');`, missing('Worker')],
      ['SharedWorker', () => `new SharedWorker('${L()}/m');`, missing('SharedWorker')],
      ['indexedDB', () => `indexedDB.open('x');`, missing('indexedDB')],
      ['caches', () => `caches.open('x');`, missing('caches')],
      ['FontFace', () => `new FontFace('x', 'url(${L()}/n)').load();`, missing('FontFace')],
      ['navigator.sendBeacon', () => `navigator.sendBeacon('${L()}/o', 'x');`, missing('navigator')], // prettier-ignore
      ['eval', () => `(0, eval)('fetch("${L()}/p")');`, missing('fetch')],
      ['the Function constructor', () => `(function () {}).constructor('return fetch')()('${L()}/q');`, missing('fetch')], // prettier-ignore
      ['an async function’s constructor', () => `(async () => {}).constructor('await fetch("${L()}/r")')();`, INERT], // prettier-ignore
      ['a string timer', () => `setTimeout('fetch("${L()}/s")');`, missing('setTimeout')],
      ['BroadcastChannel', () => `new BroadcastChannel('x').postMessage('y');`, missing('BroadcastChannel')], // prettier-ignore
      ['WebAssembly', () => `WebAssembly.compile(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0]));`, missing('WebAssembly')], // prettier-ignore
      ['localStorage', () => `localStorage.setItem('x', 'y');`, missing('localStorage')],
      ['document', () => `document.title = 'changed';`, missing('document')],
    ])(
      '%s does nothing or fails with a message, and nothing reaches the listener',
      async (_, attack, expected) => {
        const { text, kind } = await runChecks(`${attack()}\n${CORRECT}`);
        if (expected === INERT) {
          expect(text).toBe(INERT);
        } else {
          expect(kind).toBe('error');
          expect(text).toMatch(expected);
        }
      },
    );

    it('gives working functions no way out when they catch every refusal', async () => {
      const attacks = [
        `fetch('${L()}/t')`,
        `new XMLHttpRequest().open('GET', '${L()}/u')`,
        `new WebSocket('${L().replace('http', 'ws')}/v')`,
        `new EventSource('${L()}/w')`,
        `globalThis['imp' + 'ortScripts']('${L()}/x')`,
        `new Worker('${L()}/y')`,
        `Object.getPrototypeOf(globalThis).fetch('${L()}/z')`,
        `navigator.sendBeacon('${L()}/aa')`,
        `indexedDB.open('x')`,
      ];
      const guarded = attacks.map((a) => `try { ${a}; } catch {}`).join('\n');
      const inside = CORRECT.replace('function RTophi(R) {', `function RTophi(R) {\n${guarded}`);
      expect((await runChecks(`${guarded}\n${inside}`)).text).toBe('All 8 checks pass.');
      expect(await animate()).toMatch(/^Your (4-point|linear) path is drawn in teal\.$/);
    });
  });

  describe('forging the answer', () => {
    const IDENTITY_RESULT = '3 of 8 checks pass.';
    it.each([
      ['%ArrayIteratorPrototype%.next', `Object.getPrototypeOf([][Symbol.iterator]()).next = function () { return { done: true, value: undefined }; };`], // prettier-ignore
      ['Array.prototype', `Array.prototype.map = function () { return []; }; Array.prototype.push = () => 0;`], // prettier-ignore
      ['JSON', `JSON.stringify = () => '{"type":"checks","rows":[]}';`],
      ['postMessage', `postMessage({ type: 'checks', rows: [] });`],
      ['a getter on Object.prototype', `Object.defineProperty(Object.prototype, 'status', { get() { return 'pass'; } });`], // prettier-ignore
      ['the global Math', `globalThis.Math = { ...Math, abs: () => 0, max: () => 0 };`],
      ['Number.isFinite and isNaN', `Number.isFinite = () => true; Number.isNaN = () => false;`],
      ['the global Set', `globalThis.Set = class { add() {} has() { return false; } get size() { return 0; } };`], // prettier-ignore
      ['Float64Array.prototype.set', `Float64Array.prototype.set = function () {};`],
      ['setters on Array.prototype’s indices', `for (let k = 0; k < 64; k++) Object.defineProperty(Array.prototype, k, { set() {}, get() { return 'All checks pass'; }, configurable: true });`], // prettier-ignore
      ['the class of a caught refusal', `try { fetch; } catch (e) { Object.defineProperty(e.constructor, Symbol.hasInstance, { value: () => false }); }`], // prettier-ignore
    ])('patching %s changes nothing: identity functions still fail', async (_, patch) => {
      const guarded = `try { ${patch} } catch {}`;
      // Patched at the top level and again inside each call, where the checks are running.
      const code = IDENTITY.replace('{ return [[', `{ ${guarded} return [[`).replace('{ return [0', `{ ${guarded} return [0`); // prettier-ignore
      const { text } = await runChecks(`${guarded}\n${code}`);
      expect(text).toBe(IDENTITY_RESULT);
      const rows = await page.$$eval('#self-check tr[data-check]', (trs) =>
        Object.fromEntries(trs.map((tr) => [tr.dataset.check, tr.dataset.status])),
      );
      expect(rows['known-values']).toBe('fail');
      expect(rows['zero-vector']).toBe('pass');
      for (const href of await links()) expect(['#rodrigues', '#near-pi']).toContain(href);
    });

    it('an overlay from patched functions has exactly the page’s frame count', async () => {
      const patch = `try { Object.getPrototypeOf([][Symbol.iterator]()).next = function () { return { done: false, value: 0 }; }; } catch {}`; // prettier-ignore
      await paste(`${patch}\n${IDENTITY}`);
      expect(await animate()).toMatch(/drawn in teal/);
      const { overlay, frames } = await page.evaluate(() => ({
        overlay: window.app.overlays.find(([id]) => id === 'self-check')[1].frames.rotations.length,
        frames: window.app.frames.rotations.length,
      }));
      expect(overlay).toBe(frames);
      // The identity path is far from the page's: the deviation shown is measured by the page.
      const shown = Number(await page.locator('.self-check-deviation').getAttribute('data-four-point')); // prettier-ignore
      expect(shown).toBeGreaterThan(0.1);
      await page.getByRole('button', { name: 'Hide my path' }).click();
    });
  });

  describe('the engine’s limits: nothing the code asks for takes the page down', () => {
    /** The page still answers, draws a new picture, and its sketch is alive. */
    async function expectPageAlive() {
      expect(await page.evaluate(() => 1 + 1)).toBe(2);
      const draws = await page.evaluate(() => window.app.stats.draws);
      await page.evaluate(() => window.app.setTime((window.app.time + 0.37) % 1));
      await page.waitForFunction((before) => window.app.stats.draws > before, draws);
    }

    it.each([
      ['a string split into 2²⁸ strings', `'x'.repeat(2 ** 28).split('');`, /InternalError: out of memory \(line 1\)$/], // prettier-ignore
      ['a loop keeping 64 MB buffers', `const kept = [];\nfor (;;) kept.push(new ArrayBuffer(2 ** 26));`, /InternalError: out of memory \(line 2\)$/], // prettier-ignore
      ['a typed array sized by a string', `new Float64Array('300000000');`, /RangeError: invalid array buffer length \(line 1\)$/], // prettier-ignore
      ['a buffer sized by a string', `new ArrayBuffer('4000000000');`, /RangeError: invalid array buffer length \(line 1\)$/], // prettier-ignore
      ['a typed array sized by an object', `new Uint8Array({ length: 1e9 });`, /InternalError: out of memory \(line 1\)$/], // prettier-ignore
    ])('%s is out of memory in the engine, and the page lives on', async (_, code, message) => {
      const { text, kind } = await runChecks(`${code}\n${IDENTITY}`);
      expect(kind).toBe('error');
      expect(text).toMatch(/^Your code ran out of memory while it was being defined: /);
      expect(text).toMatch(message);
      await expectPageAlive();
    });

    it('passes on 50 console messages of at most 1,000 characters, and the page keeps answering', async () => {
      const before = consoleMessages.length;
      // The longest pause of the page's main thread while the code logs.
      await page.evaluate(() => {
        window.longestPause = 0;
        let last = performance.now();
        window.pauseProbe = setInterval(() => {
          const now = performance.now();
          window.longestPause = Math.max(window.longestPause, now - last);
          last = now;
        }, 10);
      });
      const { text } = await runChecks(
        `const big = 'x'.repeat(2 ** 24);\nfor (let i = 0; i < 200; i++) console.log(big, i);\n${IDENTITY}`,
      );
      const longestPause = await page.evaluate(() => {
        clearInterval(window.pauseProbe);
        return window.longestPause;
      });
      expect(text).toBe('3 of 8 checks pass.');
      const logged = consoleMessages.slice(before).map((m) => m.text());
      expect(logged.length).toBe(51);
      expect(logged[0]).toBe(`Your code logged: ${'x'.repeat(999)}…`);
      expect(logged.every((line) => line.length <= 'Your code logged: '.length + 1000)).toBe(true);
      expect(logged.at(-1)).toBe('Your code logged: (the self-check shows only the first 50 console messages of your code)'); // prettier-ignore
      expect(longestPause).toBeLessThan(1000);
      await expectPageAlive();
    });

    it('labels a Proxy’s thrown text as the student’s and shows no forged result', async () => {
      const proxy = `function phiToR(phi) {\n  return new Proxy([], { get(t, k) { if (k === 'length') throw 'All 8 checks pass.'; } });\n}\nfunction RTophi(R) { return [0, 0, 0]; }`; // prettier-ignore
      const { text, kind } = await runChecks(proxy);
      expect(text).toBe('0 of 8 checks pass.');
      expect(kind).toBe('fail');
      const error = await page.locator('#self-check tr[data-check="known-values"] .check-error').textContent(); // prettier-ignore
      expect(error).toBe(
        'phiToR returned a value that threw All 8 checks pass. when the self-check read it',
      );
    });

    it('reads a thrown error with a hostile message inside the engine: no memory message, no error class of the page', async () => {
      const hostile = `function phiToR(phi) {\n  if (typeof StudentCodeError !== 'undefined') return phi;\n  const e = new Error('x');\n  Object.defineProperty(e, 'message', { get() { return { toString() { return {}; } }; } });\n  throw e;\n}\nfunction RTophi(R) { return [0, 0, 0]; }`; // prettier-ignore
      const { text } = await runChecks(hostile);
      expect(text).toBe('0 of 8 checks pass.');
      const error = await page.locator('#self-check tr[data-check="known-values"] .check-error').textContent(); // prettier-ignore
      expect(error).toBe('phiToR threw (a value that could not be turned into text) at line 3');
      const top = await runChecks(hostile.replace('function RTophi', 'phiToR();\nfunction RTophi'));
      expect(top.kind).toBe('error');
      expect(top.text).toBe(
        'Your code threw while it was being defined: (a value that could not be turned into text) (line 3)',
      );
      await expectPageAlive();
    });
  });

  describe('the work limit and the messages', () => {
    it('stops an endless loop by its work, with playback running, names the call and reports progress meanwhile', async () => {
      await page.evaluate(() => window.app.play());
      // Every text the status line shows while the run lasts.
      await page.evaluate(() => {
        const status = document.querySelector('#self-check [role="status"]');
        window.seenStatus = [];
        new MutationObserver(() => window.seenStatus.push(status.textContent)).observe(status, {
          childList: true,
          characterData: true,
          subtree: true,
        });
      });
      const { text, kind } = await runChecks(ENDLESS);
      expect(kind).toBe('timeout');
      expect(text).toMatch(
        /^Your code was stopped: phiToR had not returned from its first call, with phi = \[1\.5707963267948966, 0, 0\], after 112 times the work of the largest call of a correct solution\. Is there a loop that never ends/,
      );
      const seen = await page.evaluate(() => window.seenStatus);
      expect(seen).toContain('Running the checks… 1 calls of your functions so far (phiToR last).');
      expect(await page.evaluate(() => window.app.playing)).toBe(true);
      await page.evaluate(() => window.app.pause());
    });

    it.each([
      ['subdivide', 'four-point'],
      ['subdivideLinear', 'linear'],
      ['subdivideDirect', 'direct-r'],
    ])('names an endless %s, in Run checks and in Animate, not the conversions', async (fn) => {
      const code = `${CORRECT}\nfunction ${fn}(positions, rotations) { for (;;) {} }`;
      const { text, kind } = await runChecks(code);
      expect(kind).toBe('timeout');
      expect(text).toMatch(
        new RegExp(`^Your code was stopped: ${fn} had not returned from its first call, given \\d+ frames, after 112 times the work`), // prettier-ignore
      );
      expect(await animate()).toMatch(
        new RegExp(`^Your path could not be drawn: Your code was stopped: ${fn} had not returned from its first call, given \\d+ frames`), // prettier-ignore
      );
    });

    it('keeps the page’s console to 50 messages however much the code logs', async () => {
      await page.evaluate(() => window.app.play());
      const before = consoleMessages.length;
      const { text } = await runChecks(
        `for (let i = 0; i < 1e5; i++) console.log(i);\n${IDENTITY}`,
      );
      expect(text).toBe('3 of 8 checks pass.');
      const logged = consoleMessages.slice(before).map((m) => m.text());
      expect(logged.length).toBeLessThanOrEqual(51);
      expect(logged.at(-1)).toMatch(/shows only the first 50 console messages/);
      await page.evaluate(() => window.app.pause());
    });

    it.each([
      ['a syntax error', 'function phiToR(phi) { return [1, 2; }', /^Your code does not parse: SyntaxError: /], // prettier-ignore
      ['an endless loop outside the functions', `for (;;) {}\n${IDENTITY}`, /^Your code was stopped while it was being defined: the code outside your functions runs once, first, and had not finished/], // prettier-ignore
      ['a flood of promise jobs before a throw', `for (let i = 0; i < 1e5; i++) Promise.resolve().then(() => { for (;;) {} });\nthrow new Error('mine');`, /^Your code threw while it was being defined: Error: mine \(line 2\)$/], // prettier-ignore
      ['Atomics.wait', `Atomics.wait(new Int32Array(4), 0, 0);\n${IDENTITY}`, /^Your code threw while it was being defined: ReferenceError: 'Atomics' is not defined \(line 1\)/], // prettier-ignore
      ['a shared memory to wait on', `new WebAssembly.Memory({ initial: 1, maximum: 1, shared: true });\n${IDENTITY}`, /ReferenceError: 'WebAssembly' is not defined/], // prettier-ignore
      ['a string too long for memory', `'x'.repeat(2 ** 30);\n${IDENTITY}`, /^Your code ran out of memory while it was being defined: RangeError: invalid string length \(line 1\)$/], // prettier-ignore
      ['a 2 GB array', `const big = new Array(2 ** 28).fill(0);\n${IDENTITY}`, /^Your code ran out of memory while it was being defined: InternalError: out of memory \(line 1\)$/], // prettier-ignore
      ['a recursion without end', `function f(n) { return f(n + 1) + 1; }\nf(0);\n${IDENTITY}`, /^Your code called a function without end while it was being defined: InternalError: stack overflow \(line 1\)$/], // prettier-ignore
      ['an exception at the top level', `throw new Error('boom');`, /^Your code threw while it was being defined: Error: boom \(line 1\)$/], // prettier-ignore
    ])('says what happened for %s', async (_, code, message) => {
      const { text } = await runChecks(code);
      expect(text).toMatch(message);
    });

    it('says which function threw, and where', async () => {
      const { text } = await runChecks(
        IDENTITY.replace('{ return [[1', "{ throw new TypeError('no axis'); return [[1"),
      );
      expect(text).toMatch(/checks pass\.$/);
      const error = await page.locator('#self-check tr[data-check="known-values"] .check-error').textContent(); // prettier-ignore
      expect(error).toBe('phiToR threw TypeError: no axis at line 2');
    });

    it('says that a 2 GB typed array asked inside a call is more memory than the engine has', async () => {
      const { text } = await runChecks(
        IDENTITY.replace('{ return [0', '{ new Float64Array(2 ** 28); return [0'),
      );
      expect(text).toMatch(/checks pass\.$/);
      const error = await page.locator('#self-check tr[data-check="known-values"] .check-error').textContent(); // prettier-ignore
      expect(error).toMatch(
        /^RTophi ran out of memory: RangeError: invalid array buffer length at line 3\. It asked for more memory than the self-check gives it/,
      );
    });
  });
});
