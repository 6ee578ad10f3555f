// Browser test of the Trunk build: node app-test.mjs <url of index.html> <output folder>
//
// Opens the app in Debian's headless Chromium (playwright-core, no downloaded browser), fails on
// any console error or uncaught exception (a Rust panic logs one), measures the time from
// navigation to the first frame of the moving car with a warm cache (must be under 2 s), drags
// the α slider and checks that the plots changed and that the URL fragment followed, saves a
// screenshot, opens a shared link with one bad entry and checks the restored state and the note,
// takes screenshots in the dark theme and at tablet portrait size (768×1024), swipes over a plot
// on a touch screen (the view scrolls, the time cursor stays), opens three of the
// paper's studies by URL (#study=NAME) and saves a screenshot of each, opens the viscous-equivalent
// comparison by link (#compare=viscous-equivalent&view=frf), opens a rig record in the Fit
// panel's file chooser and drops a bad file onto it (#view=fit), opens the payload study
// (#view=payload) and logs when its load sweep is complete, then runs the #bench mode
// and saves its JSON line, requiring its 128 × 128 random-road map to fill within 1.5 times its
// computing time. It also prints the gzipped sizes of the two wasm files (the app and
// its compute worker), compares the worker's first result with a native build's
// (`fracride-cli digest`), makes the worker panic (`#dev&crash-worker`) to check that the
// app reports it and goes on, and opens the map and the trade-off by link (desktop and phone),
// waiting for each to complete.

import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const [url, outDir] = process.argv.slice(2);
if (!url || !outDir) {
  console.error('usage: node app-test.mjs <url> <output folder>');
  process.exit(2);
}

const VIEWPORT = { width: 1280, height: 800 };
const TABLET = { width: 768, height: 1024 };
const PHONE = { width: 390, height: 844 };
// Measured on the 1280×800 screenshot of the default layout: the α slider's rail and its
// number field (side panel, first slider of the Suspension group), a rectangle inside the
// central plots, the side panel below its message line, the tabs, the car view's Play/Pause
// button and, in the toolbar, the theme switch and the parameter-panel toggle (at tablet
// size the toolbar's first entry too).
const ALPHA_RAIL = { y: 250, from: 30, to: 110 };
const ALPHA_FIELD = { x: 160, y: 250 };
const PIN_BUTTON = { x: 59, y: 148 };
const PAUSE_BUTTON = { x: 463, y: 75 };
const DARK_THEME = { x: 966, y: 12 };
const PARAMETERS_TOGGLE = { x: 48, y: 12 };
const EXPORT_CSV = { x: 817, y: 12 };
const SAVE_PNG = { x: 901, y: 12 };
const PLOTS = { x: 440, y: 90, width: 820, height: 640 };
// At tablet size on the Loads view: the car's Pause button, the car strip (its time slider
// and the car), the view below it, a point inside its first time plot (front suspension
// travel), and how far a swipe goes (onto the plot below it).
const TOUCH_PAUSE = { x: 33, y: 121 };
const TOUCH_CAR = { x: 0, y: 110, width: 768, height: 250 };
const TOUCH_VIEW = { x: 0, y: 370, width: 768, height: 560 };
const TOUCH_PLOT = { x: 200, y: 640 };
const TOUCH_SWIPE = 250;
const SIDE_PANEL = { x: 0, y: 60, width: 420, height: 720 };
// On the Fit panel (#view=fit) at 1280×800: its Open CSV… button.
const FIT_OPEN = { x: 763, y: 121 };
const TABS = {
  time: { x: 461, y: 43 },
  phase: { x: 517, y: 43 },
  spectra: { x: 579, y: 43 },
  frf: { x: 637, y: 43 },
  comfort: { x: 701, y: 43 },
  iso: { x: 776, y: 43 },
  loads: { x: 844, y: 43 },
  modes: { x: 905, y: 43 },
  hysteresis: { x: 968, y: 43 },
  validation: { x: 1060, y: 43 },
  map: { x: 1126, y: 43 },
  pareto: { x: 1190, y: 43 },
};

// The app logs this once, with performance.now() at its first frame of a moving car.
const MOVING_MARK = 'fracride_first_moving_frame_ms=';
const MAX_MOVING_MS = 2000;
// The app logs this once, with the digest of its first result (see `Analysis::digest`).
const DIGEST_MARK = 'fracride_digest=';
// The worker's wasm and a native build round differently in the last bits of libm's functions;
// their digests (sums of squares over thousands of samples) agree far closer than this.
const DIGEST_TOLERANCE = 1e-9;
// The #bench line's marker, and how much longer than its computing the bench's map may take
// to fill.
const BENCH_MARK = 'fracride_bench';
const MAX_FILL_OVER_COMPUTE = 1.5;
const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

const errors = [];
const userDataDir = mkdtempSync(join(tmpdir(), 'fracride-chromium-'));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: VIEWPORT,
  acceptDownloads: true,
  args: CHROMIUM_ARGS,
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

// Waits (up to `timeoutMs`) for a console line containing `text`; returns it or undefined.
async function waitForLine(page, lines, text, timeoutMs = 30_000) {
  const started = Date.now();
  let line;
  while (!line && Date.now() - started < timeoutMs) {
    line = lines.find((entry) => entry.includes(text));
    if (!line) {
      await page.waitForTimeout(50);
    }
  }
  return line;
}

// The gzipped size of each wasm file, as a static host serves them compressed.
const sizes = {};
for (const name of ['fracride_bg.wasm', 'fracride-worker_bg.wasm']) {
  const bytes = readFileSync(join(ROOT, 'dist', name));
  sizes[name] = { bytes: bytes.length, gzip_bytes: gzipSync(bytes, { level: 9 }).length };
}
writeFileSync(join(outDir, 'wasm-size.json'), `${JSON.stringify(sizes)}\n`);
console.log(`browser test: wasm sizes ${JSON.stringify(sizes)}`);

// Compares the worker's first result (the page's default case) with the native CLI's.
function checkDigest(line) {
  const { fragment, digest } = JSON.parse(line.slice(line.indexOf(DIGEST_MARK) + DIGEST_MARK.length));
  if (fragment !== '') {
    errors.push(`the first result was not the default case: ${fragment}`);
    return;
  }
  const native = JSON.parse(execFileSync('cargo', ['run', '--quiet', '--bin', 'fracride-cli', '--', 'digest'], { cwd: ROOT }).toString());
  let worst = 0;
  for (const [key, value] of Object.entries(native)) {
    const difference = Math.abs(digest[key] - value) / Math.max(Math.abs(value), 1e-300);
    if (!(difference <= DIGEST_TOLERANCE)) {
      errors.push(`the worker's ${key} is ${digest[key]}, natively ${value}`);
    }
    worst = Math.max(worst, difference);
  }
  console.log(`browser test: the worker's result equals the native one on ${Object.keys(native).length} channel digests (largest relative difference ${worst.toExponential(1)})`);
}

let exitCode = 0;
try {
  const page = await context.newPage();
  const lines = watch(page, 'app');
  await page.goto(url);
  await waitForApp(page);
  const cold = await waitForLine(page, lines, MOVING_MARK);
  const digestLine = await waitForLine(page, lines, DIGEST_MARK);
  if (digestLine) {
    checkDigest(digestLine);
  } else {
    errors.push('the app logged no digest of its first result');
  }
  // Reload with the wasm in the cache (HTTP cache and the service worker): the page must show a
  // moving car within MAX_MOVING_MS of navigation.
  await page.waitForTimeout(1000);
  lines.length = 0;
  await page.reload();
  await waitForApp(page);
  const warm = await waitForLine(page, lines, MOVING_MARK);
  if (!cold || !warm) {
    errors.push('the app logged no first moving-car frame');
  } else {
    const coldMs = Number(cold.split('=')[1]);
    const warmMs = Number(warm.split('=')[1]);
    console.log(`browser test: first moving-car frame ${coldMs} ms after navigation (first load), ${warmMs} ms (warm cache)`);
    writeFileSync(join(outDir, 'load-to-moving-car.json'), `${JSON.stringify({ cold_ms: coldMs, warm_ms: warmMs })}\n`);
    if (!(warmMs < MAX_MOVING_MS)) {
      errors.push(`the car moved only ${warmMs} ms after navigation with a warm cache (limit ${MAX_MOVING_MS} ms)`);
    }
  }
  await page.waitForTimeout(1500);
  // Stop the animation (its moving cursor would change the plots by itself), then pin the
  // default run: after the drag it is the grey ghost behind the new curves.
  await page.mouse.click(PAUSE_BUTTON.x, PAUSE_BUTTON.y);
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
  const hash = await page.evaluate(() => window.location.hash);
  // The default run was pinned before the drag: the link names it by what differs (α).
  if (!/^#alpha=[0-9.]+&pin=alpha:0\.5$/.test(hash)) {
    errors.push(`after the α drag the URL fragment is ${JSON.stringify(hash)}, not #alpha=…&pin=alpha:0.5`);
  } else {
    console.log(`browser test: the URL followed the state: ${hash}`);
  }

  // A refused typed value: its message goes to the panel's reserved line, so nothing below it
  // moves, and the α slider it then drags still sits under the mouse.
  // The mouse rests over the plots for both crops, so no hover highlight differs.
  await page.mouse.move(1000, 600);
  await page.waitForTimeout(300);
  const panelBefore = await page.screenshot({ clip: SIDE_PANEL });
  await page.mouse.click(ALPHA_FIELD.x, ALPHA_FIELD.y);
  await page.keyboard.press('Control+A');
  await page.keyboard.type('2');
  await page.keyboard.press('Enter');
  await page.waitForTimeout(600);
  await page.screenshot({ path: join(outDir, 'screenshot-refused.png') });
  await page.mouse.move(1000, 600);
  await page.waitForTimeout(300);
  const panelAfter = await page.screenshot({ clip: SIDE_PANEL });
  if (!panelBefore.equals(panelAfter)) {
    errors.push('a refused typed value changed the side panel below its message line (a control moved)');
  }
  const hashBeforeDrag = await page.evaluate(() => window.location.hash);
  await page.mouse.move(ALPHA_RAIL.to, ALPHA_RAIL.y);
  await page.mouse.down();
  await page.mouse.move(ALPHA_RAIL.from + 20, ALPHA_RAIL.y, { steps: 8 });
  await page.mouse.up();
  await page.waitForTimeout(1000);
  const hashAfterDrag = await page.evaluate(() => window.location.hash);
  if (hashAfterDrag === hashBeforeDrag || !/^#alpha=[0-9.]+&pin=alpha:0\.5$/.test(hashAfterDrag)) {
    errors.push(`after a refused value, dragging the α slider gave ${JSON.stringify(hashAfterDrag)} (before ${JSON.stringify(hashBeforeDrag)})`);
  } else {
    console.log(`browser test: a refused value moved no control; the α slider then dragged to ${hashAfterDrag}`);
  }
  // Back to the first drag's state, which the exports below are named after.
  await page.mouse.click(ALPHA_FIELD.x, ALPHA_FIELD.y);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(hash.match(/^#alpha=([0-9.]+)/)[1]);
  await page.keyboard.press('Enter');
  await page.waitForTimeout(800);

  // Exports: the time view's data as CSV and the window as PNG, both downloads named after
  // the view and the state.
  for (const [button, extension, check] of [
    // The pinned ghost is part of the view: its columns come first, then the current run's.
    [EXPORT_CSV, 'csv', (bytes) => {
      const header = bytes.toString('utf8').split('\n', 1)[0];
      return header.startsWith('t_s@pinned,zc_m@pinned,theta_rad@pinned,') && header.includes(',t_s@current,zc_m@current,');
    }],
    [SAVE_PNG, 'png', (bytes) => bytes.subarray(1, 4).toString('latin1') === 'PNG'],
  ]) {
    const [download] = await Promise.all([
      page.waitForEvent('download', { timeout: 10_000 }),
      page.mouse.click(button.x, button.y),
    ]);
    const name = download.suggestedFilename();
    const path = join(outDir, `export.${extension}`);
    await download.saveAs(path);
    const bytes = readFileSync(path);
    if (!name.startsWith('fracride-time-alpha-') || !name.endsWith(`.${extension}`) || !check(bytes)) {
      errors.push(`the ${extension} export gave ${name} (${bytes.length} bytes) with unexpected contents`);
    } else {
      console.log(`browser test: exported ${name} (${bytes.length} bytes)`);
    }
  }

  // A shared link with a bad entry: the good entries are restored, the bad one is named.
  const shared = await context.newPage();
  const sharedLines = watch(shared, 'shared link');
  await shared.goto(`${url}#alpha=0.8&speed-kmh=100&beta=2`);
  await waitForApp(shared);
  const restored = await waitForLine(shared, sharedLines, 'fracride: link restored');
  const note = await waitForLine(shared, sharedLines, 'beta=2: out of range, valid range (0, 1]');
  if (!restored || !restored.endsWith('#alpha=0.8&speed-kmh=100')) {
    errors.push(`the shared link restored ${JSON.stringify(restored)}`);
  } else if (!note) {
    errors.push('the shared link\'s bad entry beta=2 was not reported');
  } else {
    console.log(`browser test: ${restored}; ${note}`);
  }
  await shared.waitForTimeout(800);
  await shared.screenshot({ path: join(outDir, 'screenshot-shared-link.png') });
  await shared.mouse.click(DARK_THEME.x, DARK_THEME.y);
  await shared.waitForTimeout(800);
  await shared.screenshot({ path: join(outDir, 'screenshot-dark.png') });
  await shared.close();

  // A link note moves no control either: the side panel of a page whose link has a bad entry
  // equals that of a page without one (both show the defaults).
  const panels = [];
  for (const [name, fragment] of [['plain', ''], ['bad entry', '#beta=2']]) {
    const linked = await context.newPage();
    watch(linked, `link ${name}`);
    await linked.goto(`${url}${fragment}`);
    await waitForApp(linked);
    await linked.waitForTimeout(1500);
    panels.push(await linked.screenshot({ clip: SIDE_PANEL }));
    await linked.close();
  }
  if (!panels[0].equals(panels[1])) {
    errors.push('a link note changed the side panel (a control moved)');
  }

  // A 20 000-character link: a short grouped note saying that only 4096 bytes were read; an
  // unknown study named with the valid ones; a link with a view and a sweep.
  for (const [name, fragment, expected] of [
    ['long', `#${'alpha=0.5&'.repeat(2000)}`, 'only its first 4096'],
    ['unknown-study', '#study=nope', 'study=nope'],
    ['view-sweep', '#view=frf&sweep=alpha:0.3,0.5,0.7,1', 'link restored #view=frf&sweep=alpha:0.3,0.5,0.7,1'],
  ]) {
    const linked = await context.newPage();
    const linkedLines = watch(linked, `link ${name}`);
    await linked.goto(`${url}${fragment}`);
    await waitForApp(linked);
    const found = await waitForLine(linked, linkedLines, expected, 10_000);
    await linked.waitForTimeout(1200);
    await linked.screenshot({ path: join(outDir, `screenshot-link-${name}.png`) });
    if (!found) {
      errors.push(`the ${name} link logged no line with ${JSON.stringify(expected)}`);
    } else {
      console.log(`browser test: ${name} link: ${found.slice(0, 160)}`);
    }
    await linked.close();
  }

  // A tablet in portrait: the parameter panel starts collapsed; then opened from the toolbar.
  const tablet = await context.newPage();
  watch(tablet, 'tablet');
  await tablet.setViewportSize(TABLET);
  await tablet.goto(url);
  await waitForApp(tablet);
  await tablet.waitForTimeout(1200);
  await tablet.screenshot({ path: join(outDir, 'screenshot-tablet.png') });
  await tablet.mouse.click(PARAMETERS_TOGGLE.x, PARAMETERS_TOGGLE.y);
  await tablet.waitForTimeout(800);
  await tablet.screenshot({ path: join(outDir, 'screenshot-tablet-parameters.png') });
  await tablet.close();

  // A tablet's touch screen, on the Loads view (taller than the screen), the car paused: a
  // vertical swipe over a time plot scrolls the view and leaves the time cursor, and with it
  // the car strip, as it was; a tap on the plot then moves the cursor.
  const touchBrowser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: CHROMIUM_ARGS });
  const touchContext = await touchBrowser.newContext({ viewport: TABLET, hasTouch: true });
  const touch = await touchContext.newPage();
  const touchLines = watch(touch, 'touch');
  await touch.goto(`${url}#view=loads`);
  await waitForApp(touch);
  await waitForLine(touch, touchLines, MOVING_MARK);
  await touch.waitForTimeout(1000);
  await touch.touchscreen.tap(TOUCH_PAUSE.x, TOUCH_PAUSE.y);
  await touch.waitForTimeout(800);
  const cdp = await touchContext.newCDPSession(touch);
  const swipe = async (x, fromY, toY) => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: fromY }] });
    for (let step = 1; step <= 12; step += 1) {
      const y = fromY + ((toY - fromY) * step) / 12;
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y }] });
      await touch.waitForTimeout(16);
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await touch.waitForTimeout(800);
  };
  const viewBefore = await touch.screenshot({ clip: TOUCH_VIEW });
  const carBefore = await touch.screenshot({ clip: TOUCH_CAR });
  await swipe(TOUCH_PLOT.x, TOUCH_PLOT.y, TOUCH_PLOT.y - TOUCH_SWIPE);
  await touch.screenshot({ path: join(outDir, 'screenshot-touch-swiped.png') });
  const viewSwiped = await touch.screenshot({ clip: TOUCH_VIEW });
  const carSwiped = await touch.screenshot({ clip: TOUCH_CAR });
  if (viewSwiped.equals(viewBefore)) {
    errors.push('touch: a vertical swipe over a plot did not scroll the view');
  } else if (!carSwiped.equals(carBefore)) {
    errors.push('touch: a vertical swipe over a plot moved the time cursor or ran the car');
  } else {
    console.log('browser test: touch: a vertical swipe over a plot scrolled the view and left the time cursor');
  }
  await touch.touchscreen.tap(TOUCH_PLOT.x + 120, TOUCH_PLOT.y - TOUCH_SWIPE);
  await touch.waitForTimeout(800);
  if ((await touch.screenshot({ clip: TOUCH_CAR })).equals(carSwiped)) {
    errors.push('touch: a tap on a time plot did not move the time cursor');
  }
  await touchBrowser.close();

  // A phone: one column of plots, the car fitted to the width, the drawer over the views.
  const phone = await context.newPage();
  watch(phone, 'phone');
  await phone.setViewportSize(PHONE);
  await phone.goto(url);
  await waitForApp(phone);
  await phone.waitForTimeout(1200);
  await phone.screenshot({ path: join(outDir, 'screenshot-phone.png') });
  await phone.mouse.click(PARAMETERS_TOGGLE.x, PARAMETERS_TOGGLE.y);
  await phone.waitForTimeout(800);
  await phone.screenshot({ path: join(outDir, 'screenshot-phone-parameters.png') });
  await phone.close();

  // A HiDPI screen (device pixel ratio 2): the canvas holds two device pixels per CSS pixel,
  // so the layout in CSS pixels is the 1280×800 one, drawn sharp.
  const hidpiBrowser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: CHROMIUM_ARGS });
  const hidpiContext = await hidpiBrowser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 2 });
  const hidpi = await hidpiContext.newPage();
  watch(hidpi, 'hidpi');
  await hidpi.goto(url);
  await waitForApp(hidpi);
  await hidpi.waitForTimeout(1500);
  const canvas = await hidpi.evaluate(() => {
    const element = document.getElementById('the_canvas_id');
    return { width: element.width, height: element.height, cssWidth: element.clientWidth, ratio: window.devicePixelRatio };
  });
  await hidpi.screenshot({ path: join(outDir, 'screenshot-hidpi.png') });
  await hidpiBrowser.close();
  if (canvas.ratio !== 2 || Math.abs(canvas.width - 2 * canvas.cssWidth) > 1) {
    errors.push(`at device pixel ratio 2 the canvas is ${canvas.width} px for ${canvas.cssWidth} CSS px (ratio ${canvas.ratio})`);
  } else {
    console.log(`browser test: HiDPI canvas ${canvas.width}×${canvas.height} device pixels for ${canvas.cssWidth} CSS px`);
  }

  // Every view, with a pinned ghost in the comparison (a panic in any of them fails the test).
  for (const [name, tab] of Object.entries(TABS)) {
    await page.mouse.click(tab.x, tab.y);
    await page.waitForTimeout(700);
    await page.screenshot({ path: join(outDir, `screenshot-${name}.png`) });
  }

  // The design-space views: each page starts on the Time view (the link sets the map's or the
  // road's settings), the car moves, then its tab is clicked, as a user would; the app logs
  // when the map or grid is complete, with the longest frame meanwhile.
  const explored = [
    ['map', '', TABS.map, 'map of 16384 points complete'],
    ['map-random', '#road=random&map=alpha:0.1:1:32,h2:500:20000:32,awz-rms,log-colours', TABS.map, 'map of 1024 points complete'],
    ['pareto', '#road=random', TABS.pareto, 'design grid of 512 points complete'],
  ];
  const explorerTimes = {};
  for (const [name, fragment, tab, mark] of explored) {
    for (const [size, viewport] of [['', VIEWPORT], ['-phone', PHONE]]) {
      const view = await context.newPage();
      const lines = watch(view, `${name}${size}`);
      await view.setViewportSize(viewport);
      if (size === '') {
        await view.goto(`${url}${fragment}`);
        await waitForApp(view);
        await waitForLine(view, lines, MOVING_MARK);
        await view.mouse.click(tab.x, tab.y);
      } else {
        // On a phone the tabs wrap: the view comes from the link.
        const key = name.startsWith('map') ? 'map' : 'pareto';
        await view.goto(`${url}${fragment}${fragment ? '&' : '#'}view=${key}`);
        await waitForApp(view);
      }
      const done = await waitForLine(view, lines, mark, 60_000);
      if (!done) {
        errors.push(`${name}${size}: no "${mark}" within 60 s`);
      } else if (size === '') {
        console.log(`browser test: ${name}: ${done}`);
        explorerTimes[name] = done;
      }
      await view.waitForTimeout(500);
      await view.screenshot({ path: join(outDir, `screenshot-${name}${size}.png`) });
      await view.close();
    }
  }
  // The Fit panel: a rig record opened in the file dialog (the browser's file chooser) is
  // loaded and fitted, and a bad file dropped onto the page is refused with its line and
  // column, the rig record staying loaded.
  const fit = await context.newPage();
  const fitLines = watch(fit, 'fit');
  // Listened for before the page opens: Playwright intercepts the file chooser only once it
  // has a listener, and a listener added just before the click came too late for it here.
  const chooserOpened = fit.waitForEvent('filechooser', { timeout: 90_000 }).catch(() => null);
  await fit.goto(`${url}#view=fit`);
  await waitForApp(fit);
  if (!(await waitForLine(fit, fitLines, 'fits of 3 points complete', 60_000))) {
    errors.push('the Fit panel did not fit its example');
  }
  fitLines.length = 0;
  await fit.mouse.click(FIT_OPEN.x, FIT_OPEN.y);
  const chooser = await chooserOpened;
  if (chooser) {
    await chooser.setFiles(join(ROOT, 'assets', 'data', 'viscous-damper.csv'));
  } else {
    errors.push('Open CSV… in the Fit panel opened no file chooser');
  }
  const opened = await waitForLine(fit, fitLines, 'fracride: fit data loaded: viscous-damper.csv, 8 points');
  const refitted = await waitForLine(fit, fitLines, 'fits of 3 points complete', 60_000);
  if (!opened || !refitted) {
    errors.push(`the file opened in the Fit panel's dialog was not loaded and fitted (${opened}, ${refitted})`);
  } else {
    console.log(`browser test: ${opened}, fitted`);
  }
  await fit.waitForTimeout(500);
  await fit.screenshot({ path: join(outDir, 'screenshot-fit-opened.png') });
  await fit.evaluate(() => {
    const transfer = new DataTransfer();
    transfer.items.add(new File(['f_hz,storage_n_per_m,loss_n_per_m\n1,100,10\n2,NaN,20\n3,100,30\n'], 'bad.csv', { type: 'text/csv' }));
    const canvas = document.querySelector('canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }
  });
  const refused = await waitForLine(fit, fitLines, 'fracride: fit data refused: bad.csv: line 3, column storage_n_per_m');
  if (!refused) {
    errors.push('a bad file dropped onto the Fit panel was not refused with its line and column');
  } else {
    console.log(`browser test: ${refused}`);
  }
  await fit.waitForTimeout(500);
  await fit.screenshot({ path: join(outDir, 'screenshot-fit-refused.png') });
  await fit.close();

  // The payload study, by link: its load sweep comes from the worker, logged when complete.
  const loaded = await context.newPage();
  const loadedLines = watch(loaded, 'payload');
  await loaded.goto(`${url}#view=payload`);
  await waitForApp(loaded);
  const sweepDone = await waitForLine(loaded, loadedLines, 'load sweep of 17 points complete', 60_000);
  if (!sweepDone) {
    errors.push('payload: no "load sweep of 17 points complete" within 60 s');
  } else {
    console.log(`browser test: payload: ${sweepDone}`);
    explorerTimes.payload = sweepDone;
  }
  await loaded.waitForTimeout(1000);
  await loaded.screenshot({ path: join(outDir, 'screenshot-payload.png') });
  await loaded.close();
  writeFileSync(join(outDir, 'explorer-times.json'), `${JSON.stringify(explorerTimes)}\n`);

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

  // The viscous-equivalent comparison by link, on the FRF view: the link is restored and the
  // equivalent drawn as the second run.
  const compared = await context.newPage();
  const comparedLines = watch(compared, 'equivalent');
  await compared.goto(`${url}#compare=viscous-equivalent&view=frf`);
  await waitForApp(compared);
  if (!(await waitForLine(compared, comparedLines, 'link restored #view=frf&compare=viscous-equivalent'))) {
    errors.push(`the comparison's link was not restored: ${comparedLines.join(' | ').slice(0, 400)}`);
  }
  await compared.waitForTimeout(1500);
  await compared.screenshot({ path: join(outDir, 'screenshot-equivalent-frf.png') });
  await compared.close();

  // A worker that panics: the page says so, starts a new worker, and the car moves.
  const crashing = await context.newPage();
  const crashLines = [];
  crashing.on('console', (message) => crashLines.push(message.text()));
  crashing.on('pageerror', (error) => errors.push(`crash-worker: page error: ${error.message}`));
  await crashing.goto(`${url}#dev&crash-worker`);
  await waitForApp(crashing);
  const stopped = await waitForLine(crashing, crashLines, 'the compute worker stopped');
  const recovered = await waitForLine(crashing, crashLines, MOVING_MARK);
  if (!stopped || !recovered) {
    errors.push(`a panicking worker was not reported and replaced: ${crashLines.join(' | ').slice(0, 400)}`);
  } else {
    console.log(`browser test: ${stopped.slice(0, 160)}; the car then moved`);
  }
  await crashing.screenshot({ path: join(outDir, 'screenshot-crash-worker.png') });
  await crashing.close();

  const bench = await context.newPage();
  const benchLines = watch(bench, 'bench');
  await bench.goto(`${url}#bench`);
  await waitForApp(bench);
  const started = Date.now();
  let line;
  while (!line && Date.now() - started < 120_000) {
    line = benchLines.find((text) => text.includes(BENCH_MARK));
    await bench.waitForTimeout(250);
  }
  if (line) {
    writeFileSync(join(outDir, 'bench.json'), `${line}\n`);
    console.log(`browser test: ${line}`);
    // The bench ends with a 128 × 128 random-road map: its fill may take at most half as
    // long again as its computing (the worker is not to wait on the page's frames).
    const figures = JSON.parse(line.slice(line.indexOf('{')))[BENCH_MARK];
    const fillMs = figures.map_random_128_fill_ms;
    const computeMs = figures.map_random_128_compute_ms;
    if (!(fillMs > 0 && computeMs > 0 && fillMs <= MAX_FILL_OVER_COMPUTE * computeMs)) {
      errors.push(`the 128 × 128 random-road map filled in ${fillMs} ms for ${computeMs} ms of computing (limit ${MAX_FILL_OVER_COMPUTE} ×)`);
    } else {
      console.log(`browser test: the 128 × 128 random-road map filled in ${fillMs.toFixed(0)} ms for ${computeMs.toFixed(0)} ms of computing (${(fillMs / computeMs).toFixed(2)} ×)`);
    }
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
