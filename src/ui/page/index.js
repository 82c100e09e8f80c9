// The class page around the sketch: "Save and share", the live views and the write-up.
export { initPage } from './page.js';
