// Wiring: create the state, the sketch and the controls, and expose them as window.app
// (the handle the other parts of the page and the browser tests use; docs/ARCHITECTURE.md).
import './styles/app.css';
import { createStore } from './state/store.js';
import { createAppHandle } from './state/appHandle.js';
import { createSketch } from './sketch/sketch.js';
import {
  createControls,
  createKeyframePanel,
  createLegend,
  installShortcuts,
} from './ui/controls/index.js';
import { initSelfCheck } from './ui/selfcheck/index.js';
import { initRecorder } from './ui/recorder/index.js';
import { initPage } from './ui/page/index.js';
import { browserStorage } from './state/storage.js';

const message = document.getElementById('app-message');
/** Shows a short message under the sketch; kind 'error' marks a refusal. */
function say(text, kind = 'info') {
  message.textContent = text;
  message.dataset.kind = kind;
}

const store = createStore();
const view = await createSketch(store, document.getElementById('sketch'), { say });
const app = createAppHandle(store, view);
store.bindHandle(app);
window.app = app;

createLegend(app, document.getElementById('app-legend'));
createControls(app, document.getElementById('controls'), say);
createKeyframePanel(app, document.getElementById('keyframe-panel'), say);
installShortcuts(app, say);
say('Drag an orange keyframe to move it, Shift+drag to turn it; drag empty space to orbit.');

// The parts of the page around the sketch; storage is null when the browser blocks site
// data, and every part then works without saving.
const storage = browserStorage();
initPage(app, { storage });
initSelfCheck(app, { storage });
initRecorder(app);
