// Browser test of the viewer page (`sharplines detect --html`, `sharplines view`), in Debian's
// chromium, headless, driven by puppeteer-core, with the network off:
//   node test_view.mjs PAGE.html GT.obj OUT_DIR
// PAGE is the generated cube's page (with --stages data), GT its exact edges (generate --gt).
// Checks: no console error, page error or network request; with the points hidden, red
// (sharp line) pixels lie along the projection of each of the cube's 12 edges and hardly
// anywhere else; toggling a stage (key 1) changes the picture and toggling it back restores
// it; clicking a line shows its facts. Screenshots go to OUT_DIR. Exit 0 pass, 1 fail, 77
// skip (no chromium, no puppeteer-core: run by tests/browser/run.sh, which says why).
import { readFileSync, writeFileSync, existsSync, mkdirSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import path from 'node:path';

const SKIP = 77;
const [pagePath, gtPath, outDir] = process.argv.slice(2);
if (!pagePath || !gtPath || !outDir) {
  console.error('usage: node test_view.mjs PAGE.html GT.obj OUT_DIR');
  process.exit(2);
}
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromium)) {
  console.log(`SKIP: no chromium at ${chromium} (apt-get install chromium; CHROMIUM=path)`);
  process.exit(SKIP);
}
let puppeteer;
try {
  puppeteer = (await import('puppeteer-core')).default;
} catch (e) {
  console.log(`SKIP: puppeteer-core is not installed (npm ci in tests/browser): ${e.message.split('\n')[0]}`);
  process.exit(SKIP);
}
mkdirSync(outDir, { recursive: true });

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
}

// The ground truth's polylines: OBJ `v` and `l`.
function readObjLines(file) {
  const v = [], lines = [];
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    const w = line.trim().split(/\s+/);
    if (w[0] === 'v') v.push(w.slice(1, 4).map(Number));
    else if (w[0] === 'l') lines.push(w.slice(1).map((i) => v[Number(i) > 0 ? Number(i) - 1 : v.length + Number(i)]));
  }
  return lines;
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  // As root chromium needs --no-sandbox; no GPU here: WebGL through SwiftShader.
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1200,800'],
  defaultViewport: { width: 1200, height: 800 },
});
const problems = [];
try {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  // The page must need nothing but itself: any request other than the file and its data: URLs fails the test.
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const url = r.url();
    if (url.startsWith('data:') || url === pathToFileURL(path.resolve(pagePath)).href) r.continue();
    else { problems.push(`network request: ${url.slice(0, 80)}`); r.abort(); }
  });
  await page.setOfflineMode(true);
  await page.goto(pathToFileURL(path.resolve(pagePath)).href, { timeout: 0 });
  await page.waitForFunction(() => window.sharplines && window.sharplines.ready, { timeout: 0, polling: 50 });
  const ready = await page.evaluate(() => window.sharplines.secondsSinceNavigation);
  console.log(`interactive ${ready.toFixed(2)} s after navigation`);

  const settle = () => page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const rect = await page.evaluate(() => window.sharplines.canvasRect());
  // The canvas's pixels as the screenshot has them (decoded by the page itself), as RGBA.
  async function shoot(name) {
    await settle();
    const png = await page.screenshot({ clip: { x: rect[0], y: rect[1], width: rect[2], height: rect[3] }, encoding: 'base64' });
    writeFileSync(path.join(outDir, `${name}.png`), Buffer.from(png, 'base64'));
    const pixels = await page.evaluate(async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return { w: img.width, h: img.height, data: Array.from(g.getImageData(0, 0, img.width, img.height).data) };
    }, png);
    return pixels;
  }
  const isRed = (p, i) => p.data[i] > 150 && p.data[i + 1] < 90 && p.data[i + 2] < 90;

  // 1. The lines alone (points hidden, key p): red pixels along every edge, and only there.
  await page.evaluate(() => window.sharplines.setView(30, 25));
  await page.keyboard.press('p');
  const alone = await shoot('lines_only');
  const scale = alone.w / rect[2];
  const edges = readObjLines(gtPath);
  check(edges.length === 12, `the ground truth has the cube's 12 edges (${edges.length})`);
  const projected = await page.evaluate((edges) => edges.map((e) => e.map((p) => window.sharplines.project(...p))), edges);
  const red = [];
  for (let y = 0; y < alone.h; ++y)
    for (let x = 0; x < alone.w; ++x) if (isRed(alone, 4 * (y * alone.w + x))) red.push([x / scale, y / scale]);
  const redGrid = new Set(red.map(([x, y]) => `${Math.round(x)},${Math.round(y)}`));
  const redNear = (x, y, r) => {
    for (let dy = -r; dy <= r; ++dy) for (let dx = -r; dx <= r; ++dx) if (redGrid.has(`${Math.round(x) + dx},${Math.round(y) + dy}`)) return true;
    return false;
  };
  let edgesSeen = 0;
  for (const e of projected) {
    let samples = 0, hits = 0;
    for (let i = 0; i + 1 < e.length; ++i) {
      const [a, b] = [e[i], e[i + 1]];
      const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / 4));
      for (let k = 0; k <= n; ++k, ++samples) if (redNear(a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n, 3)) ++hits;
    }
    if (hits >= 0.9 * samples) ++edgesSeen;
  }
  check(edgesSeen === 12, `red line pixels along the projection of ${edgesSeen} of the 12 edges (90% of samples within 3 px)`);
  const distToEdges = ([x, y]) => {
    let best = Infinity;
    for (const e of projected)
      for (let i = 0; i + 1 < e.length; ++i) {
        const [a, b] = [e[i], e[i + 1]];
        const dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
        const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / l2)) : 0;
        best = Math.min(best, Math.hypot(a[0] + t * dx - x, a[1] + t * dy - y));
      }
    return best;
  };
  const stray = red.filter((p) => distToEdges(p) > 6).length;
  check(red.length > 0 && stray <= 0.02 * red.length, `red pixels away from the edges (over 6 px): ${stray} of ${red.length}`);

  // 2. A stage toggled (key 1: G_all) changes the picture; toggled back, the picture returns.
  await page.keyboard.press('p');
  const before = await shoot('points_and_lines');
  await page.keyboard.press('1');
  const withStage = await shoot('stage_G_all');
  await page.keyboard.press('1');
  const after = await shoot('stage_off');
  const differ = (a, b) => { let n = 0; for (let i = 0; i < a.data.length; i += 4) if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) ++n; return n; };
  const changed = differ(before, withStage), restored = differ(before, after);
  check(changed > 500, `key 1 (G_all) changes ${changed} pixels`);
  check(restored < changed / 20, `key 1 again restores the picture (${restored} pixels differ)`);

  // 3. A click on a line (the middle of an edge's projection) shows that curve's facts.
  const e0 = projected[0], mid = e0[Math.floor(e0.length / 2)];
  await page.mouse.click(rect[0] + mid[0], rect[1] + mid[1]);
  await settle();
  const facts = await page.evaluate(() => ({
    hidden: document.getElementById('facts-section').hidden,
    text: document.getElementById('facts').innerText,
  }));
  check(!facts.hidden && /length/.test(facts.text) && /cluster \d+/.test(facts.text),
        `a click on a line shows its facts: ${facts.text.replace(/\s+/g, ' ').slice(0, 160)}`);
  await shoot('selected');
} finally {
  await browser.close();
}
check(problems.length === 0, `no console error, page error or network request${problems.length ? ': ' + problems.join('; ') : ''}`);
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
