// Offline after one visit and the offer of a newer version (service worker registration).
export { REGISTER_DELAY_MS, startOffline } from './offline.js';
