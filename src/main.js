// Wiring: create the state, the sketch and the controls, and expose them as window.app.
import { createStore } from './state/store.js';
import { createSketch } from './sketch/sketch.js';
import { createAppHandle } from './state/appHandle.js';

const store = createStore();
const view = await createSketch(store, document.getElementById('sketch'));
const app = createAppHandle(store, view);
store.bindHandle(app);
window.app = app;
