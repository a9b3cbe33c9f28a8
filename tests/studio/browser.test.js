// The studio end to end in a real browser: Playwright (playwright-core, pinned in
// tests/studio/package-lock.json) drives Debian's chromium against `scribble studio`. Opens
// the page, uploads camera.png, renders TSP at 2000 points, checks the preview's path and the
// tone report, downloads the SVG, cancels a long job, checks an oversized upload shows the
// server's error, and compares styles. Screenshots go to the folder in argv[3] (CTest:
// build/<preset>/studio-artifacts/). Skips (77) without chromium or playwright-core.
// Usage: node browser.test.js SCRIBBLE_BINARY [ARTIFACTS_DIR]
'use strict';

const childProcess = require('child_process');
const fs = require('fs');
const path = require('path');
const {skip, have, binary, tempDir, check, finish} = require('../clients/lib.js');

const bin = binary();
const chromiumPath = ['chromium', 'chromium-browser'].find(have);
if (!chromiumPath) skip('chromium is not installed (scripts/install-deps.sh --dev)');
let playwright;
try {
  playwright = require('playwright-core');
} catch (e) {
  skip('playwright-core is not installed (npm ci in tests/studio, scripts/install-deps.sh --dev)');
}
const artifacts = process.argv[3] || tempDir();
fs.mkdirSync(artifacts, {recursive: true});
const camera = path.join(__dirname, '..', '..', 'data', 'camera.png');
const kUploadLimit = 2 << 20;  // --max-upload 2M: the oversized upload stays small

// Starts the studio on a free port; resolves to {url, child}.
function startStudio() {
  const child = childProcess.spawn(
      bin, ['studio', '--port', '0', '--max-upload', '2M', '--workers', '2'],
      {stdio: ['ignore', 'pipe', 'inherit']});
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/(http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve({url: m[1], child});
    });
    child.on('exit', (code) => reject(new Error(`scribble studio exited with ${code}`)));
    setTimeout(() => reject(new Error('scribble studio did not print its address')), 60000);
  });
}

async function shot(page, name) {
  const file = path.join(artifacts, `${name}.png`);
  await page.screenshot({path: file, fullPage: true});
  console.log(`screenshot: ${file}`);
}

async function main() {
  const {url, child} = await startStudio();
  const executablePath = childProcess.execSync(`command -v ${chromiumPath}`).toString().trim();
  const browser = await playwright.chromium.launch({
    executablePath, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
  });
  try {
    const context = await browser.newContext({acceptDownloads: true,
                                              viewport: {width: 1400, height: 1000}});
    const page = await context.newPage();
    const consoleErrors = [];
    // The oversized upload's 413 is logged by the browser as a failed resource: expected.
    page.on('console', (m) => {
      if (m.type() === 'error' && !/status of 413/.test(m.text())) consoleErrors.push(m.text());
    });
    page.on('pageerror', (e) => consoleErrors.push(e.message));
    page.setDefaultTimeout(180000);

    // The page, a photo, TSP at 2000 points.
    await page.goto(url);
    await page.waitForSelector('#style option[value=tsp]', {state: 'attached'});
    check(await page.title() === 'scribble studio', 'the page has its title');
    await page.setInputFiles('#file', camera);
    check((await page.textContent('#photo-name')).includes('camera.png'), 'the photo is chosen');
    await page.selectOption('#style', 'tsp');
    await page.fill('#points', '2000');
    await page.click('#render');
    await page.waitForSelector('#result:not([hidden])');
    const pathLength = await page.$eval('#drawing svg path', (p) => p.getAttribute('d').length);
    check(pathLength > 10000, `the preview shows the tour's path (${pathLength} characters of d)`);
    const gamma = Number(await page.textContent('#tone .gamma'));
    const mae = Number(await page.textContent('#tone .mae'));
    check(gamma > 0.7 && gamma < 1.4, `the tone report shows gamma near 1 (${gamma})`);
    check(mae > 0 && mae < 0.1, `the tone report shows a small MAE (${mae})`);
    const curvePoints = await page.$eval('#curve polyline.tone-curve', (p) => p.getAttribute('points'));
    check(curvePoints.split(' ').length >= 5, 'the tone curve is drawn');
    const command = await page.textContent('#command');
    check(command === 'scribble render camera.png -o drawing.svg --calibrate 2 --points 2000 --style tsp',
          `the command line is shown (${command})`);
    const lifts = await page.textContent('#plot');
    check(/penlifts1\(/.test(lifts.replace(/\s+/g, '')), `the plot statistics show one pen lift (${lifts})`);
    const blur = await page.$eval('#blur', (img) => img.complete && img.naturalWidth);
    check(blur > 1000, `the blurred comparison is shown (${blur} px wide)`);
    await shot(page, 'render-tsp-2000');
    await page.click('#modes button[data-mode=split]');
    await page.fill('#split', '40');
    await page.dispatchEvent('#split', 'input');
    await shot(page, 'render-split');
    await page.click('#modes button[data-mode=over]');
    await shot(page, 'render-over-photo');
    await page.click('#modes button[data-mode=drawing]');

    // Download the SVG.
    const [download] = await Promise.all([page.waitForEvent('download'),
                                          page.click('#download-svg')]);
    const saved = path.join(artifacts, 'download.svg');
    await download.saveAs(saved);
    const svg = fs.readFileSync(saved, 'utf8');
    check(svg.includes('<svg') && svg.includes('<path'), 'the downloaded SVG is a drawing');
    check(download.suggestedFilename() === 'scribble-tsp.svg',
          `the download is named (${download.suggestedFilename()})`);

    // A long job, cancelled while it runs.
    await page.fill('#points', '300000');
    await page.click('#render');
    await page.waitForFunction(() => /%/.test(document.querySelector('#stage').textContent) &&
                                      !document.querySelector('#status').hidden);
    await page.waitForTimeout(1500);
    await shot(page, 'long-job-running');
    const cancelAt = Date.now();
    await page.click('#cancel');
    await page.waitForFunction(() => document.querySelector('#error').textContent === 'cancelled');
    const cancelSeconds = (Date.now() - cancelAt) / 1000;
    check(cancelSeconds < 3, `the long job is cancelled (${cancelSeconds} s)`);
    check(await page.isHidden('#status'), 'the progress bar goes away');

    // An upload over the limit: the server's message is shown.
    await page.setInputFiles('#file', {name: 'huge.png', mimeType: 'image/png',
                                       buffer: Buffer.alloc(kUploadLimit + (1 << 20), 7)});
    await page.fill('#points', '2000');
    await page.click('#render');
    await page.waitForFunction(() => /upload/.test(document.querySelector('#error').textContent));
    const tooBig = await page.textContent('#error');
    check(/larger than the studio's limit of 2 MiB/.test(tooBig), `oversized upload: "${tooBig}"`);
    await shot(page, 'oversized-upload');

    // Compare styles at small n, on the sample.
    await page.click('#use-sample');
    await page.fill('#compare-points', '800');
    await page.fill('#calibrate', '1');
    await page.click('#compare-go');
    await page.waitForFunction(() => {
      const cells = document.querySelectorAll('#compare-grid .cell');
      return cells.length > 0 && [...cells].every((c) => c.querySelector('.thumb svg') ||
                                                         c.classList.contains('failed'));
    });
    const cells = await page.$$eval('#compare-grid .cell', (cs) => cs.map((c) => ({
      ok: !!c.querySelector('.thumb svg'), text: c.textContent})));
    check(cells.length >= 4 && cells.every((c) => c.ok),
          `compare renders ${cells.length} styles side by side`);
    await shot(page, 'compare');
    check(consoleErrors.length === 0, `no errors in the page's console: ${consoleErrors.join('; ')}`);
  } finally {
    await browser.close();
    child.kill('SIGINT');
  }
}

main().then(finish, (e) => {
  check(false, e.stack || String(e));
  finish();
});
