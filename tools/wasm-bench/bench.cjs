// Times the wasm build of the full recompute (see scripts/wasm-bench.sh): nine batches of
// twenty recomputes each, after a warm-up, with and without the α sweep; prints JSON medians.
const { recompute } = require(process.argv[2]);
const { performance } = require('perf_hooks');

const batch = (sweep) => {
  const start = performance.now();
  recompute(20, sweep);
  return (performance.now() - start) / 20;
};
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

recompute(10, true);
const figures = {};
for (const [key, sweep] of [['recompute_median_ms', false], ['recompute_alpha_sweep_median_ms', true]]) {
  figures[key] = median(Array.from({ length: 9 }, () => batch(sweep)));
}
console.log(JSON.stringify({ wasm_in_node: figures }));
