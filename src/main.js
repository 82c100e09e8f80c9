// Wiring: create the state, the sketch and the controls, and expose them as window.app
// (the handle the other parts of the page and the browser tests use; docs/ARCHITECTURE.md).
import './styles/app.css';
import { createStore } from './state/store.js';
import { createAppHandle } from './state/appHandle.js';
import { createSketch } from './sketch/sketch.js';
import { createControls } from './ui/controls.js';
import { createLegend } from './ui/controlsLegend.js';
import { installShortcuts } from './ui/controlsShortcuts.js';
import { createKeyframePanel } from './ui/keyframePanel.js';
import { initSelfCheck } from './ui/selfCheckPanel.js';
import { initRecorder } from './ui/recorder.js';
import { initPage } from './ui/writeup/index.js';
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

// ---- Other parts of the page: one line each, filled in when the branches are merged. ----
// null when the browser blocks site data: every part then works without saving.
const storage = browserStorage();
initPage(app, { storage });
initSelfCheck(app, { storage });
initRecorder(app);
// ---- end of other parts ----
