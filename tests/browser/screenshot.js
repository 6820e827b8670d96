// A PNG of a page (or of one element of it) in Debian's Chromium, for the README's pictures
// and for looking at output by hand.
// Usage: node screenshot.js FILE_OR_URL OUT.png [CSS_SELECTOR] [WIDTHxHEIGHT]
'use strict';
const path = require('path');
const fs = require('fs');
const { openPage } = require('./browser');

(async () => {
  const [target, out, selector, size = '1000x900'] = process.argv.slice(2);
  const url = /^[a-z]+:/.test(target) ? target : 'file://' + path.resolve(target);
  const [width, height] = size.split('x').map(Number);
  const { browser, page, problems } = await openPage(url, { width, height });
  const shot = selector ? page.locator(selector).first() : page;
  fs.writeFileSync(out, await shot.screenshot(selector ? {} : { fullPage: true }));
  await browser.close();
  if (problems.length) { console.error(problems.join('\n')); process.exit(1); }
})().catch((e) => { console.error(e); process.exit(1); });
