// npm run grade -- FOLDER [--workers N] [--no-unzip]: grades every .zip of FOLDER (a class's
// "Download my project" zips) with the page's checks and writes FOLDER/grades.csv and
// FOLDER/grades.html (scripts/grade/folder.js).
import { stat } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { gradeFolder } from './grade/folder.js';

const args = process.argv.slice(2);
const workersAt = args.indexOf('--workers');
const folder = args.find((a, k) => !a.startsWith('--') && !(workersAt >= 0 && k === workersAt + 1));
const workers = workersAt >= 0 ? Number(args[workersAt + 1]) : availableParallelism();
if (!folder || !(Number.isInteger(workers) && workers >= 1)) {
  console.error('Usage: npm run grade -- FOLDER [--workers N] [--no-unzip]\n  FOLDER holds the students’ .zip files.'); // prettier-ignore
  process.exit(2);
}
try {
  if (!(await stat(folder)).isDirectory()) throw new Error('not a folder');
} catch {
  console.error(`${folder} is not a folder: give the folder that holds the students’ .zip files.`);
  process.exit(2);
}
const started = performance.now();
let graded;
try {
  graded = await gradeFolder(folder, {
    workers,
    unzip: !args.includes('--no-unzip'),
    onGraded: (grade, done, total) =>
      console.log(`${done}/${total} ${grade.file}: ${grade.problem || `${grade.checksPassed}/${grade.checksTotal} checks`}`), // prettier-ignore
  });
} catch (error) {
  console.error(error instanceof Error ? error.message : String(error));
  process.exit(1);
}
const { grades, csv, html } = graded;
const problems = grades.filter((g) => g.problem).length;
console.log(`\n${grades.length} zips graded in ${((performance.now() - started) / 1000).toFixed(1)} s with ${workers} worker thread${workers === 1 ? '' : 's'}, ${problems} with a problem.\nWrote ${csv}\nWrote ${html}`); // prettier-ignore
