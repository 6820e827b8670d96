// `armlint plot` in a real browser: the HTML page and the SVG.
// Usage: node plot_page_test.js ARMLINT SOURCE_DIR OUT_DIR
'use strict';
const { execFileSync } = require('child_process');
const path = require('path');
const { openPage, shot, nonBackground, check, finish } = require('./browser');

const [armlint, sourceDir, outDir] = process.argv.slice(2);
const press = path.join(sourceDir, 'samples/pack/assets/armlint_demo/armatures/block/press.json');

async function checkFile(file, what) {
  const { browser, page, problems } = await openPage('file://' + file, { width: 900, height: 900 });
  const image = await shot(page.locator('svg').first());
  const { fraction, colours } = nonBackground(image);
  check(fraction > 0.05 && colours > 20, `${what}: the charts are drawn (${(fraction * 100).toFixed(1)}%)`);
  // open animates 4 variables of lid, work 5 of piston and gauge.
  const curves = await page.evaluate(() => [...document.querySelectorAll('path[data-joint][data-variable]')]
    .map((p) => p.getBBox().width));
  check(curves.length === 9, `${what}: 9 curves (${curves.length})`);
  check(curves.every((w) => w > 500), `${what}: every curve spans the time axis`);
  const events = await page.evaluate(() => [...document.querySelectorAll('g[data-event]')]
    .map((g) => g.dataset.event + '@' + g.dataset.time));
  check(events.join(',') === 'creak@0.5,piston_out@0.25,piston_in@0.75', `${what}: the events ${events}`);
  check(problems.length === 0, `${what}: no console errors or network requests` +
    (problems.length ? ': ' + problems.join('; ') : ''));
  await browser.close();
}

(async () => {
  const html = path.join(outDir, 'press-plot.html');
  const svg = path.join(outDir, 'press-plot.svg');
  execFileSync(armlint, ['plot', press, '-o', html], { stdio: 'pipe' });
  execFileSync(armlint, ['plot', press, '-o', svg], { stdio: 'pipe' });
  await checkFile(html, 'HTML');
  await checkFile(svg, 'SVG');
  finish();
})().catch((e) => { console.error(e); process.exit(1); });
