import { chromium } from 'playwright-core';
import { mkdtempSync } from 'node:fs';
const [w,h,dpr] = process.argv.slice(2).map(Number);
const ctx = await chromium.launchPersistentContext(mkdtempSync('/tmp/raf-'), { executablePath: '/usr/bin/chromium', headless: true, viewport: {width:w,height:h}, deviceScaleFactor: dpr||1,
  args: ['--headless','--no-sandbox','--disable-gpu','--disable-quic','--no-first-run','--disable-background-networking','--disable-component-update','--disable-sync'] });
const page = await ctx.newPage();
let line;
page.on('console', m => { if (m.text().includes('fracride_bench')) line = m.text(); });
await page.goto('http://127.0.0.1:8093/index.html#bench');
const t0 = Date.now();
while (!line && Date.now()-t0 < 120000) await page.waitForTimeout(250);
const j = JSON.parse(line).fracride_bench;
console.log(w,h, 'interval', j.frame_interval_ms.median, 'frame', j.frame_ms.median, j.frame_ms.p95);
await ctx.close();
