// "Save and share": the toolbar, the status line, restoring on load and saving on change.
export { createSharingToolbar, createStatus, restoreOnLoad, startAutosave } from './sharing.js';
