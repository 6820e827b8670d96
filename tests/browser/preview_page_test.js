// `armlint preview` in a real browser: the HTML player and the SVG frame.
// Usage: node preview_page_test.js ARMLINT SOURCE_DIR OUT_DIR
'use strict';
const { execFileSync } = require('child_process');
const path = require('path');
const fs = require('fs');
const { openPage, shot, nonBackground, differenceIn, check, finish } = require('./browser');

const [armlint, sourceDir, outDir] = process.argv.slice(2);
const press = path.join(sourceDir, 'samples/pack/assets/armlint_demo/armatures/block/press.json');

// Where an element is drawn on the stage: the union of its faces' outlines (its group's own box
// would also hold the whole texture images that the faces clip).
async function elementBox(page, index) {
  return page.evaluate((i) => {
    const stage = document.getElementById('stage').getBoundingClientRect();
    const rects = [...document.querySelectorAll(`#stage [data-element="${i}"] path.face, ` +
      `#stage [data-element="${i}"] path.shade`)].map((p) => p.getBoundingClientRect());
    const x0 = Math.min(...rects.map((r) => r.left)), y0 = Math.min(...rects.map((r) => r.top));
    const x1 = Math.max(...rects.map((r) => r.right)), y1 = Math.max(...rects.map((r) => r.bottom));
    return { x: x0 - stage.left, y: y0 - stage.top, width: x1 - x0, height: y1 - y0 };
  }, index);
}

async function frameInfo(page) {
  const svg = page.locator('#stage svg');
  return { t: await svg.getAttribute('data-t'), clip: await svg.getAttribute('data-clip') };
}

async function checkPlayer() {
  const file = path.join(outDir, 'press.html');
  execFileSync(armlint, ['preview', press, '--frames', '20', '-o', file], { stdio: 'pipe' });
  const { browser, page, problems } = await openPage('file://' + file);
  const stage = page.locator('#stage');
  let info = await frameInfo(page);
  check(info.clip === 'open' && info.t === '0', 'the page opens on clip open at t = 0');
  const rest = await shot(stage);
  const { fraction, colours } = nonBackground(rest);
  check(fraction > 0.15 && colours > 50, `the rest pose is drawn (${(fraction * 100).toFixed(1)}% ` +
    `of the stage, ${colours} colours)`);

  // Frame 15 of 20 is t = 0.75, where the lid has turned by 70 degrees.
  await page.locator('#time').fill('15');
  info = await frameInfo(page);
  check(info.t === '0.75', `the slider moves to t = 0.75 (data-t ${info.t})`);
  const turned = await shot(stage);
  const changed = differenceIn(rest, turned, await elementBox(page, 1));
  check(changed > 0.3, `where the turned lid is drawn, ${(changed * 100).toFixed(1)}% of the ` +
    'pixels differ from the rest pose');
  // The piston alone (open does not move it) is drawn the same in both frames.
  const only = await page.addStyleTag({ content: '#stage [data-element]:not([data-element="2"])' +
    '{display:none}' });
  const pistonTurned = await shot(stage);
  await page.locator('#time').fill('0');
  const pistonRest = await shot(stage);
  const whole = { x: 0, y: 0, width: rest.width, height: rest.height };
  const still = differenceIn(pistonRest, pistonTurned, whole);
  check(still === 0 && nonBackground(pistonRest).fraction > 0.005,
    `the piston, which open does not move, is drawn the same (${(still * 100).toFixed(2)}% differ)`);
  await only.evaluate((style) => style.remove());
  await page.locator('#time').fill('15');

  // open's event creak (t = 0.5) sits under the slider's thumb at frame 10 of 20; the thumb's
  // centre runs from half a thumb in to half a thumb before the end (16px thumb).
  const slider = await page.locator('#time').boundingBox();
  const creak = await page.locator('[data-event="creak"][data-time="0.5"]').boundingBox();
  const thumb = slider.x + 8 + (10 / 19) * (slider.width - 16);
  check(Math.abs(creak.x + 1 - thumb) < 4, `the creak marker (x ${creak.x.toFixed(0)}) is under ` +
    `the slider at t = 0.5 (x ${thumb.toFixed(0)})`);

  await page.click('#play');
  await page.waitForTimeout(700);
  const playing = await frameInfo(page);
  check(playing.t !== '0.75', `play advances the frame (t ${playing.t})`);
  check((await page.textContent('#play')) === 'Pause', 'the button then reads Pause');
  await page.click('#play');
  const paused = await frameInfo(page);
  await page.waitForTimeout(400);
  check((await frameInfo(page)).t === paused.t, 'pause holds the frame');

  await page.selectOption('#clip', { label: 'work (loops)' });
  info = await frameInfo(page);
  check(info.clip === 'work' && info.t === '0', 'the clip selector shows work from t = 0');
  const marker = page.locator('.timeline[data-clip="1"] [data-event="piston_out"][data-time="0.25"]');
  check(await marker.isVisible(), 'work\'s event piston_out is on the visible timeline');
  check(!(await page.locator('[data-event="creak"]').isVisible()), 'open\'s event is hidden');
  check(problems.length === 0, 'no console errors or network requests' +
    (problems.length ? ': ' + problems.join('; ') : ''));
  await browser.close();
}

async function checkSvgFrame() {
  const file = path.join(outDir, 'press-work.svg');
  fs.writeFileSync(file, execFileSync(armlint, ['preview', press, '--clip', 'work', '--at', '0.25'],
    { stdio: ['ignore', 'pipe', 'pipe'] }));
  const { browser, page, problems } = await openPage('file://' + file, { width: 700, height: 700 });
  const image = await shot(page.locator('svg').first());
  const { fraction } = nonBackground(image);
  check(fraction > 0.15, `the SVG frame shows the model (${(fraction * 100).toFixed(1)}%)`);
  const images = await page.evaluate(() => [...document.querySelectorAll('image')]
    .map((i) => i.getBBox().width > 0).filter(Boolean).length);
  check(images === 4, `its four embedded textures load (${images})`);
  check(problems.length === 0, 'the SVG loads without errors or requests' +
    (problems.length ? ': ' + problems.join('; ') : ''));
  await browser.close();
}

(async () => {
  await checkPlayer();
  await checkSvgFrame();
  finish();
})().catch((e) => { console.error(e); process.exit(1); });
