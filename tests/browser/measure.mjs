// Time to interactive of a viewer page in headless chromium (README, "Viewer"):
//   node measure.mjs PAGE.html [SCREENSHOT.png [KEYS [CURVE]]]
// prints the seconds from navigation to the first frame drawn (window.sharplines.ready) and
// goto's return, and the page's size; then presses KEYS (e.g. "k": lines by angle), selects
// CURVE (its facts in the panel) and takes the screenshot (docs/images/hinge_view.png). Run from tests/browser's node_modules.
import { statSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const [pagePath, shot, keys, curve] = process.argv.slice(2);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  defaultViewport: { width: 1280, height: 800 },
});
const page = await browser.newPage();
const errors = [];
page.on('pageerror', (e) => errors.push(e.message));
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
const t0 = Date.now();
await page.goto(pathToFileURL(path.resolve(pagePath)).href, { timeout: 0 });
await page.waitForFunction(() => window.sharplines && window.sharplines.ready, { timeout: 0, polling: 20 });
const wall = (Date.now() - t0) / 1000;
const ready = await page.evaluate(() => window.sharplines.secondsSinceNavigation);
const timings = await page.evaluate(() => window.sharplines.timings);
if (shot) {
  for (const k of keys || '') await page.keyboard.press(k);
  if (curve !== undefined) await page.evaluate((c) => window.sharplines.select(c), Number(curve));
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  await page.screenshot({ path: shot });
}
console.log(`${path.basename(pagePath)}: ${(statSync(pagePath).size / 1e6).toFixed(1)} MB, first frame ${ready.toFixed(2)} s after navigation ` +
            `(${wall.toFixed(2)} s from goto; ${JSON.stringify(timings)}), ${errors.length} errors${errors.length ? ': ' + errors.join('; ') : ''}`);
await browser.close();
