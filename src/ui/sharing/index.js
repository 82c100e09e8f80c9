// "Save and share": the toolbar and status line, the user's own setup kept safe across links,
// tabs and unreadable saves (session.js), and its banners.
export { applyImport, createSharingToolbar, createStatus, download } from './sharing.js';
export { createSavedWorkBanners } from './banner.js';
export { restoreSetup, SAVING_OFF, startSavedWork } from './session.js';
