// Browser test of the explorer (ctest label `browser`): hexproof writes the page for Rocket.mesh,
// a swept mesh with a self-intersecting sheet, an invalid mesh and a generated octree (a payload
// in pieces); Debian's headless Chromium
// opens each from file:// and the checks compare what the page shows with `analyze --json`.
// The tour's stops are checked too (tour_checks.mjs).
//   node test/browser_test.mjs HEXPROOF CORPUS_DIR WORK_DIR [--screenshot FILE.png] [--tour-screenshots DIR]
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { testTour } from './tour_checks.mjs';

const [hexproof, corpus, work] = process.argv.slice(2, 5);
const shotAt = process.argv.indexOf('--screenshot');
const screenshot = shotAt > 0 ? process.argv[shotAt + 1] : null;
const tourShotsAt = process.argv.indexOf('--tour-screenshots');
const tourShots = tourShotsAt > 0 ? process.argv[tourShotsAt + 1] : null;
if (!hexproof || !corpus || !work) {
  console.error('usage: browser_test.mjs HEXPROOF CORPUS_DIR WORK_DIR [--screenshot FILE.png]');
  process.exit(2);
}
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });

let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures += 1;
    console.error(`FAIL: ${what}`);
  } else console.log(`ok: ${what}`);
}
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

function run(args, okCodes = [0]) {
  const r = spawnSync(hexproof, args, { encoding: 'utf8' });
  if (!okCodes.includes(r.status)) throw new Error(`hexproof ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
  return r;
}

// A 2 x 1 x 1 grid whose second hex lists its bottom and top faces swapped: inverted.
function invalidMesh() {
  const grid = join(work, 'grid.mesh');
  run(['generate', 'grid', '2', '1', '1', '-o', grid]);
  const lines = readFileSync(grid, 'utf8').split('\n');
  const at = lines.findIndex((l) => l.trim() === 'Hexahedra');
  const f = lines[at + 3].trim().split(/\s+/);
  lines[at + 3] = [...f.slice(4, 8), ...f.slice(0, 4), f[8]].join(' ');
  const out = join(work, 'inverted.mesh');
  writeFileSync(out, lines.join('\n'));
  return out;
}

function prepare(name, mesh) {
  const json = join(work, `${name}.json`);
  const html = join(work, `${name}.explorer.html`);
  run(['analyze', mesh, '--json', json], [0, 1]);
  const printed = run(['explore', mesh, '-o', html], [0, 1]).stdout.trim();
  check(printed === html, `${name}: explore prints the page path`);
  return { report: JSON.parse(readFileSync(json, 'utf8')), html };
}

// Pixels of the 3D canvas: how many distinct colours, and a hash to tell two frames apart.
const canvasStats = () => {
  const c = document.querySelector('#view3d canvas');
  const t = document.createElement('canvas');
  t.width = c.width;
  t.height = c.height;
  const g = t.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, t.width, t.height).data;
  const colours = new Set();
  let hash = 0;
  for (let i = 0; i < d.length; i += 4) {
    const v = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
    colours.add(v);
    hash = (hash * 31 + v) | 0;
  }
  return { colours: colours.size, hash };
};

async function openPage(context, html) {
  const page = await context.newPage();
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const url = pathToFileURL(html).href;
  page.on('request', (r) => { if (r.url() !== url) requests.push(r.url()); });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  return { page, errors, requests };
}

const state = (page) => page.evaluate(() => window.hexproofExplorer.state());

async function testAnalysed(context, name, { report, html }, extra = async () => {}) {
  const { page, errors, requests } = await openPage(context, html);
  const n = report.sheets.count;
  let s = await state(page);
  check(s.analysed && s.sheets === n, `${name}: state has the report's ${n} sheets`);
  const t = await page.evaluate(() => ({ ...window.hexproofExplorer.timings(), shown: document.body.dataset.firstFrame }));
  check(t.shown === 'true' && t.firstFrame > 0 && t.firstFrame <= t.start + t.ready,
    `${name}: the 3D view's first frame was on screen before the panels were built`);
  check(same(s.mainSheets, report.main_sheets.ids), `${name}: main sheets ${report.main_sheets.ids}`);
  check(await page.locator('.sheet-item').count() === n, `${name}: sheet list has ${n} entries`);
  check(await page.locator('svg.matrix .entry.diagonal').count() === n, `${name}: matrix has ${n} diagonal squares`);
  const diag = await page.$$eval('svg.matrix .entry.diagonal', (es) => es.map((e) => [Number(e.dataset.i), Number(e.dataset.value)]));
  check(diag.every(([i, v]) => v === report.matrix.diagonal[i]), `${name}: diagonal squares carry the report's c_i`);
  const entries = await page.locator('svg.matrix circle.entry').count();
  check(entries === 2 * report.relations.count, `${name}: matrix has 2 x ${report.relations.count} relation disks`);
  check(same(s.visibleSheets, [...Array(n).keys()]) && same(s.drawnSheets, s.visibleSheets), `${name}: all sheets drawn at first`);
  const summary = await page.locator('#summary pre').textContent();
  check(summary.includes(`base-complex sheets: ${n}, main sheets: ${report.main_sheets.count}`), `${name}: summary lines`);

  const before = await page.evaluate(canvasStats);
  check(before.colours >= 50, `${name}: 3D canvas not blank (${before.colours} colours)`);

  // Click a matrix entry: exactly those two sheets, and the panel shows the relation's values.
  const rel = report.relations.list.find((r) => r.kind === 'intersecting') || report.relations.list[0];
  if (rel) {
    await page.locator(`svg.matrix .entry[data-i="${rel.a}"][data-j="${rel.b}"]`).click();
    s = await state(page);
    check(s.selected.kind === 'matrix' && same(s.visibleSheets, [rel.a, rel.b]) && same(s.drawnSheets, [rel.a, rel.b]),
      `${name}: entry (${rel.a}, ${rel.b}) shows exactly sheets ${rel.a} and ${rel.b}`);
    const values = await page.$$eval('#info .num', (es) => es.map((e) => Number(e.dataset.value)));
    const kind = await page.locator('#info .kind').textContent();
    check(kind === rel.kind && values.includes(rel.I) && values.includes(rel.p) && values.includes(rel.m)
      && values.includes(rel.shared_components), `${name}: panel shows kind ${rel.kind}, I ${rel.I}, p ${rel.p}, m ${rel.m}`);
    const after = await page.evaluate(canvasStats);
    check(after.hash !== before.hash, `${name}: canvas changes when sheets are selected`);
  }
  // Click a sheet in the list: that sheet alone, its panel with the report's values.
  const pick = report.main_sheets.ids[0] ?? 0;
  await page.locator(`.sheet-item[data-sheet="${pick}"]`).click();
  s = await state(page);
  check(s.selected.kind === 'sheet' && same(s.drawnSheets, [pick]), `${name}: sheet ${pick} alone after a list click`);
  const sheetValues = await page.$$eval('#info .num', (es) => es.map((e) => Number(e.dataset.value)));
  const sheet = report.sheets.list[pick];
  check(sheetValues.includes(sheet.components.length) && sheetValues.includes(report.matrix.diagonal[pick]),
    `${name}: sheet panel shows its ${sheet.components.length} components and c_i`);
  check(await page.locator('#info').textContent().then((t) => t.includes('main sheetyes')), `${name}: panel says main`);

  // Main-sheet toggle, then the step-through to full coverage.
  await page.locator('#main-only').check();
  s = await state(page);
  check(same(s.drawnSheets, report.main_sheets.ids) && s.matrixMode === 'main', `${name}: main toggle shows the main sheets`);
  check(await page.locator('svg.matrix .entry.diagonal').count() === report.main_sheets.count, `${name}: main matrix`);
  for (let k = 0; k < report.main_sheets.count; ++k) await page.locator('#main-next').click();
  s = await state(page);
  const covered = await page.locator('#main-covered').getAttribute('data-covered');
  check(s.mainStep === report.main_sheets.count && s.coveredComponents === report.base_complex.components
    && Number(covered) === report.base_complex.components,
  `${name}: step-through covers all ${report.base_complex.components} components`);
  await extra(page);
  await page.evaluate(() => window.hexproofExplorer.select({ none: true }));
  check(errors.length === 0, `${name}: no console error ${errors.join(' | ')}`);
  check(requests.length === 0, `${name}: no network request ${requests.join(' ')}`);
  await page.close();
}

// The constraints view on a mesh with features: every list has the report's entries; clicking
// a surface, a curve and a vertex lights exactly it and what captures it, with the report's numbers.
async function testConstraints(page, name, report) {
  const c = report.constraints;
  let s = await state(page);
  check(s.constraints.surfaces === c.surface_list.length && s.constraints.curves === c.curve_list.length
    && s.constraints.vertices === c.vertex_list.length && c.surface_list.length > 0 && c.curve_list.length > 0,
  `${name}: constraints view lists the report's ${c.surfaces} surfaces, ${c.curves} curves, ${c.vertices} vertices`);
  check(await page.locator('.feature-item[data-kind="surface"]').count() === Math.min(c.surface_list.length, 300),
    `${name}: one row per feature surface`);
  const panelValues = () => page.$$eval('#info .num', (es) => es.map((e) => Number(e.dataset.value)));
  // A surface captured by several sheets, if any: its faces in its sheets' colours, the sheets drawn.
  const sk = Math.max(c.surface_list.findIndex((x) => !x.satisfied), 0);
  const surf = c.surface_list[sk];
  await page.locator(`.feature-item[data-kind="surface"][data-index="${sk}"]`).click();
  s = await state(page);
  const f = s.highlighted.feature;
  check(s.selected.kind === 'surface' && f.faces === surf.faces && same(f.faceSheets, surf.sheets)
    && same(f.fineSheets.map((x) => x.sheet), surf.sheets) && same(s.drawnSheets, []),
  `${name}: surface ${sk} lights its ${surf.faces} faces and its capturing sheets ${surf.sheets}`);
  check(f.fineSheets.every((x) => x.quads === c.sheets[x.sheet].slots), `${name}: each capturing sheet drawn with its slots as quads`);
  let values = await panelValues();
  check(values.includes(surf.faces) && values.includes(surf.sheets.length) && values.includes(surf.patches),
    `${name}: surface panel shows faces ${surf.faces}, ${surf.sheets.length} sheets, ${surf.patches} patches`);
  // A curve split over several chords, if any.
  const ck = Math.max(c.curve_list.findIndex((x) => x.chords.length > 1), 0);
  const curve = c.curve_list[ck];
  await page.evaluate((k) => window.hexproofExplorer.select({ curve: k }), ck);
  s = await state(page);
  check(s.highlighted.feature.curveEdges === curve.edges && same(s.highlighted.feature.chords.map((x) => x.chord), curve.chords)
    && s.highlighted.feature.chords.every((x) => x.points >= 1),
  `${name}: curve ${ck} drawn with its ${curve.edges} edges and chords ${curve.chords}`);
  values = await panelValues();
  check(values.includes(curve.edges) && values.includes(curve.uncaptured_edges), `${name}: curve panel shows its numbers`);
  const vertex = c.vertex_list[0];
  await page.evaluate(() => window.hexproofExplorer.select({ vertex: 0 }));
  s = await state(page);
  check(s.highlighted.feature.vertexMarkers === vertex.centroids, `${name}: vertex ${vertex.vertex} marks its ${vertex.centroids} hexes`);
  await page.evaluate(() => window.hexproofExplorer.select({ none: true }));
  check((await state(page)).highlighted.feature === null, `${name}: nothing of the constraints view lit after show all`);
}

// The fine-dual view: a boundary edge (through the API, then by a click on the canvas with the
// sheets hidden) shows its fine sheet with the report's slot count as quads, and its chord.
async function testFineEdge(page, name, report) {
  await page.evaluate(() => window.hexproofExplorer.select({ edge: 0 }));
  let s = await state(page);
  const e = s.highlighted.fineEdge;
  check(s.selected.kind === 'edge' && e && e.index === 0 && same(s.drawnSheets, [])
    && e.sheetQuads === report.constraints.sheets[e.sheet].slots && e.chordPoints >= 2,
  `${name}: boundary edge ${e && e.edge} shows fine sheet ${e && e.sheet} (${e && e.sheetQuads} quads) and chord ${e && e.chord}`);
  const values = await page.$$eval('#info .num', (es) => es.map((x) => Number(x.dataset.value)));
  check(values.includes(e.sheet) && values.includes(e.chord) && values.includes(report.constraints.sheets[e.sheet].hexes),
    `${name}: edge panel shows its sheet, its hexes and its chord`);
  await page.evaluate(() => window.hexproofExplorer.select({ none: true }));
  await page.locator('input[data-layer="sheets"]').uncheck();
  const box = await page.locator('#view3d canvas').boundingBox();
  await page.evaluate(([x, y]) => window.hexproofExplorer.click(x, y), [box.width / 2, box.height / 2]);
  s = await state(page);
  check(s.selected.kind === 'edge' && s.highlighted.fineEdge.sheetQuads === report.constraints.sheets[s.highlighted.fineEdge.sheet].slots,
    `${name}: a click on the mesh with the sheets hidden picks boundary edge ${s.highlighted.fineEdge && s.highlighted.fineEdge.edge}`);
  await page.locator('input[data-layer="sheets"]').check();
  await page.evaluate(() => window.hexproofExplorer.select({ none: true }));
}

// The exploded view moves each component's own copy of its links and corners (a link shared by
// several components is drawn once per component).
async function testExplode(page, name, report) {
  const before = await page.evaluate(canvasStats);
  await page.locator('#explode').fill('0.5');
  const s = await state(page);
  check(s.explode === 0.5 && s.exploded.linkSegments > report.base_complex.complex_edges
    && s.exploded.corners >= report.base_complex.corners,
  `${name}: exploded view draws ${s.exploded.linkSegments} link segments (>${report.base_complex.complex_edges}) and ${s.exploded.corners} corners`);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  check((await page.evaluate(canvasStats)).hash !== before.hash, `${name}: the canvas changes when exploded`);
  await page.locator('#explode').fill('0');
  const back = await state(page);
  check(back.exploded.linkSegments === 0 && back.exploded.corners === 0, `${name}: no exploded copies at 0`);
}

// A page in several pieces (a fine base complex): the first frame is drawn from the first piece
// before the rest is inflated, then the page holds every array: the report's sheets in the
// list, a sheet drawn alone with its panel values and its chords.
async function testPieces(context, name, { report, html }) {
  const pieces = /<script id="hexproof-data"[^>]*>([^<]*)</.exec(readFileSync(html, 'utf8'))[1].trim().split('\n').length;
  check(pieces > 1, `${name}: the payload is in ${pieces} pieces`);
  const { page, errors, requests } = await openPage(context, html);
  const t = await page.evaluate(() => window.hexproofExplorer.timings());
  check(t.firstFrame > 0 && t.firstFrame <= t.start + t.complete, `${name}: first frame before the last pieces were decoded`);
  let s = await state(page);
  const n = report.sheets.count;
  check(s.sheets === n && same(s.drawnSheets, []), `${name}: ${n} sheets, none drawn at first (fine base complex)`);
  check(await page.locator('.sheet-item').count() === n, `${name}: sheet list has ${n} entries`);
  const pick = report.main_sheets.ids[0] ?? 0;
  await page.locator('input[data-layer="chords"]').check();
  await page.locator(`.sheet-item[data-sheet="${pick}"]`).click();
  s = await state(page);
  check(s.selected.kind === 'sheet' && same(s.drawnSheets, [pick]), `${name}: sheet ${pick} alone after a list click`);
  const values = await page.$$eval('#info .num', (es) => es.map((e) => Number(e.dataset.value)));
  const sheet = report.sheets.list[pick];
  check(values.includes(sheet.components.length) && values.includes(report.matrix.diagonal[pick]),
    `${name}: sheet panel shows its ${sheet.components.length} components and c_i`);
  const stats = await page.evaluate(canvasStats);
  check(stats.colours >= 20, `${name}: 3D canvas not blank (${stats.colours} colours)`);
  check(errors.length === 0, `${name}: no console error ${errors.join(' | ')}`);
  check(requests.length === 0, `${name}: no network request ${requests.join(' ')}`);
  await page.close();
}

async function testInvalid(context, name, { report, html }) {
  const { page, errors, requests } = await openPage(context, html);
  const failed = await page.$$eval('#checks li.failed', (es) => es.map((e) => e.dataset.check));
  check(report.failed_checks.length > 0 && same(failed, report.failed_checks), `${name}: failed checks listed (${failed})`);
  check((await page.locator('#verdict').textContent()) === 'INVALID', `${name}: verdict INVALID`);
  const stats = await page.evaluate(canvasStats);
  check(stats.colours >= 20, `${name}: 3D canvas not blank (${stats.colours} colours)`);
  check(errors.length === 0, `${name}: no console error ${errors.join(' | ')}`);
  check(requests.length === 0, `${name}: no network request ${requests.join(' ')}`);
  await page.close();
}

const rocket = prepare('rocket', join(corpus, '2023_Zoccheddu_HexBox/Rocket.mesh'));
const sweepMesh = join(work, 'sweep.mesh');
run(['generate', 'sweep', '--quarter-turns', '1', '-o', sweepMesh]);
const sweep = prepare('sweep', sweepMesh);
check(sweep.report.dual_surfaces.self_intersecting > 0 || sweep.report.dual.self_intersecting_sheets > 0,
  'sweep: the generated mesh has a self-intersecting sheet');
const invalid = prepare('invalid', invalidMesh());
const octreeMesh = join(work, 'octree.vtk');
run(['generate', 'octree', '--shape', 'torus', '--levels', '2', '--resolution', '4', '-o', octreeMesh]);
const octree = prepare('octree', octreeMesh);

const profile = mkdtempSync(join(work, 'chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.HEXPROOF_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 820 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
try {
  await testAnalysed(context, 'rocket', rocket, async (page) => {
    await testConstraints(page, 'rocket', rocket.report);
    await testFineEdge(page, 'rocket', rocket.report);
    await testExplode(page, 'rocket', rocket.report);
    if (!screenshot) return;
    await page.evaluate(() => window.hexproofExplorer.select({ none: true }));
    await page.evaluate(() => window.hexproofExplorer.setMainOnly(false));
    const rel = rocket.report.relations.list.find((r) => r.kind === 'intersecting');
    await page.locator(`svg.matrix .entry[data-i="${rel.a}"][data-j="${rel.b}"]`).click();
    await page.screenshot({ path: screenshot });
  });
  await testAnalysed(context, 'sweep', sweep);
  if (invalid.report.analysis.done) await testAnalysed(context, 'invalid', invalid);
  await testInvalid(context, 'invalid', invalid);
  await testPieces(context, 'octree', octree);
  // What each stop highlights, worked out by hand (as in tests/tour/tour_test.cpp).
  await testTour(context, { run, work, check, same, openPage, state }, {
    grid: { sheets: 3, components: 1, fine: [9, 9, 9] },
    pillow: { sheets: 1, components: 6, fine: [24] },
    dice: { sheets: 1, components: 5, fine: [12, 12, 12] },
    extract: { sheets: 1, components: 5, fine: [12, 12] },
    'quarter-turn': { sheets: 0, components: 0, fine: [64] },
    'half-turn': { sheets: 0, components: 0, fine: [8, 8] },
    'hex-doublet': { check: 'hex_doublet' },
    'valence-2-edge': { check: 'interior_edge_of_valence_2' },
    'face-doublet': { check: 'boundary_face_doublet' },
    'vertex-link': { check: 'vertex_link_not_sphere_or_disk' },
    'touching-edge': { check: 'boundary_edge_not_in_two_faces' },
    'surface-capture': { sheets: 0, components: 0, fine: [13, 13, 13, 6] },
    'curve-capture': { sheets: 0, components: 0, fine: [], feature: { kind: 'curve', curveEdges: 4, chords: 1, points: [6] } },
    'curve-chords': { sheets: 0, components: 0, fine: [], feature: { kind: 'curve', curveEdges: 16, chords: 4, points: [4, 4, 4, 4], satisfied: true } },
    keystone: { sheets: 0, components: 0, fine: [3, 2] },
    cut: { sheets: 1, components: 6, fine: [24, 24] },
    graft: { sheets: 1, components: 5, fine: [5] },
    polycube: { sheets: 2, components: 4, fine: [] },
  }, tourShots);
} finally {
  await context.close();
}
console.log(failures ? `${failures} check(s) failed` : 'all browser checks passed');
process.exit(failures ? 1 : 0);
