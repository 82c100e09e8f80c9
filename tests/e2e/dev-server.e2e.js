// The README's first command starts Vite's dev server: the page must work there too,
// with p5's modules served one by one through the offline plugin.
import { readFileSync, writeFileSync } from 'node:fs';
import { createServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';

describe('the page on the dev server (npm run dev)', () => {
  let browser;
  let server;
  beforeAll(async () => {
    server = await createServer({ logLevel: 'silent', server: { port: 0, host: '127.0.0.1' } });
    await server.listen();
    browser = await launchBrowser();
  });
  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('loads the sketch with no console error and no request off its origin', async () => {
    const { port } = server.httpServer.address();
    const { page, context, consoleErrors, externalRequests } = await openPage(
      browser,
      `http://127.0.0.1:${port}/`,
    );
    await page.waitForFunction(() => window.app?.frames?.count > 0, null, { timeout: 90_000 });
    expect(await page.evaluate(() => window.app.keyframes.length)).toBeGreaterThanOrEqual(2);
    expect(consoleErrors).toEqual([]);
    expect(externalRequests).toEqual([]);
    await context.close();
  });

  it('shows a saved write-up section in the open page, its live figure kept', async () => {
    const { port } = server.httpServer.address();
    const { page, context, consoleErrors } = await openPage(browser, `http://127.0.0.1:${port}/`);
    await page.waitForFunction(() => document.querySelector('#smoothness #velocity-figure'), null, {
      timeout: 90_000,
    });
    // A handle on the figure's element: the same node must be in the new text.
    await page.evaluate(() => {
      window.__velocityFigure = document.getElementById('velocity-figure');
    });
    const file = 'writeup/06-smoothness.md';
    const before = readFileSync(file, 'utf8');
    const added = 'A sentence an instructor just added.';
    try {
      writeFileSync(file, before.replace('\n\n', `\n\n${added}\n\n`));
      await page.waitForFunction(
        (text) => document.getElementById('smoothness')?.textContent.includes(text),
        added,
        { timeout: 30_000 },
      );
      expect(
        await page.evaluate(
          () =>
            document.querySelector('#smoothness #velocity-figure') === window.__velocityFigure &&
            document.querySelectorAll('#smoothness').length === 1,
        ),
      ).toBe(true);
    } finally {
      // A second save within moments of the first reaches Vite's file watcher as one change
      // (seen here: the restore went unnoticed), so the file is put back a second later, as
      // an instructor's next save would be.
      await new Promise((resolve) => setTimeout(resolve, 1000));
      writeFileSync(file, before);
    }
    await page.waitForFunction(
      (text) => !document.getElementById('smoothness')?.textContent.includes(text),
      added,
      { timeout: 30_000 },
    );
    expect(consoleErrors).toEqual([]);
    await context.close();
  });
});
