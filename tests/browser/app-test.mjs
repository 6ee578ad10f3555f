// Browser test of the Trunk build: node app-test.mjs <url of index.html> <output folder>
//
// Opens the app in Debian's headless Chromium (playwright-core, no downloaded browser), fails on
// any console error or uncaught exception (a Rust panic logs one), drags the α slider and checks
// that the plots changed, saves a screenshot, opens three of the paper's studies by URL
// (#study=NAME) and saves a screenshot of each, then runs the #bench mode and saves its JSON line.

import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [url, outDir] = process.argv.slice(2);
if (!url || !outDir) {
  console.error('usage: node app-test.mjs <url> <output folder>');
  process.exit(2);
}

const VIEWPORT = { width: 1280, height: 800 };
// Measured on the 1280×800 screenshot of the default layout: the α slider's rail (side panel,
// first slider of the Suspension group), a rectangle inside the central plots, and the tabs.
const ALPHA_RAIL = { y: 189, from: 30, to: 110 };
const PIN_BUTTON = { x: 59, y: 87 };
const PLOTS = { x: 430, y: 90, width: 820, height: 640 };
const TABS = {
  time: { x: 476, y: 18 },
  phase: { x: 586, y: 18 },
  spectra: { x: 676, y: 18 },
  frf: { x: 766, y: 18 },
  comfort: { x: 872, y: 18 },
  hysteresis: { x: 978, y: 18 },
  validation: { x: 1075, y: 18 },
};

const errors = [];
const userDataDir = mkdtempSync(join(tmpdir(), 'fracride-chromium-'));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: VIEWPORT,
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-gpu',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
  ],
});

function watch(page, name) {
  const lines = [];
  page.on('console', (message) => {
    const text = message.text();
    lines.push(text);
    if (message.type() === 'error') {
      errors.push(`${name}: console error: ${text}`);
    }
  });
  page.on('pageerror', (error) => errors.push(`${name}: page error: ${error.message}`));
  return lines;
}

// Waits until index.html's message box is hidden (the app runs) or shows an error.
async function waitForApp(page) {
  await page.waitForFunction(
    () => {
      const box = document.getElementById('message');
      return box && (box.classList.contains('hidden') || box.classList.contains('error'));
    },
    null,
    { timeout: 60_000 },
  );
  const failed = await page.evaluate(() => document.getElementById('message').classList.contains('error'));
  if (failed) {
    const text = await page.evaluate(() => document.getElementById('message').textContent);
    throw new Error(`the app did not start: ${text}`);
  }
}

let exitCode = 0;
try {
  const page = await context.newPage();
  watch(page, 'app');
  await page.goto(url);
  await waitForApp(page);
  await page.waitForTimeout(1500);
  // Pin the default run: after the drag it is the grey ghost behind the new curves.
  await page.mouse.click(PIN_BUTTON.x, PIN_BUTTON.y);
  await page.waitForTimeout(500);
  await page.screenshot({ path: join(outDir, 'screenshot-before.png') });
  const plotsBefore = await page.screenshot({ clip: PLOTS });

  await page.mouse.move(ALPHA_RAIL.from, ALPHA_RAIL.y);
  await page.mouse.down();
  await page.mouse.move(ALPHA_RAIL.to, ALPHA_RAIL.y, { steps: 12 });
  await page.mouse.up();
  await page.waitForTimeout(1000);
  const plotsAfter = await page.screenshot({ clip: PLOTS });
  await page.screenshot({ path: join(outDir, 'screenshot.png') });
  if (plotsBefore.equals(plotsAfter)) {
    errors.push('dragging the α slider did not change the plots');
  } else {
    console.log('browser test: dragging the α slider changed the plots');
  }

  // Every view, with a pinned ghost in the comparison (a panic in any of them fails the test).
  for (const [name, tab] of Object.entries(TABS)) {
    await page.mouse.click(tab.x, tab.y);
    await page.waitForTimeout(700);
    await page.screenshot({ path: join(outDir, `screenshot-${name}.png`) });
  }

  // Studies by URL: the speed study (sweep, caption with the claims), the validation benchmark
  // and the fractional element's Figure 2. Each must render within a second of the app starting.
  for (const name of ['speed', 'validation', 'hysteresis']) {
    const study = await context.newPage();
    watch(study, `study ${name}`);
    await study.goto(`${url}#study=${name}`);
    await waitForApp(study);
    await study.waitForTimeout(1000);
    await study.screenshot({ path: join(outDir, `screenshot-study-${name}.png`) });
    await study.close();
  }

  const bench = await context.newPage();
  const benchLines = watch(bench, 'bench');
  await bench.goto(`${url}#bench`);
  await waitForApp(bench);
  const started = Date.now();
  let line;
  while (!line && Date.now() - started < 120_000) {
    line = benchLines.find((text) => text.includes('fracride_bench'));
    await bench.waitForTimeout(250);
  }
  if (line) {
    writeFileSync(join(outDir, 'bench.json'), `${line}\n`);
    console.log(`browser test: ${line}`);
  } else {
    errors.push('the #bench run logged no result within 120 s');
  }
  await bench.screenshot({ path: join(outDir, 'screenshot-bench.png') });
  // The bench leaves the four-value α sweep on: the comparison views.
  for (const name of ['frf', 'comfort']) {
    await bench.mouse.click(TABS[name].x, TABS[name].y);
    await bench.waitForTimeout(1000);
    await bench.screenshot({ path: join(outDir, `screenshot-sweep-${name}.png`) });
  }
} catch (error) {
  errors.push(`test failed: ${error.message}`);
} finally {
  await context.close();
  rmSync(userDataDir, { recursive: true, force: true });
}

if (errors.length > 0) {
  console.error(errors.join('\n'));
  exitCode = 1;
} else {
  console.log(`browser test: passed; screenshots in ${outDir}`);
}
process.exit(exitCode);
