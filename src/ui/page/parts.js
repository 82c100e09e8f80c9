// The mark between two parts of a section's HTML: build/writeup.js puts it between top-level
// blocks of the text, and sections.js parses a section a part a task (the longest section's
// typeset HTML was a long task to parse at 4× CPU in one piece). A comment: the HTML parses
// the same with or without it.
export const PART_BREAK = '<!--part-->';
