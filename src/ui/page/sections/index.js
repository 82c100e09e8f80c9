// The write-up's text, sections 1–6, with slots for the live figures.
export { buildSections } from './sections.js';
