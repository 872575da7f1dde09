// The arrays a page rebuilds from others (the base complex from its components' corners, the
// component links, the sheets' components, the relations' m and p) against the same mesh's page
// with every array sent as the analysis has it (`hexproof explore --all-arrays`): both decoded
// with the page's own data.js, in node, and compared element for element.
//   node test/derived_arrays.mjs HEXPROOF WORK_DIR MESH...   (exit 1 on any difference)
// A MESH of the form `generate:KIND ARGS...` is made first with `hexproof generate KIND ARGS...`.
// For each mesh it names the rebuilt lists it checked; a mesh on which the page rebuilds none
// is a failure (the check would be empty).
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { loadData } from '../src/data.js';

const [hexproof, work, ...given] = process.argv.slice(2);
mkdirSync(work, { recursive: true });
const meshes = given.map((mesh, k) => {
  if (!mesh.startsWith('generate:')) return mesh;
  const out = join(work, `generated-${k}.vtk`);
  const r = spawnSync(hexproof, ['generate', ...mesh.slice('generate:'.length).split(' '), '-o', out], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`hexproof generate ${mesh}: exit ${r.status}\n${r.stderr}`);
  return out;
});
let failures = 0;
const fail = (text) => { failures += 1; console.error(`FAIL ${text}`); };

async function model(mesh, extra) {
  const html = join(work, `${basename(mesh)}${extra.length ? '.all' : ''}.html`);
  const r = spawnSync(hexproof, ['explore', mesh, '-o', html, ...extra], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`hexproof explore ${mesh} ${extra.join(' ')}: exit ${r.status}\n${r.stderr}`);
  const text = /<script id="hexproof-data"[^>]*>([^<]*)<\/script>/.exec(readFileSync(html, 'utf8'))[1];
  const m = await loadData({ getElementById: () => ({ textContent: text }) });
  await m.complete();
  return m;
}

// Element for element; a list that is not there on either side is a difference.
const same = (a, b) => a != null && b != null && a.length === b.length && Array.from(a).every((x, i) => Object.is(x, b[i]));

// The arrays the page may rebuild, and those it derives from them (dual and chord points).
const kArrays = ['link_offsets', 'link_closed', 'link_vertices', 'link_edges', 'link_ends', 'dual_vertex_link',
  'dual_closed_points', 'dual_face_offsets', 'dual_face_points', 'dual_face_component', 'sheet_dual_faces',
  'dual_points', 'chord_points', 'component_link_offsets', 'component_links'];

for (const mesh of meshes) {
  const name = basename(mesh);
  const derived = await model(mesh, []), full = await model(mesh, ['--all-arrays']);
  const rebuilt = [];
  if ('component_corners' in derived.arrays) rebuilt.push('base complex from corners');
  if ('component_corners' in full.arrays) fail(`${name}: the --all-arrays page has the components' corners`);
  const columns = (m) => Object.keys(m.report.relations.columns || {}).length > 0;
  if (!columns(derived) && derived.relations.length > 0) rebuilt.push("relations' m and p");
  if (!columns(full) && full.relations.length > 0) fail(`${name}: the --all-arrays page has no m and p columns`);
  if (!('component_links' in full.arrays) || !('sheet_components' in full.arrays))
    fail(`${name}: the --all-arrays page lacks the component links or the sheets' components`);
  if (!Object.getOwnPropertyDescriptor(derived.arrays, 'sheet_components')) rebuilt.push("sheets' components");
  const links = Object.getOwnPropertyDescriptor(derived.arrays, 'component_links');
  if (links && links.get) rebuilt.push('component links');
  if (rebuilt.length === 0) fail(`${name}: the page rebuilt nothing, so nothing was checked`);
  for (const key of kArrays) {
    const a = derived.arrays[key], b = full.arrays[key];
    if (!a || !b) fail(`${name}: ${key} missing (${a ? 'all-arrays' : 'derived'} page)`);
    else if (!same(Array.from(a), Array.from(b))) fail(`${name}: ${key} differs`);
  }
  if (derived.sheets.length !== full.sheets.length) fail(`${name}: sheet counts differ`);
  derived.sheets.forEach((s, i) => {
    if (!same(s.components, full.sheets[i].components)) fail(`${name}: sheet ${i}'s components differ`);
    if (!same(s.side_patches, full.sheets[i].side_patches)) fail(`${name}: sheet ${i}'s side patches differ`);
  });
  if (derived.relations.length !== full.relations.length) fail(`${name}: relation counts differ`);
  derived.relations.forEach((r, i) => {
    const f = full.relations[i];
    for (const k of ['a', 'b', 'kind', 'I', 'p', 'm', 'shared_components', 'shared_side_patches'])
      if (!Object.is(r[k], f[k])) fail(`${name}: relation ${i} (${r.a}, ${r.b}) ${k}: ${r[k]} against ${f[k]}`);
  });
  console.log(`${name}: ${kArrays.length} arrays, ${derived.sheets.length} sheets and ${derived.relations.length} relations compared; rebuilt: ${rebuilt.join(', ')}`);
}
if (failures > 0) {
  console.error(`${failures} difference(s)`);
  process.exit(1);
}
