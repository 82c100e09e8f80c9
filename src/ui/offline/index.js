// Offline after one visit and the offer of a newer version (service worker registration).
export { startOffline } from './offline.js';
