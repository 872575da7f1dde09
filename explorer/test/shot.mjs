// A picture of a page with one sheet selected and the chords shown, for comparing two pages'
// drawings (a benchmark aid, not a test):
//   node test/shot.mjs PAGE.html OUT.png [SHEET]
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [page_, out, sheet = '3'] = process.argv.slice(2);
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'shot-')), {
  executablePath: process.env.HEXPROOF_CHROMIUM || '/usr/bin/chromium', headless: true,
  viewport: { width: 1400, height: 820 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
try {
  const page = await context.newPage();
  await page.goto(pathToFileURL(page_).href);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 120000 });
  await page.evaluate((s) => window.hexproofExplorer.select({ sheet: s }), Number(sheet));
  const chords = page.locator('input[data-layer="chords"]');
  if (!(await chords.isChecked())) await chords.check();
  await page.waitForTimeout(3000);
  await page.locator('canvas').first().screenshot({ path: out });
  const s = await page.evaluate(() => window.hexproofExplorer.state());
  console.log(`drawn sheets ${s.drawnSheets}, selected ${JSON.stringify(s.selected)}`);
} finally {
  await context.close();
}
