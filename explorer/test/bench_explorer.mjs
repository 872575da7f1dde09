// Size and speed of the explorer page (a benchmark, not a test; figures in docs/performance.md):
// for each mesh, the page's bytes per hex, the time `explore` spends writing it against the time
// of the analysis stages (and the constraints stage's own time, beside which part of the page is
// made), the whole `explore` command against the whole `analyze` command (all medians of
// HEXPROOF_BENCH_RUNS runs, 5 by default), the time to the first frame in headless Chromium and
// the time until the whole page (matrix and panels too) is ready.
//   node test/bench_explorer.mjs HEXPROOF WORK_DIR MESH...
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, statSync } from 'node:fs';
import os from 'node:os';
import { basename, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [hexproof, work, ...meshes] = process.argv.slice(2);
mkdirSync(work, { recursive: true });
const context = await chromium.launchPersistentContext(mkdtempSync(join(work, 'chromium-')), {
  executablePath: process.env.HEXPROOF_CHROMIUM || '/usr/bin/chromium', headless: true,
  viewport: { width: 1400, height: 820 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
for (const mesh of meshes) {
  const html = join(work, `${basename(mesh)}.html`);
  const runs = Number(process.env.HEXPROOF_BENCH_RUNS || 5);
  const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  // The stage times of `runs` runs (this VM's runs differ by up to 2x on large meshes, as
  // memory comes from the host cheaply or not): the median write and analysis sums and the
  // median of the runs' shares.
  const writes = [], analyses = [], constraintTimes = [];
  let r = null;
  for (let k = 0; k < runs; ++k) {
    r = spawnSync(hexproof, ['explore', mesh, '-o', html, '--progress'], { encoding: 'utf8', maxBuffer: 1 << 26 });
    let a = 0, w = 0;
    for (const m of r.stderr.matchAll(/^hexproof: (.*) ([0-9.]+) s$/gm)) {
      if (m[1].startsWith('write')) w += Number(m[2]);
      else if (!['read', 'topology', 'validate'].some((s) => m[1].startsWith(s))) a += Number(m[2]);
    }
    writes.push(w), analyses.push(a);
    constraintTimes.push(Number(/^hexproof: constraints ([0-9.]+) s$/m.exec(r.stderr)?.[1] ?? NaN));
  }
  // The share run by run (a run's write against the same run's analysis), then its median.
  const shares = writes.map((w, k) => w / analyses[k]);
  const write = median(writes), analysis = median(analyses), writeShare = median(shares);
  // The page's cost as a user meets it: `explore` against `analyze` of the same mesh, each the
  // whole command's wall time (median of `runs`), everything included (the work beside the
  // constraints stage, what the analysis keeps for the page, the file).
  const wall = (args) => {
    const times = [];
    for (let k = 0; k < runs; ++k) {
      const t = process.hrtime.bigint();
      spawnSync(hexproof, args, { stdio: 'ignore' });
      times.push(Number(process.hrtime.bigint() - t) / 1e9);
    }
    return median(times);
  };
  const analyzeCommand = wall(['analyze', mesh]);
  const exploreCommand = wall(['explore', mesh, '-o', html]);
  const constraints = median(constraintTimes);
  const v = spawnSync(hexproof, ['validate', mesh], { encoding: 'utf8', maxBuffer: 1 << 26 });
  const hexes = Number(/mesh: (\d+) hexes/.exec(v.stdout)?.[1] ?? NaN);
  const bytes = statSync(html).size;
  const page = await context.newPage();
  const t0 = Date.now();
  await page.goto(pathToFileURL(html).href);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 300000 });
  const ready = (Date.now() - t0) / 1000;
  const script = await page.evaluate(() => window.hexproofExplorer.timings());
  // The page's own clock: the 3D view's first frame is on screen when the frame after it
  // starts (timings().firstFrame, from navigation start), before the panels are built.
  const firstFrame = script.firstFrame / 1000;
  await page.close();
  console.log(JSON.stringify({ mesh: basename(mesh), bytes, bytesPerHex: hexes ? bytes / hexes : null,
    analysisSeconds: analysis, writeSeconds: write, writeShare, writeShares: shares, constraintsSeconds: constraints,
    analyzeCommandSeconds: analyzeCommand, exploreCommandSeconds: exploreCommand,
    commandShare: (exploreCommand - analyzeCommand) / analyzeCommand,
    firstFrameSeconds: firstFrame, readySeconds: ready, scriptMs: script, load: os.loadavg()[0] }));
}
await context.close();
