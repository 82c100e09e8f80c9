// The Node benchmarks' timer (bench/run.js, bench/update.js).

/**
 * Median milliseconds of one call of fn(k), k counting the calls, for about `budgetMs`, after
 * a warm-up. Counted in CPU time of this process (batches of `batch` calls, process.cpuUsage
 * has ~1 ms grain), so that other processes on a busy machine do not inflate the figures.
 */
export function cpuTime(fn, budgetMs = 600, batch = 10) {
  let k = 0;
  for (; k < 5; k++) fn(k);
  const samples = [];
  const start = performance.now();
  while (performance.now() - start < budgetMs || samples.length < 10) {
    const before = process.cpuUsage();
    for (let b = 0; b < batch; b++) fn(k++);
    const used = process.cpuUsage(before);
    samples.push((used.user + used.system) / 1000 / batch);
  }
  samples.sort((a, b) => a - b);
  return samples[Math.floor(samples.length / 2)];
}
