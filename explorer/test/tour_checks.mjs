// The tour's pages in the browser (part of browser_test.mjs): `hexproof tour` writes every stop;
// each page loads with no console error and no request, shows its text panel, and highlights
// exactly what its data names (read back here from the page's own payload): its sheets drawn
// alone with their components lit, or, on the invalid stops, the failed check the text names
// with its offending elements marked. The index lists every stop and its links work.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gunzipSync } from 'node:zlib';

import { hexComplex } from '../src/hex_complex.js';

// The meta object of a page's payload (docs/explorer.md, "Data"), decoded as the page does.
export function pageMeta(html) {
  const text = readFileSync(html, 'utf8');
  const m = text.match(/<script id="hexproof-data" type="application\/octet-stream">([^<]*)<\/script>/);
  // One gzip member in base64 per piece, the pieces separated by newlines.
  const raw = Buffer.concat(m[1].trim().split(/\s+/).map((p) => gunzipSync(Buffer.from(p, 'base64'))));
  const n = raw.readUInt32LE(0);
  const meta = JSON.parse(raw.subarray(4, 4 + n).toString('utf8'));
  // The sheets' component lists travel as zigzag-coded u32 arrays in byte planes: put them back.
  const base = Math.ceil((4 + n) / 4) * 4;
  const u32 = (name) => {
    const { count, offset, encoding, planes } = meta.arrays[name];
    const out = [], stride = meta.arrays[name].stride || 1;
    for (let i = 0, prev = 0; i < count; ++i) {
      let u = 0;
      for (let b = 0; b < planes; ++b) u += raw[base + offset + b * count + i] * 2 ** (8 * b);
      const before = i >= stride ? out[i - stride] : 0;  // zigzag: against the value `stride` before
      if (encoding === 'zigzag') prev = (before + (u % 2 ? -(u + 1) / 2 : u / 2) + 2 ** 32) % 2 ** 32;
      else prev = encoding === 'delta' ? (prev + u) % 2 ** 32 : u;
      out.push(prev);
    }
    return out;
  };
  // A base complex that is the mesh goes as its components' corners: the dual faces rebuilt.
  const faces = meta.derived && meta.derived.base_complex_from_corners
    ? hexComplex(Uint32Array.from(u32('component_corners')), meta.report.base_complex.links) : null;
  if (meta.arrays.sheet_components) {
    const offsets = u32('sheet_component_offsets'), ids = u32('sheet_components');
    meta.report.sheets.list.forEach((s, i) => { s.components = ids.slice(offsets[i], offsets[i + 1]); });
  } else if (faces || meta.arrays.sheet_dual_faces) {  // the components of each sheet's dual faces
    const first = faces ? Array.from(faces.sheet_dual_faces) : u32('sheet_dual_faces');
    const comp = faces ? Array.from(faces.dual_face_component) : u32('dual_face_component');
    meta.report.sheets.list.forEach((s, i) => { s.components = sorted(new Set(comp.slice(first[i], first[i + 1]))); });
  }
  return meta;
}

const sorted = (a) => [...a].sort((x, y) => x - y);

async function testStop(context, h, dir, name, expect, shots) {
  const html = join(dir, `${name}.html`);
  const meta = pageMeta(html);
  const t = meta.tour;
  const { page, errors, requests } = await h.openPage(context, html);
  const s = await h.state(page);
  const tag = `tour ${name}`;
  h.check(s.tour && s.tour.name === name, `${tag}: the page is the stop's`);
  const panel = await page.locator('#tour').textContent();
  h.check(await page.locator('#tour').isVisible() && panel.includes(t.title) && panel.includes(t.cite)
    && panel.includes(t.try), `${tag}: text panel with title, what to try and ${t.cite}`);
  const want = expect[name];
  h.check(want !== undefined, `${tag}: the test knows this stop`);
  if (t.highlight.check) {
    const failed = meta.report.failed_checks || [];
    h.check(t.highlight.check === want.check && failed.includes(want.check),
      `${tag}: the validator fails ${want.check} (failed: ${failed})`);
    h.check(panel.includes(want.check), `${tag}: the text names ${want.check}`);
    h.check(h.same(s.highlighted.checks, [want.check]) && s.highlighted.checkMarkers > 0
      && s.highlighted.sheets.length === 0, `${tag}: ${want.check} highlighted (${s.highlighted.checkMarkers} markers)`);
    const selected = await page.$$eval('#checks li.selected', (es) => es.map((e) => e.dataset.check));
    h.check(h.same(selected, [want.check]), `${tag}: its entry selected in the check list`);
  } else {
    const lit = new Set();
    for (const i of t.highlight.sheets) for (const c of meta.report.sheets.list[i].components) lit.add(c);
    h.check(t.highlight.sheets.length === want.sheets && h.same(sorted(s.highlighted.sheets), t.highlight.sheets)
      && (t.highlight.sheets.length === 0 || h.same(sorted(s.drawnSheets), t.highlight.sheets)),
    `${tag}: exactly sheets ${t.highlight.sheets} highlighted and drawn`);
    h.check(lit.size === want.components && h.same(sorted(s.highlighted.components), sorted(lit)),
      `${tag}: exactly their ${want.components} components lit`);
    h.check(s.highlighted.checks.length === 0, `${tag}: no check highlighted`);
  }
  // A feature of the constraints view: the one the stop names, with the curve's edges and chords.
  const f = s.highlighted.feature;
  if (want.feature) {
    const item = meta.report.constraints.curve_list[t.highlight.feature.id];
    h.check(f && f.kind === want.feature.kind && f.id === t.highlight.feature.id && f.curveEdges === want.feature.curveEdges
      && item.edges === want.feature.curveEdges && f.chords.length === want.feature.chords
      && h.same(f.chords.map((c) => c.chord), item.chords) && h.same(f.chords.map((c) => c.points), want.feature.points)
      && item.satisfied === Boolean(want.feature.satisfied),
    `${tag}: ${want.feature.kind} ${t.highlight.feature.id} lit with ${want.feature.curveEdges} edges and its chords (satisfied: ${item.satisfied})`);
  } else h.check(f === null && !t.highlight.feature, `${tag}: no feature highlighted`);
  const fine = s.highlighted.fineSheets;
  h.check(h.same(fine.map((f) => f.sheet), t.highlight.fineSheets) && h.same(fine.map((f) => f.quads), want.fine || []),
    `${tag}: fine sheets ${t.highlight.fineSheets} drawn with ${want.fine || []} quads`);
  // The sliders show the values the stop set (boundary nearly clear on the tour's small meshes).
  const slider = await page.$eval('#boundary-opacity', (e) => [Number(e.value), e.nextElementSibling.textContent]);
  h.check(slider[0] === 0.1 && slider[1] === '0.1', `${tag}: the boundary-opacity slider shows the stop's 0.1 (${slider})`);
  // The text panel and the 3D view (docs/tour.md's pictures).
  if (shots) await page.screenshot({ path: join(shots, `tour_${name}.png`), clip: { x: 0, y: 0, width: 1040, height: 820 } });
  // "highlight again" restores the stop's highlight after another selection.
  await page.evaluate(() => window.hexproofExplorer.select({ none: true }));
  await page.locator('#tour-highlight').click();
  const again = await h.state(page);
  h.check(h.same(again.highlighted, s.highlighted), `${tag}: "highlight again" restores it`);
  h.check(errors.length === 0, `${tag}: no console error ${errors.join(' | ')}`);
  h.check(requests.length === 0, `${tag}: no network request ${requests.join(' ')}`);
  await page.close();
  return t;
}

// `expect`: per stop name, {sheets, components} highlighted or {check}.
export async function testTour(context, h, expect, shots) {
  const dir = join(h.work, 'tour');
  const printed = h.run(['tour', '-o', dir]).stdout.trim();
  h.check(printed === join(dir, 'index.html'), 'tour: prints the index path');
  const names = h.run(['tour', '--list']).stdout.trim().split('\n').map((l) => l.split('\t')[0]);
  h.check(h.same(Object.keys(expect).sort(), [...names].sort()), `tour: the test covers every stop (${names})`);
  const stops = [];
  for (const name of names) stops.push(await testStop(context, h, dir, name, expect, shots));
  h.check(stops.every((t, k) => t.position === k + 1 && t.prev === (k ? `${names[k - 1]}.html` : null)
    && t.next === (k + 1 < names.length ? `${names[k + 1]}.html` : null)), 'tour: pages link previous and next in order');

  // The index: one entry per stop with its thumbnail, no request; following links works.
  const index = join(dir, 'index.html');
  const page = await context.newPage();
  const requests = [];
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith('file:')) requests.push(r.url()); });
  await page.goto(pathToFileURL(index).href);
  const listed = await page.$$eval('#stops li', (es) => es.map((e) => [e.dataset.stop, !!e.querySelector('svg path')]));
  h.check(h.same(listed.map((l) => l[0]), names) && listed.every((l) => l[1]), 'tour: index lists every stop with a thumbnail');
  await page.locator(`#stops li[data-stop="${names[0]}"] a`).click();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  await page.locator('#tour a[rel="next"]').click();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  const second = await page.evaluate(() => window.hexproofExplorer.state().tour.name);
  h.check(second === names[1], `tour: index -> ${names[0]} -> next reaches ${names[1]}`);
  await page.locator('#tour a[rel="index"]').click();
  await page.waitForSelector('#stops');
  h.check(errors.length === 0 && requests.length === 0, `tour: index and links with no error or request ${errors} ${requests}`);
  await page.close();

  // One stop alone.
  const one = join(h.work, 'one.html');
  h.check(h.run(['tour', '--stop', names[1], '-o', one]).stdout.trim() === one
    && pageMeta(one).tour.name === names[1], `tour --stop ${names[1]} -o FILE writes that stop`);
  const bad = h.run(['tour', '--stop', 'no-such-stop', '-o', join(h.work, 'bad.html')], [2]);
  h.check(bad.stderr.includes(names[0]), 'tour --stop with an unknown name: exit 2 naming the stops');
}
