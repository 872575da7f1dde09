// The tour's text panel (pages written by `hexproof tour`): the stop's explanation, what to look
// at, one thing to try, its citation and the links to the previous and next stops and the index.
// It also applies the stop's highlight: its sheets shown alone, or its failed check's elements.
import * as THREE from 'three';
import { h } from './dom.js';

const FINE_COLOURS = [0x1f77b4, 0x17becf, 0x2ca02c, 0x9467bd];
let drawnFine = [];  // [{sheet, quads}] of the fine sheets drawn

// The stop's fine sheets as their dual surfaces (mid-quads of the hexes they cross), each in its
// own colour with dark quad edges, on top of the base-complex view.
export function addFineSheets(scene3d, model) {
  const surfaces = (model.tour && model.tour.surfaces) || [];
  surfaces.forEach(({ sheet, quads }, k) => {
    const n = quads.length / 12;
    const pos = new Float32Array(n * 18), edges = new Float32Array(n * 24);
    for (let q = 0; q < n; ++q) {
      const c = (i) => quads.slice(12 * q + 3 * i, 12 * q + 3 * i + 3);
      [0, 1, 2, 0, 2, 3].forEach((i, t) => pos.set(c(i), 18 * q + 3 * t));
      [0, 1, 1, 2, 2, 3, 3, 0].forEach((i, t) => edges.set(c(i), 24 * q + 3 * t));
    }
    const g = new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.computeVertexNormals();
    const colour = FINE_COLOURS[k % FINE_COLOURS.length];
    const mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide,
      transparent: true, opacity: 0.7, depthWrite: false, clippingPlanes: scene3d.clipping }));
    mesh.renderOrder = 3;
    const lines = new THREE.LineSegments(new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(edges, 3)),
      new THREE.LineBasicMaterial({ color: 0x0b2545, clippingPlanes: scene3d.clipping }));
    lines.renderOrder = 4;
    scene3d.add(mesh);
    scene3d.add(lines);
    drawnFine.push({ sheet, quads: n });
  });
}

// The fine sheets drawn, with their quad counts.
export function drawnFineSheets() { return drawnFine.map((f) => ({ ...f })); }

// The selection that shows the stop's highlight (sheets, else a check by name), or null.
export function tourSelection(model) {
  const hl = model.tour && model.tour.highlight;
  if (!hl) return null;
  if (hl.check) {
    const k = (model.report.checks || []).findIndex((c) => c.name === hl.check);
    if (k < 0) throw new Error(`the tour names check ${hl.check}, which the report does not have`);
    return { check: k };
  }
  if (hl.feature) return { [hl.feature.kind]: hl.feature.id };
  if (hl.sheets.length === 1) return { sheet: hl.sheets[0] };
  if (hl.sheets.length > 1) return { sheets: hl.sheets };
  return null;
}

export function createTourPanel(container, store) {
  const t = store.model.tour;
  const link = (href, text, rel) => (href ? h('a', { href, rel, class: 'tour-link' }, text)
    : h('span', { class: 'tour-link muted' }, text));
  const show = () => {
    const sel = tourSelection(store.model);
    if (sel) store.actions.select(sel);
  };
  container.append(
    h('nav', { class: 'tour-nav' }, link(t.prev, '◀ previous', 'prev'), link(t.index, `stop ${t.position} of ${t.count}`, 'index'),
      link(t.next, 'next ▶', 'next')),
    h('h2', { class: 'tour-title' }, t.title),
    ...t.explain.map((p) => h('p', {}, p)),
    h('p', { class: 'tour-look' }, h('b', {}, 'Look: '), t.look),
    h('p', { class: 'tour-try' }, h('b', {}, 'Try: '), t.try),
    h('p', { class: 'tour-cite muted' }, `From ${t.cite} (docs/references.md)`),
    h('button', { type: 'button', id: 'tour-highlight', onclick: show }, 'highlight again'));
  show();
}
