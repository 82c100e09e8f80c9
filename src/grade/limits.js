// The limits of reading a class's submissions, with the reason for each value. A project zip
// made by "Download my project" holds 9 files, about 1.2 MB unzipped (p5.min.js is 1.1 MB of
// it); these leave room for a student's own additions and refuse anything that could only be
// a mistake or an attack (a zip bomb inflates 1 kB into 1 MB) before it fills the disk or
// the memory of the grader.

/** Largest zip read, in bytes. */
export const MAX_ZIP_BYTES = 64 * 2 ** 20;

/** Most entries of one zip. */
export const MAX_ENTRIES = 1000;

/** Largest unzipped entry, in bytes: p5.min.js is 1.1 MB, a capture a few hundred kB. */
export const MAX_ENTRY_BYTES = 16 * 2 ** 20;

/** Largest unzipped total of one zip, in bytes. */
export const MAX_TOTAL_BYTES = 64 * 2 ** 20;

/** Longest discussion kept for the report, in characters (the words are counted in all of it). */
export const MAX_DISCUSSION_SHOWN = 20_000;

/**
 * Most bytes of captures the "Grade submissions" page keeps for a class (it shows them from
 * memory): a project's two captures are a few hundred kB, but a zip of 60 kB can inflate to
 * 64 MB of PNG, and a few dozen of those would fill the tab. Captures past it are named, not shown.
 */
export const MAX_CAPTURE_BYTES_KEPT = 256 * 2 ** 20;
