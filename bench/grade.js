// node bench/grade.js (in npm run bench): the time `npm run grade` takes for a class of 100
// submissions made by "Download my project" (a third each: the careful conversions with the
// three subdivide functions, the careful conversions alone, the naive ones), each unzipped and
// checked in its own engine: with one worker thread (the baseline) and with one a core, in
// the same run, the folder graded afresh each time. Prints the wall time of each, the time a
// submission, and checks that both runs gave the same grades. A first grading, not timed,
// warms up.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';
import { gradeFolder } from '../scripts/grade/folder.js';
import { diskProjectZip, diskSources } from '../tests/grade/projects.js';
import { CORRECT, NAIVE } from '../tests/selfcheck/students.js';
import { ALL_CORRECT } from '../tests/selfcheck/subdivideStudents.js';
import { recordFigures } from './record.js';

const COUNT = 100;
const CODES = [ALL_CORRECT, CORRECT, NAIVE];
const folder = mkdtempSync(join(tmpdir(), 'grade-bench-'));
const sources = diskSources();
for (let k = 0; k < COUNT; k++) {
  const code = `// Student ${k + 1}\n${CODES[k % CODES.length]}`;
  writeFileSync(join(folder, `student-${String(k + 1).padStart(3, '0')}.zip`), diskProjectZip(code, `Discussion of student ${k + 1}.`, sources)); // prettier-ignore
}

/** Grades the folder with `workers` threads; returns the seconds and the grades' summary. */
async function timed(workers) {
  rmSync(join(folder, 'submissions'), { recursive: true, force: true });
  const start = performance.now();
  const { grades } = await gradeFolder(folder, { workers });
  const seconds = (performance.now() - start) / 1000;
  const summary = grades.map((g) => `${g.file} ${g.checksPassed} ${Object.values(g.subdivides).join(' ')} ${g.problem}`); // prettier-ignore
  return { seconds, summary, problems: grades.filter((g) => g.problem).length };
}

const cores = availableParallelism();
console.log(`grade: ${COUNT} project zips (1/3 all correct with subdivides, 1/3 conversions only, 1/3 naive), unzipped and checked\n`); // prettier-ignore
try {
  // Not timed: the first grading of the folder also warms the main thread's code (the zips'
  // reading and unzipping), which would otherwise count against whichever run comes first.
  await timed(cores);
  const one = await timed(1);
  const many = await timed(cores);
  const row = (label, r) => `  ${label.padEnd(26)} ${r.seconds.toFixed(1).padStart(6)} s  ${((r.seconds * 1000) / COUNT).toFixed(0).padStart(5)} ms a submission`; // prettier-ignore
  console.log(row('1 worker (baseline)', one));
  console.log(row(`${cores} workers (one a core)`, many));
  console.log(`\n  ${(one.seconds / many.seconds).toFixed(2)}× faster; same grades in both runs: ${JSON.stringify(one.summary) === JSON.stringify(many.summary)}; problems: ${one.problems} and ${many.problems}`); // prettier-ignore
  if (JSON.stringify(one.summary) !== JSON.stringify(many.summary))
    throw new Error('the two runs gave different grades: their times would compare nothing');
  await recordFigures('grade', {
    wall: [many.seconds, one.seconds],
    perSubmission: [(many.seconds * 1000) / COUNT, (one.seconds * 1000) / COUNT],
  });
} finally {
  rmSync(folder, { recursive: true, force: true });
}
