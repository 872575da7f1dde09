// The constraints view ([SJ08] §3.1.3-3.1.5, the report's `constraints` section): the feature
// surfaces, curves and vertices in lists, and for a selected one what captures it, drawn in 3D:
// a surface's faces in the colours of their capturing fine sheets and those sheets' dual
// surfaces; a curve and the chords that follow it; a vertex and the centres of its hexes.
import * as THREE from 'three';
import { cssColor, idColor } from './colors.js';
import { dots, quadSurface } from './geometry.js';
import { h, idList, num } from './dom.js';

export const FEATURE_KINDS = ['surface', 'curve', 'vertex'];
const FEATURE = 0x0f766e;   // every feature curve and vertex (the *features* layer)
const SELECTED = 0xe4572e;  // the selected curve or vertex

// The report's lists, by kind.
export function featureLists(model) {
  const c = model.report.constraints || {};
  return { surface: c.surface_list || [], curve: c.curve_list || [], vertex: c.vertex_list || [] };
}

function edgeSegments(points, offsets, pairs, first, last) {
  const pos = new Float32Array(6 * (offsets[last] - offsets[first]));
  for (let s = offsets[first], k = 0; s < offsets[last]; ++s, ++k) {
    for (let e = 0; e < 2; ++e) {
      const v = pairs[2 * s + e];
      pos.set([points[3 * v], points[3 * v + 1], points[3 * v + 2]], 6 * k + 3 * e);
    }
  }
  return pos;
}

function polyline(points, first, last) {
  const out = [];
  for (let p = first; p + 1 < last; ++p) out.push(...points.slice(3 * p, 3 * p + 6));
  return new Float32Array(out);
}

export function createConstraintScene(scene3d, store) {
  const { model } = store;
  const A = model.arrays;
  if (!model.analysed || !A.feature_curve_offsets) return { highlighted: () => null };
  const curves = A.feature_curve_offsets.length - 1;
  const all = {
    curves: scene3d.addLines(edgeSegments(A.points, A.feature_curve_offsets, A.feature_curve_edges, 0, curves),
      { color: FEATURE }, 1.0),
    vertices: dots(A.points, A.feature_vertices, 1, FEATURE, scene3d.clipping),
  };
  scene3d.add(all.vertices);
  let pieces = [];  // objects of the current selection
  let shown = null;  // what they are, for state()
  let key = '';

  function clear() {
    for (const p of pieces) scene3d.remove(p);
    pieces = [];
    shown = null;
  }
  // The selection's pieces are drawn over everything else: a curve is often under links.
  function put(object, onTop = true) {
    pieces.push(object);
    if (onTop) {
      object.material.depthTest = false;
      object.renderOrder = 6;
    }
    if (!object.parent) scene3d.add(object);
    return object;
  }

  function drawSurface(k) {
    const sheets = featureLists(model).surface[k].sheets;
    const carried = A.capture_sheet_ids;
    const fine = [];
    for (const s of sheets) {
      const at = carried.indexOf(s);
      if (at < 0) continue;
      const quads = A.capture_sheet_quads.subarray(12 * A.capture_sheet_quad_offsets[at], 12 * A.capture_sheet_quad_offsets[at + 1]);
      put(quadSurface(quads, idColor(s), { clipping: scene3d.clipping }), false);
      fine.push({ sheet: s, quads: quads.length / 12 });
    }
    return { fineSheets: fine };
  }
  function drawCurve(k) {
    put(scene3d.addLines(edgeSegments(A.points, A.feature_curve_offsets, A.feature_curve_edges, k, k + 1),
      { color: SELECTED }, 2.2));
    const chords = [];
    for (const c of featureLists(model).curve[k].chords) {
      const at = A.capture_chord_ids.indexOf(c);
      const first = A.capture_chord_offsets[at], last = A.capture_chord_offsets[at + 1];
      const colour = idColor(c).multiplyScalar(0.75).getHex();  // darker: thin lines on a pale view
      put(scene3d.addLines(polyline(A.capture_chord_points, first, last), { color: colour }, 1.6));
      put(dots(A.capture_chord_points.subarray(3 * first, 3 * last), null, 7, colour, scene3d.clipping));
      chords.push({ chord: c, points: last - first });
    }
    return { curveEdges: A.feature_curve_offsets[k + 1] - A.feature_curve_offsets[k], chords };
  }
  function drawVertex(k) {
    put(dots(A.points, [A.feature_vertices[k]], 16, SELECTED, scene3d.clipping));
    const first = A.feature_vertex_hex_offsets[k], last = A.feature_vertex_hex_offsets[k + 1];
    put(dots(A.feature_vertex_hex_centres.subarray(3 * first, 3 * last), null, 10, 0x1f5fa8, scene3d.clipping));
    return { vertexMarkers: last - first };
  }

  function apply(state) {
    const sel = state.selected;
    const on = state.layers.features && state.explode === 0;
    all.curves.visible = on;
    all.vertices.visible = on;
    all.vertices.material.size = 2 * state.lineWidth + 4;
    const next = FEATURE_KINDS.includes(sel.kind) ? `${sel.kind}:${sel.ids[0]}` : '';
    if (next === key) return;
    key = next;
    clear();
    if (!next) return;
    const k = sel.ids[0];
    const drawn = sel.kind === 'surface' ? drawSurface(k) : sel.kind === 'curve' ? drawCurve(k) : drawVertex(k);
    shown = { kind: sel.kind, id: k, fineSheets: [], chords: [], curveEdges: 0, vertexMarkers: 0, ...drawn };
    scene3d.render();
  }
  store.subscribe(apply);
  apply(store.get());

  return {
    // What the 3D view shows of the selected feature (with the lit faces the scene counts).
    highlighted() {
      if (!shown) return null;
      const lit = scene3d.litFeatureFaces();
      return { ...shown, faces: lit.faces, faceSheets: lit.sheets };
    },
  };
}

function row(kind, k, item) {
  const ok = item.satisfied;
  const label = kind === 'surface' ? `surface ${item.surface}: ${item.faces} faces, sheets ${idList(item.sheets, 6)}`
    : kind === 'curve' ? `curve ${item.curve}: ${item.edges} edges, chords ${idList(item.chords, 6)}`
      : `vertex ${item.vertex}: ${item.centroids} / ${item.needed} centroids`;
  return h('li', { class: `feature-item${ok ? '' : ' unsatisfied'}`, 'data-kind': kind, 'data-index': k },
    h('span', { class: ok ? 'ok-mark' : 'bad-mark' }, ok ? '✓' : '✗'), ` ${label}`);
}

// The lists, at most `limit` rows each (every item stays reachable through select()).
export function createConstraintsPanel(container, store, limit = 300) {
  const { model, actions } = store;
  const c = model.report.constraints;
  const lists = featureLists(model);
  if (!c) return;
  const b = c.boundary;
  container.append(h('table', { class: 'kv' },
    h('tr', {}, h('th', {}, 'features'), h('td', {}, `${c.feature_source}`, c.feature_source === 'dihedral'
      ? ` (normal angle > ${c.angle_deg}°)` : '')),
    h('tr', {}, h('th', {}, 'surfaces by one sheet'), h('td', {}, num(b.surfaces_satisfied), ' / ', num(c.surfaces))),
    h('tr', {}, h('th', {}, 'curves by one chord run'), h('td', {}, num(b.curves_satisfied), ' / ', num(c.curves))),
    h('tr', {}, h('th', {}, 'vertices with centroids'), h('td', {}, num(b.vertices_satisfied), ' / ', num(c.vertices)))));
  const items = [];
  for (const kind of FEATURE_KINDS) {
    const list = lists[kind];
    if (list.length === 0) continue;
    const rows = list.slice(0, limit).map((item, k) => {
      const r = row(kind, k, item);
      r.addEventListener('click', () => actions.select({ [kind]: k }));
      items.push(r);
      return r;
    });
    const more = list.length > limit ? h('li', { class: 'muted' }, `… ${list.length - limit} more`) : null;
    container.append(h('details', { class: 'features', open: list.length <= 40 },
      h('summary', {}, `${list.length} ${kind === 'vertex' ? 'vertices' : `${kind}s`}`),
      h('ul', { class: 'feature-list' }, rows, more)));
  }
  store.subscribe((state) => {
    for (const r of items) {
      r.classList.toggle('selected', state.selected.kind === r.dataset.kind && state.selected.ids[0] === Number(r.dataset.index));
    }
  });
}

// The selection panel of a feature: the report's numbers for it.
export function featurePanel(model, kind, k) {
  const item = featureLists(model)[kind][k];
  const yes = (v) => (v ? 'yes' : 'no');
  const table = (rows) => h('table', { class: 'kv' }, rows.map(([a, v]) => h('tr', {}, h('th', {}, a), h('td', {}, v))));
  const swatches = (ids) => h('span', {}, ids.map((s) => h('span', { class: 'swatch', style: `background:${cssColor(idColor(s))}` })), idList(ids));
  if (kind === 'surface') {
    return [h('h3', {}, `Feature surface ${item.surface}`), table([['faces', num(item.faces)],
      ['capturing sheets', h('span', {}, num(item.sheets.length), ': ', swatches(item.sheets))],
      ['patches', num(item.patches)], ['one sheet', yes(item.satisfied)]])];
  }
  if (kind === 'curve') {
    return [h('h3', {}, `Feature curve ${item.curve}`), table([['edges', num(item.edges)], ['closed', yes(item.closed)],
      ['ends', item.ends.length ? item.ends.join(', ') : '(closed)'],
      ['chords', h('span', {}, num(item.chords.length), ': ', swatches(item.chords))],
      ['uncaptured edges', num(item.uncaptured_edges)], ['one run each', yes(item.consecutive)],
      ['satisfied', yes(item.satisfied)]])];
  }
  return [h('h3', {}, `Feature vertex ${item.vertex}`), table([['feature curves', num(item.curves)],
    ['centroids (hexes)', num(item.centroids)], ['sheet triples', num(item.sheet_triples)],
    ['needed', num(item.needed)], ['mesh node', yes(item.node)], ['satisfied', yes(item.satisfied)]])];
}
