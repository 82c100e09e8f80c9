// Helpers of the self-check's browser tests: typing a student's code and running the checks.

/** Puts `code` in the self-check's code box, as a student pasting it. */
export async function paste(page, code) {
  await page.getByLabel('Your phiToR and RTophi').fill(code);
}

/** Presses "Run checks" and resolves to the status line once the run is over. */
export async function runChecks(page) {
  await page.getByRole('button', { name: 'Run checks' }).click();
  await page.waitForFunction(() => {
    const s = document.querySelector('#self-check [role="status"]');
    return s && s.dataset.kind !== 'busy' && s.textContent !== '';
  });
  return page.locator('#self-check [role="status"]').first().textContent();
}
