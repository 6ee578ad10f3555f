// A CPU profile of the page's main thread during the #bench drag (scripts/profile-page.sh):
// node profile-bench.mjs <url of index.html> <profile file to write> [rows]
// Prints the bench's JSON line, the main thread's JavaScript and wasm time over the drag, and
// the functions with the largest inclusive share of it; "(program)" (the browser's own code)
// and "(idle)" are counted apart.
import { chromium } from 'playwright-core';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [url, out, rows = '40'] = process.argv.slice(2);
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'fracride-profile-')), {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1280, height: 800 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await context.newPage();
let line = null;
page.on('console', (message) => {
  if (message.text().includes('fracride_bench')) line = message.text();
});
const cdp = await context.newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
await page.goto(`${url}#bench`);
// The bench's warm-up frames come first; the load itself is left out.
await page.waitForTimeout(3000);
await cdp.send('Profiler.start');
for (let i = 0; i < 480 && !line; i++) await page.waitForTimeout(250);
const { profile } = await cdp.send('Profiler.stop');
await context.close();
writeFileSync(out, JSON.stringify(profile));
if (!line) {
  console.error('profile-bench: the #bench run logged no result within 120 s');
  process.exit(1);
}
console.log(line);

const nodes = new Map(profile.nodes.map((node) => [node.id, node]));
const parent = new Map();
for (const node of profile.nodes) for (const child of node.children || []) parent.set(child, node.id);
const name = (node) => node.callFrame.functionName || node.callFrame.url || '(anonymous)';
const outside = new Map();
const inclusive = new Map();
let busy = 0;
profile.samples.forEach((id, k) => {
  const dt = profile.timeDeltas[k] || 0;
  const own = name(nodes.get(id));
  if (own === '(program)' || own === '(idle)') {
    outside.set(own, (outside.get(own) || 0) + dt);
    return;
  }
  busy += dt;
  const seen = new Set();
  for (let at = id; at !== undefined; at = parent.get(at)) {
    const label = name(nodes.get(at));
    if (!seen.has(label)) inclusive.set(label, (inclusive.get(label) || 0) + dt);
    seen.add(label);
  }
});
const ms = (us) => (us / 1000).toFixed(1).padStart(8);
console.log(`main thread, JavaScript and wasm: ${ms(busy)} ms; ` +
  [...outside].map(([label, us]) => `${label} ${ms(us).trim()} ms`).join(', '));
const top = [...inclusive].filter(([label]) => label !== '(root)').sort((a, b) => b[1] - a[1]).slice(0, +rows);
for (const [label, us] of top) console.log(`${ms(us)} ms ${(100 * us / busy).toFixed(1).padStart(5)} %  ${label.slice(0, 140)}`);
