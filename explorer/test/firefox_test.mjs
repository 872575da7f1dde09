// The explorer in Firefox (ctest label `browser`): Debian's firefox-esr, driven by puppeteer-core
// over WebDriver BiDi, opens one page from file:// and the test checks that it starts with no
// console error, that its state has the report's sheet count and that the 3D canvas is drawn.
// Kept to one page: the Chromium test (browser_test.mjs) checks the views in depth. Headless
// Firefox on Linux creates no WebGL context without a GPU, so the browser runs headed on the
// X display of xvfb-run (tests/CMakeLists.txt).
//   xvfb-run -a node test/firefox_test.mjs HEXPROOF MESH WORK_DIR
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

const [hexproof, mesh, work] = process.argv.slice(2, 5);
if (!process.env.DISPLAY) {
  console.error('firefox_test.mjs: no X display (run it under xvfb-run -a)');
  process.exit(2);
}
if (!hexproof || !mesh || !work) {
  console.error('usage: firefox_test.mjs HEXPROOF MESH WORK_DIR');
  process.exit(2);
}
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const html = join(work, 'page.html');
const json = join(work, 'report.json');
for (const args of [['explore', mesh, '-o', html], ['analyze', mesh, '--json', json]]) {
  const r = spawnSync(hexproof, args, { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`hexproof ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
}
const report = JSON.parse(readFileSync(json, 'utf8'));

let failures = 0;
function check(ok, what) {
  if (!ok) failures += 1;
  console[ok ? 'log' : 'error'](`${ok ? 'ok' : 'FAIL'}: ${what}`);
}

const browser = await puppeteer.launch({
  browser: 'firefox',
  executablePath: process.env.HEXPROOF_FIREFOX || '/usr/bin/firefox-esr',
  headless: false,
  userDataDir: join(work, 'profile'),
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 800 });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(pathToFileURL(html).href);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  const s = await page.evaluate(() => window.hexproofExplorer.state());
  check(s.analysed && s.sheets === report.sheets.count, `firefox: state has the report's ${report.sheets.count} sheets`);
  check(await page.$$eval('.sheet-item', (es) => es.length) === report.sheets.count, 'firefox: sheet list drawn');
  // Distinct colours of the canvas, read back through a 2D canvas (the WebGL buffer is kept).
  const colours = await page.evaluate(() => {
    const c = document.querySelector('#view3d canvas');
    const t = document.createElement('canvas');
    t.width = c.width;
    t.height = c.height;
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, t.width, t.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return seen.size;
  });
  check(colours >= 50, `firefox: 3D canvas not blank (${colours} colours)`);
  check(errors.length === 0, `firefox: no console error ${errors.join(' | ')}`);
} finally {
  await browser.close();
}
console.log(failures ? `${failures} check(s) failed` : 'all firefox checks passed');
process.exit(failures ? 1 : 0);
