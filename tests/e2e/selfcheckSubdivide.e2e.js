// The student's subdivide functions in the self-check panel, in Chromium, used as a student
// would: paste code into the labelled text area, press the buttons, read the rows and the
// hints, follow a hint's link from the keyboard, animate and pick the path to draw.
import { describe, expect, it } from 'vitest';
import { CORRECT } from '../selfcheck/students.js';
import { paste, runChecks, useSelfCheckPage } from './selfcheckHelpers.js';
import { ALL_CORRECT, SUBDIVIDE_DIRECT_AS_PHI, SUBDIVIDE_TYPO } from '../selfcheck/subdivideStudents.js'; // prettier-ignore
import { axeOn } from './axe.js';

/** Presses "Run checks" and resolves once the run is over and the subdivide rows are shown. */
async function runSubdivideChecks(page) {
  await runChecks(page);
  await page.locator('.self-check-subdivide').waitFor();
}

/** Returns { id: { status, shown, error, where, hint, link, note } } of the subdivide table. */
function readRows(page) {
  return page.evaluate(() => {
    const rows = {};
    for (const tr of document.querySelectorAll('#self-check tr[data-subdivide-check]')) {
      const id = tr.dataset.subdivideCheck;
      const hint = document.querySelector(`#self-check tr[data-subdivide-hint-for="${id}"]`);
      const note = document.querySelector(`#self-check tr[data-subdivide-note-for="${id}"]`);
      rows[id] = {
        status: tr.dataset.status,
        shown: tr.querySelector('.check-status').textContent,
        error: tr.querySelector('.check-error').textContent,
        where: tr.querySelector('.check-input').textContent,
        hint: hint?.querySelector('p').textContent ?? null,
        link: hint?.querySelector('a').getAttribute('href') ?? null,
        note: note?.textContent ?? null,
      };
    }
    return rows;
  });
}

const overlay = (page) =>
  page.evaluate(() => {
    const found = window.app.overlays.find(([id]) => id === 'self-check');
    if (!found) return null;
    const { frames, label } = found[1];
    const ref = window.app.frames;
    let worst = 0;
    for (let i = 0; i < ref.rotations.length; i++) {
      for (let k = 0; k < 9; k++) {
        worst = Math.max(worst, Math.abs(frames.rotations[i][k] - ref.rotations[i][k]));
      }
      for (let k = 0; k < 3; k++) {
        worst = Math.max(worst, Math.abs(frames.positions[i][k] - ref.positions[i][k]));
      }
    }
    return { label, count: frames.rotations.length, expected: ref.rotations.length, worst };
  });

// Each page load costs seconds of software WebGL on a busy machine: the tests share one page.
describe('the student’s subdivide in the self-check panel', { timeout: 180_000 }, () => {
  const shared = useSelfCheckPage();

  it('says “not written yet” for each subdivide function the code does not define', async () => {
    const { page } = shared.opened;
    await paste(page, CORRECT);
    await runSubdivideChecks(page);
    expect(await page.locator('#self-check [role="status"]').first().textContent()).toBe(
      'All 8 checks pass.',
    );
    const rows = await readRows(page);
    expect(Object.keys(rows)).toEqual([
      'subdivide:missing',
      'subdivideLinear:missing',
      'subdivideDirect:missing',
    ]);
    for (const row of Object.values(rows)) expect(row.shown).toBe('○ Not written yet');
    expect(await page.locator('.self-check-subdivide-summary').textContent()).toBe(
      'subdivide: not written yet. subdivideLinear: not written yet. subdivideDirect: not written yet.',
    );
  });

  it('passes every check of correct subdivide functions, and says direct R’s frames are not rotations', async () => {
    const { page } = shared.opened;
    await paste(page, ALL_CORRECT);
    await runSubdivideChecks(page);
    expect(await page.locator('.self-check-subdivide-summary').textContent()).toBe(
      'subdivide: all 7 checks pass. subdivideLinear: all 6 checks pass. subdivideDirect: all 7 checks pass.',
    );
    // How long the worker took for all the checks (printed for the record; no timing assertion).
    const ms = await page.locator('#self-check [role="status"]').first().getAttribute('data-elapsed-ms'); // prettier-ignore
    console.log(`all checks with three subdivide functions: ${ms} ms in the worker`);
    const rows = await readRows(page);
    expect(Object.keys(rows)).toHaveLength(20);
    for (const [id, row] of Object.entries(rows)) {
      expect(row.shown, id).toBe('✓ Pass');
      expect(row.hint, id).toBeNull();
    }
    expect(rows['subdivideDirect:averages-r'].note).toMatch(
      /^As expected, these frames are not rotations: the worst has det R = -?\d/,
    );
    // The table is read by its headers: a caption, column headers, a header per function.
    const table = page.getByRole('table', { name: /Checked with your own phiToR and RTophi/ });
    expect(await table.getByRole('rowheader', { name: /^The end rule/ }).count()).toBe(2);
    expect(await table.getByRole('columnheader').allTextContents()).toEqual([
      'Check',
      'Result',
      'Worst error',
      'Where',
    ]);
    const results = await axeOn(page).include('.self-check-subdivide').analyze();
    expect(results.violations.map((v) => `${v.id}: ${v.help}`)).toEqual([]);
  });

  it('fails the end rule of x(n+1) read as 0 with the typo hint, whose link works from the keyboard', async () => {
    const { page } = shared.opened;
    await paste(page, CORRECT + SUBDIVIDE_TYPO);
    await runSubdivideChecks(page);
    const rows = await readRows(page);
    const failed = Object.keys(rows).filter((id) => rows[id].status === 'fail');
    expect(failed).toEqual(['subdivide:ends']);
    const ends = rows['subdivide:ends'];
    expect(ends.shown).toBe('✗ Fail');
    expect(ends.error).toMatch(/^\d\.\de-1$/);
    expect(ends.where).toMatch(/^the assignment’s keyframes; frame 5; your x = \[.*\], the rule’s \[.*\]$/); // prettier-ignore
    expect(ends.hint).toMatch(/x\(n\+1\) read as 0/);
    expect(ends.hint).toMatch(/typo for x\(n\)/);
    expect(ends.link).toBe('#subdivision');
    expect(await page.locator('.self-check-subdivide-summary').textContent()).toBe(
      'subdivide: 6 of 7 checks pass. subdivideLinear: not written yet. subdivideDirect: not written yet.',
    );
    const link = page.getByRole('link', { name: 'Read more: Subdivision: the rules' });
    await link.focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => location.hash === '#subdivision');
    expect(await page.evaluate(() => document.getElementById('subdivision') !== null)).toBe(true);
  });

  it('fails only “Averages R” for a subdivideDirect that averages φ', async () => {
    const { page } = shared.opened;
    await paste(page, CORRECT + SUBDIVIDE_DIRECT_AS_PHI);
    await runSubdivideChecks(page);
    const rows = await readRows(page);
    expect(Object.keys(rows).filter((id) => rows[id].status === 'fail')).toEqual([
      'subdivideDirect:averages-r',
    ]);
    expect(rows['subdivideDirect:averages-r'].hint).toMatch(/returns rotations/);
    expect(rows['subdivideDirect:averages-r'].link).toBe('#direct-r');
    expect(rows['subdivideDirect:averages-r'].note).toMatch(/^Your frames are all rotations/);
  });

  it('animates with the student’s own subdivide functions, beside the page’s path', async () => {
    const { page } = shared.opened;
    await page.evaluate(() => {
      window.app.setScheme('four-point');
      window.app.setLevels(3);
    });
    await paste(page, ALL_CORRECT);
    const canvas = page.locator('canvas').first();
    await canvas.scrollIntoViewIfNeeded();
    // A loaded machine draws slowly: the screenshot waits for the canvas to hold still.
    const before = await canvas.screenshot({ timeout: 60_000 });
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    await expect.poll(() => overlay(page).then((o) => o?.label), { timeout: 20_000 }).toBe('Your subdivide (4-point)'); // prettier-ignore
    const drawn = await overlay(page);
    expect(drawn.count).toBe(drawn.expected);
    expect(drawn.worst).toBeLessThan(1e-12);
    const deviation = page.locator('.self-check-deviation');
    expect(await deviation.textContent()).toMatch(
      /4-point from your subdivide \d\.\de-\d+ \(frame \d+, t = [\d.]+\)/,
    );
    expect(await deviation.textContent()).toMatch(/Direct R from your subdivideDirect /);
    expect(await deviation.getAttribute('data-four-point-source')).toBe('subdivide');
    expect(Number(await deviation.getAttribute('data-direct-r'))).toBeLessThan(1e-12);
    expect(await page.locator('#self-check [role="status"]').first().textContent()).toBe(
      'Your 4-point path, made by your subdivide applied 3 times, is drawn in teal.',
    );
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)))); // prettier-ignore
    const after = await canvas.screenshot({ timeout: 60_000 });
    expect(after.equals(before)).toBe(false);

    const direct = page.getByRole('radio', { name: 'My direct-R path' });
    expect(await direct.isEnabled()).toBe(true);
    await direct.check();
    await expect.poll(() => overlay(page).then((o) => o?.label), { timeout: 10_000 }).toBe('Your subdivideDirect (Direct R)'); // prettier-ignore
    await page.getByRole('button', { name: 'Hide my path' }).click();
    expect(await overlay(page)).toBeNull();
    expect(await direct.isDisabled()).toBe(true);
  });

  it('shows how far a wrong end rule takes the path, and where', async () => {
    const { page } = shared.opened;
    await page.evaluate(() => window.app.setScheme('four-point'));
    await paste(page, CORRECT + SUBDIVIDE_TYPO);
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    const deviation = page.locator('.self-check-deviation');
    await expect.poll(() => deviation.getAttribute('data-four-point-source'), { timeout: 20_000 }).toBe('subdivide'); // prettier-ignore
    expect(Number(await deviation.getAttribute('data-four-point'))).toBeGreaterThan(0.05);
    const drawn = await overlay(page);
    expect(drawn.label).toBe('Your subdivide (4-point)');
    expect(drawn.worst).toBeGreaterThan(0.05);
    await page.getByRole('button', { name: 'Go to the largest deviation' }).click();
    const frame = Number(/4-point from your subdivide \S+ \(frame (\d+)/.exec(await deviation.textContent())[1]); // prettier-ignore
    await expect.poll(() => page.evaluate(() => window.app.frameIndex), { timeout: 10_000 }).toBe(frame); // prettier-ignore
    expect(await page.evaluate(() => window.app.playing)).toBe(false);
    expect(await page.locator('#self-check [role="status"]').first().textContent()).toBe(
      `Paused at frame ${frame}, where your 4-point path is farthest from the page’s.`,
    );
    // The linear path still comes from the page's rule with the student's conversions.
    expect(await deviation.getAttribute('data-linear-source')).toBe('conversions');
    expect(await deviation.textContent()).toMatch(/^Largest deviation from the page’s path: Linear \d\.\de-\d+ \(frame \d+\), 4-point from your subdivide \d\.\de-\d \(frame \d+, t = [\d.]+\)\.$/); // prettier-ignore
    await page.getByRole('button', { name: 'Hide my path' }).click();
  });
});
