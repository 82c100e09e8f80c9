// Recording the animation as a GIF or a WebM video.
export { initRecorder } from './recorder.js';
