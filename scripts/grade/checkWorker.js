// A worker thread of `npm run grade`: it checks one submission's code at a time, in a fresh
// engine each (src/grade/runChecks.js's checkInEngine, the page's limits and reading), passes
// on the engine's progress reports to the pool, and sends the panel's answer back. The pool
// ends this thread when it falls silent or passes the cap, as the page's supervisor ends the
// page's worker.
import { parentPort } from 'node:worker_threads';
import { checkInEngine } from '../../src/grade/runChecks.js';

parentPort?.on('message', async ({ id, source, capMs }) => {
  const answer = await checkInEngine(source, {
    capMs,
    onProgress: () => parentPort?.postMessage({ id, type: 'progress' }),
  });
  parentPort?.postMessage({ id, type: 'answer', answer });
});
