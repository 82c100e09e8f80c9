/**
 * The panel "Check your own functions": a student pastes phiToR and RTophi, runs the checks
 * (in a worker, with a time limit), reads which cases fail and why, and animates the sketch
 * with their functions, writes what went wrong in their own words beside the code, and
 * downloads the assignment's web site (project.js). The code and the discussion are kept in
 * localStorage and follow the page's other tabs (an older tab never saves over newer text).
 * Call `initSelfCheck(app)` once
 * from src/main.js; it fills `<section id="self-check">` (created if the page has none).
 */
import '../../styles/selfcheck.css';
import '../../styles/project.css';
import { runInWorker } from '../../selfcheck/client.js';
import { createCodeKeeper, DISCUSSION_KEY } from '../../selfcheck/storage.js';
import { TEMPLATE } from '../../selfcheck/template.js';
import { createAnimation } from './animation.js';
import { h, sectionById } from '../dom.js';
import { progressText, summarize } from './format.js';
import { keepBox } from './keep.js';
import { checkReport, createProjectDownloads } from './project.js';
import { createResetDialog } from './reset.js';
import { renderResults } from './results.js';
import { renderSubdivideResults } from './subdivide.js';

/**
 * Builds the self-check panel for `app` (the window.app handle: keyframes, levels, closed,
 * scheme, subscribe, setOverlay) and returns `{ runChecks(), animate(), section }`.
 * @param {import('../../app.js').PoseApp} app
 * @param {{ storage?: Storage | null, win?: Pick<Window, 'addEventListener'> | null }} [options]
 */
export function initSelfCheck(app, { storage = globalThis.localStorage, win = globalThis } = {}) {
  const section = sectionById('self-check', 'Check your own functions');
  section.classList.add('self-check');
  section.setAttribute('aria-labelledby', 'self-check-title');
  section.removeAttribute('aria-label');

  const code = h('textarea', {
    id: 'self-check-code',
    class: 'self-check-code',
    spellcheck: 'false',
    autocomplete: 'off',
    autocapitalize: 'off',
    rows: 24,
    'aria-describedby': 'self-check-about',
  });
  const keeper = createCodeKeeper(storage, TEMPLATE);
  code.value = keeper.text;
  const discussion = h('textarea', {
    id: 'self-check-discussion',
    class: 'self-check-discussion',
    rows: 6,
    'aria-describedby': 'self-check-discussion-about',
  });
  const discussionKeeper = createCodeKeeper(storage, '', DISCUSSION_KEY);
  discussion.value = discussionKeeper.text;
  const discussionNote = h('p', { class: 'self-check-saved', 'aria-live': 'polite' });
  /**
   * The latest run's results for the project's page, with the code they belong to (null
   * until the checks have run; a run that failed or was stopped leaves its message).
   * @type {{ source: string, report: import('../../project/project.js').CheckReport } | null}
   */
  let lastReport = null;

  const status = h('p', { class: 'self-check-status', role: 'status', 'aria-live': 'polite' });
  const staleNote = h('p', { class: 'self-check-stale', 'aria-live': 'polite' });
  const savedNote = h('p', { class: 'self-check-saved', 'aria-live': 'polite' });
  const results = h('div', { class: 'self-check-results-box' });
  const subdivideResults = h('div', { class: 'self-check-subdivide-box' });
  const subdivideStatus = h('p', {
    class: 'self-check-subdivide-summary',
    'aria-live': 'polite',
  });
  const runButton = h('button', { type: 'button', text: 'Run checks' });
  const animateButton = h('button', { type: 'button', text: 'Animate with my functions' });
  const resetButton = h('button', { type: 'button', text: 'Reset template' });
  const animationBox = h('div', { class: 'self-check-animation' });
  const reset = createResetDialog();
  const projectDownloads = createProjectDownloads(app, {
    getCode: () => code.value,
    getDiscussion: () => discussion.value,
    getReport: reportFor,
  });

  section.append(
    h('h2', { id: 'self-check-title', text: 'Check your own functions' }),
    h('p', { id: 'self-check-about', class: 'self-check-about' }, [
      'Write the assignment’s ',
      h('code', { text: 'phiToR(phi)' }),
      ' and ',
      h('code', { text: 'RTophi(R)' }),
      ' in JavaScript, with R as 3 rows of 3 numbers (R[i][j] is row i, column j). ' +
        'They are checked on the cases that break naive code and can drive the animation. ' +
        'You may add subdivide, subdivideLinear and subdivideDirect (see the end of the template): each one you write is checked too, and animated. ' +
        'Your code runs in a JavaScript engine of its own (QuickJS, in a worker), with no access to the page or the network, and is stopped when a call of your functions does far more work than a correct one needs (a loop that never ends). ' +
        'It is kept in this browser only.',
    ]),
    h('label', {
      for: code.id,
      class: 'self-check-code-label',
      text: 'Your phiToR and RTophi',
    }),
    code,
    savedNote,
    h('label', {
      for: discussion.id,
      class: 'self-check-code-label',
      text: 'What went wrong, in your words',
    }),
    h('p', {
      id: 'self-check-discussion-about',
      class: 'self-check-about',
      text: 'For your project’s web page: what you saw go wrong (with direct R, near θ = π, at the ends) and why. Kept in this browser with your code.',
    }),
    discussion,
    discussionNote,
    h('div', { class: 'self-check-actions' }, [runButton, animateButton, resetButton]),
    status,
    staleNote,
    subdivideStatus,
    results,
    subdivideResults,
    animationBox,
    projectDownloads.element,
    reset.dialog,
  );

  function discussionNoteText(/** @type {string} */ text, kind = 'ok') {
    discussionNote.textContent = text;
    discussionNote.dataset.kind = kind;
  }
  keepBox(discussion, discussionKeeper, { storage, win, note: discussionNoteText, what: 'Your discussion' }); // prettier-ignore

  function report(/** @type {string} */ text, kind = 'ok') {
    status.textContent = text;
    status.dataset.kind = kind;
  }

  /** Whether a reload (one that repairs the page's kept copy) loses nothing: the code and the discussion are kept. */
  const mayReload = () => keeper.text === code.value && discussionKeeper.text === discussion.value; // prettier-ignore
  const animation = createAnimation(app, animationBox, {
    report,
    getSource: () => code.value,
    mayReload,
  });

  function note(/** @type {string} */ text, kind = 'ok') {
    savedNote.textContent = text;
    savedNote.dataset.kind = kind;
  }
  keepBox(code, keeper, { storage, win, note, what: 'Your code' });

  /** @type {Map<HTMLButtonElement, number>} the works under way of each button */
  const holds = new Map();

  /**
   * Runs `work` with `button` disabled and the section marked busy.
   * @template T
   * @param {HTMLButtonElement} button
   * @param {() => Promise<T>} work
   * @returns {Promise<T>}
   */
  async function busy(button, work) {
    section.setAttribute('aria-busy', 'true');
    button.disabled = true;
    holds.set(button, (holds.get(button) ?? 0) + 1);
    try {
      return await work();
    } finally {
      // A cancelled run ends while the one that replaced it goes on: the last to end frees.
      const left = /** @type {number} */ (holds.get(button)) - 1;
      holds.set(button, left);
      if (left === 0) button.disabled = false;
      if ([...holds.values()].every((n) => n === 0)) section.removeAttribute('aria-busy');
    }
  }

  /** Says, under the status line, whether the results shown are of the code in the box. */
  function showStaleness() {
    const stale = lastReport !== null && lastReport.source !== code.value;
    staleNote.textContent = stale
      ? 'Not checked since the last edit: these results are of your code before it. Run the checks again (“Download my project” does it for you).'
      : '';
    section.dataset.checked = lastReport === null ? 'never' : stale ? 'stale' : 'current';
  }
  code.addEventListener('input', showStaleness);

  /**
   * Resolves to the check results of exactly `source`: the last run's when it was of this
   * code, or else those of a run made now (shown in the panel too).
   * @param {string} source
   */
  async function reportFor(source) {
    if (lastReport?.source !== source) await runChecks(source);
    return lastReport?.source === source ? lastReport.report : null;
  }

  /** @type {{ cancel: () => void } | null} the run of the checks under way, the latest */
  let current = null;

  /**
   * Runs the checks on `source` and shows their results. A run started while another is under
   * way ("Download my project" after an edit) cancels it: only the latest run's answer is
   * shown and kept, never that of the code before the edit, whenever it would end.
   * @param {string} [source]
   */
  async function runChecks(source = code.value) {
    current?.cancel();
    return busy(runButton, async () => {
      report('Running the checks…', 'busy');
      results.replaceChildren();
      subdivideResults.replaceChildren();
      subdivideStatus.textContent = '';
      // A run under way has no results yet: the last run's are not shown as this code's.
      lastReport = null;
      showStaleness();
      /** @type {import('../../selfcheck/client.js').Run<import('../../selfcheck/protocol.js').CheckRequest>} */
      const run = runInWorker(
        { type: 'check', source },
        {
          onProgress: (progress) => current === run && report(progressText('Running the checks', progress), 'busy'), // prettier-ignore
          mayReload,
        },
      );
      current = run;
      const answer = await run.result;
      if (current !== run) return answer;
      current = null;
      status.dataset.elapsedMs = String(Math.round(answer.elapsedMs));
      if (answer.type !== 'checks') {
        report(answer.message, answer.type === 'timeout' ? 'timeout' : 'error');
        lastReport = { source, report: checkReport(answer, answer.message, new Date(), source) };
        showStaleness();
        return answer;
      }
      results.replaceChildren(renderResults(answer.rows));
      const subdivide = renderSubdivideResults(answer.subdivideRows);
      subdivideResults.replaceChildren(subdivide.element);
      subdivideStatus.textContent = subdivide.summary;
      const allPass = answer.rows.every((/** @type {{ status: string }} */ row) => row.status === 'pass'); // prettier-ignore
      report(summarize(answer.rows), allPass ? 'ok' : 'fail');
      const summary = [summarize(answer.rows), subdivide.summary].join(' ').trim();
      lastReport = { source, report: checkReport(answer, summary, new Date(), source) };
      showStaleness();
      return answer;
    });
  }

  async function animate() {
    return busy(animateButton, async () => {
      report('Computing your path…', 'busy');
      return animation.animate(code.value);
    });
  }

  runButton.addEventListener('click', () => runChecks());
  animateButton.addEventListener('click', animate);
  resetButton.addEventListener('click', async () => {
    if (!(await reset.ask())) {
      report('Your code was kept.', 'ok');
      return;
    }
    code.value = TEMPLATE;
    showStaleness();
    const problem = keeper.reset(code.value);
    note('');
    results.replaceChildren();
    subdivideResults.replaceChildren();
    subdivideStatus.textContent = '';
    animation.hide();
    report(
      problem ? `The template is back, but could not be kept: ${problem}` : 'The template is back.',
      'ok',
    );
    code.focus();
  });

  return { section, runChecks, animate, hide: animation.hide };
}
