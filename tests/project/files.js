// The files of a student's project zip, in its folder, sorted: shared by the unit test of
// the zip and the browser test that unzips a downloaded one.
export const STUDENT_PROJECT_FILES = Object.freeze([
  'images/four-point.png',
  'images/linear.png',
  'index.html',
  'keyframes.js',
  'p5.license.txt',
  'p5.min.js',
  'sketch.js',
  'student.js',
  'style.css',
]);
