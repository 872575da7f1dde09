// The fine-dual view ([Xu18] §5, [SJ08] §2.1): click a boundary edge of the mesh (where no sheet
// is under the pointer) to see the fine sheet dual to it, drawn as its mid-quads, and the chord
// that crosses that sheet at the edge, drawn through its hexes' centres.
import * as THREE from 'three';
import { h, num } from './dom.js';
import { quadSurface } from './geometry.js';

const SHEET = 0x2a9d8f;
const CHORD = 0x6a040f;
const EDGE = 0xe4572e;

// The boundary edge index (into the fine_edge arrays) of points a-b, or -1.
export function edgeIndex(model) {
  const A = model.arrays;
  const n = A.points.length / 3;
  const byEnds = new Map();
  const e = A.fine_edge_points || [];
  for (let k = 0; k < e.length / 2; ++k) byEnds.set(Math.min(e[2 * k], e[2 * k + 1]) * n + Math.max(e[2 * k], e[2 * k + 1]), k);
  return (a, b) => byEnds.get(Math.min(a, b) * n + Math.max(a, b)) ?? -1;
}

// The edge of boundary quad q nearest to point p (a THREE.Vector3): its fine edge index.
export function nearestQuadEdge(model, find, q, p) {
  const A = model.arrays;
  const at = (v) => new THREE.Vector3(A.points[3 * v], A.points[3 * v + 1], A.points[3 * v + 2]);
  let best = -1, dist = Infinity;
  for (let k = 0; k < 4; ++k) {
    const a = A.boundary_quads[4 * q + k], b = A.boundary_quads[4 * q + ((k + 1) % 4)];
    const d = new THREE.Line3(at(a), at(b)).closestPointToPoint(p, true, new THREE.Vector3()).distanceTo(p);
    if (d < dist) { dist = d; best = find(a, b); }
  }
  return best;
}

export function createFineDualScene(scene3d, store) {
  const { model } = store;
  const A = model.arrays;
  if (!model.analysed || !A.fine_edge_ids) return { highlighted: () => null };
  const find = edgeIndex(model);
  scene3d.onBoundaryPick((q, point) => {
    const k = nearestQuadEdge(model, find, q, point);
    if (k >= 0) store.actions.select({ edge: k });
  });
  let pieces = [];
  let shown = null;
  let key = -1;
  function put(o, onTop) {
    o.traverse((x) => { if (x.material) x.material.clippingPlanes = scene3d.clipping; });
    if (onTop) {
      o.material.depthTest = false;
      o.renderOrder = 6;
    }
    pieces.push(o);
    if (!o.parent) scene3d.add(o);
  }
  function draw(k) {
    const a = A.fine_edge_points[2 * k], b = A.fine_edge_points[2 * k + 1];
    const end = (v) => [A.points[3 * v], A.points[3 * v + 1], A.points[3 * v + 2]];
    put(scene3d.addLines(new Float32Array([...end(a), ...end(b)]), { color: EDGE }, 3), true);
    const sheet = A.fine_edge_sheet[k], chord = A.fine_edge_chord[k];
    let sheetQuads = null, chordPoints = null;
    if (A.fine_sheet_quads) {
      const quads = A.fine_sheet_quads.subarray(12 * A.fine_sheet_quad_offsets[sheet], 12 * A.fine_sheet_quad_offsets[sheet + 1]);
      put(quadSurface(quads, SHEET, { opacity: 0.6 }), false);
      sheetQuads = quads.length / 12;
      const first = A.fine_chord_offsets[chord], last = A.fine_chord_offsets[chord + 1];
      const seg = [];
      for (let p = first; p + 1 < last; ++p) seg.push(...A.fine_chord_points.subarray(3 * p, 3 * p + 6));
      put(scene3d.addLines(new Float32Array(seg), { color: CHORD }, 1.8), true);
      chordPoints = last - first;
    }
    return { index: k, edge: A.fine_edge_ids[k], sheet, chord, sheetQuads, chordPoints };
  }
  store.subscribe((state) => {
    const k = state.selected.kind === 'edge' ? state.selected.ids[0] : -1;
    if (k === key) return;
    key = k;
    for (const p of pieces) scene3d.remove(p);
    pieces = [];
    shown = k >= 0 ? draw(k) : null;
    scene3d.render();
  });
  return { highlighted: () => (shown ? { ...shown } : null) };
}

// The selection panel of a boundary edge.
export function edgePanel(model, k) {
  const A = model.arrays;
  const sheet = A.fine_edge_sheet[k], chord = A.fine_edge_chord[k];
  const quality = (model.report.constraints && model.report.constraints.sheets[sheet]) || null;
  const rows = [['mesh edge', num(A.fine_edge_ids[k])], ['fine sheet', num(sheet)]];
  if (quality) rows.push(['sheet hexes', num(quality.hexes)], ['sheet quads (slots)', num(quality.slots)]);
  rows.push(['chord crossing it here', num(chord)]);
  const table = h('table', { class: 'kv' }, rows.map(([a, v]) => h('tr', {}, h('th', {}, a), h('td', {}, v))));
  const note = A.fine_sheet_quads ? null
    : h('p', { class: 'muted' }, 'This mesh is too large for the page to carry every fine sheet: only their ids are shown.');
  return [h('h3', {}, `Boundary edge ${A.fine_edge_ids[k]}`), table, note];
}
