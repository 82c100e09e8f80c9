// A worker thread of `npm run grade`: it checks one submission's code at a time, in a fresh
// engine each (src/grade/runChecks.js), telling the pool what runs, and sends the facts back.
// The pool keeps the time limit and ends this thread when it is over, as the page's
// supervisor ends the page's worker.
import { parentPort } from 'node:worker_threads';
import { checkInEngine } from '../../src/grade/runChecks.js';

parentPort?.on('message', async ({ id, source }) => {
  const facts = await checkInEngine(source, (running) =>
    parentPort?.postMessage({ id, type: 'progress', running }),
  );
  parentPort?.postMessage({ id, type: 'facts', facts });
});
