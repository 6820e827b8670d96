// Launches Debian's Chromium through playwright-core, headless, offline-minded, with a fresh
// profile (Playwright makes one per launch), and records what a page must never do: print a
// console error, throw, or ask for anything but its own file.
'use strict';
const { chromium } = require('playwright-core');
const { decodePng } = require('./png');

const CHROMIUM = process.env.ARMLINT_CHROMIUM || '/usr/bin/chromium';
const FLAGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

async function openPage(url, viewport = { width: 1000, height: 900 }) {
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: FLAGS });
  const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push('console error: ' + m.text()); });
  page.on('pageerror', (e) => problems.push('page error: ' + e.message));
  const own = url.split('#')[0];
  page.on('request', (r) => {
    if (r.url() !== own && !r.url().startsWith('data:')) problems.push('request: ' + r.url());
  });
  page.on('requestfailed', (r) => { if (!r.url().startsWith('data:')) problems.push('failed: ' + r.url()); });
  await page.goto(url, { waitUntil: 'load' });
  return { browser, page, problems };
}

async function shot(locator) {
  return decodePng(await locator.screenshot());
}

// How many pixels of `image` differ from its most common colour (the background).
function nonBackground(image) {
  const counts = new Map();
  for (let p = 0; p < image.width * image.height; p++) {
    const key = image.rgba.readUInt32BE(p * 4);
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const background = Math.max(...counts.values());
  return { fraction: 1 - background / (image.width * image.height), colours: counts.size };
}

// The share of pixels inside `box` (in the image's pixels) that differ between two images.
function differenceIn(a, b, box) {
  let differ = 0, total = 0;
  const x0 = Math.max(0, Math.floor(box.x)), y0 = Math.max(0, Math.floor(box.y));
  const x1 = Math.min(a.width, Math.ceil(box.x + box.width));
  const y1 = Math.min(a.height, Math.ceil(box.y + box.height));
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * a.width + x) * 4;
      const d = Math.abs(a.rgba[i] - b.rgba[i]) + Math.abs(a.rgba[i + 1] - b.rgba[i + 1]) +
        Math.abs(a.rgba[i + 2] - b.rgba[i + 2]);
      if (d > 24) differ++;
      total++;
    }
  }
  return total === 0 ? 0 : differ / total;
}

let failures = 0;
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures++;
}
function finish() {
  console.log(failures === 0 ? 'all checks passed' : failures + ' checks failed');
  process.exit(failures === 0 ? 0 : 1);
}

module.exports = { openPage, shot, nonBackground, differenceIn, check, finish };
