// The matrix view: the enhanced adjacency matrix as in matrix.svg (blue adjacent, green
// intersecting, red hybrid disks scaled by value; grey diagonal squares for c_i), over all
// sheets or the main sheets. Clicking an entry or a diagonal square selects it.
import { relationCss } from './colors.js';

const SVG = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// Members and their c_i for a mode, in matrix.svg's order (row sum of entries, highest first).
function layout(model, mode) {
  const members = mode === 'main' ? [...model.main] : model.sheets.map((_, i) => i);
  const diag = mode === 'main' ? model.report.main_sheets.matrix.diagonal : model.report.matrix.diagonal;
  const rowSum = members.map((i) => members.reduce((s, j) => s + (model.relation(i, j)?.m || 0), 0));
  const order = members.map((_, k) => k).sort((a, b) => rowSum[b] - rowSum[a] || a - b);
  return { members, diag, order };
}

export function createMatrix(container, store) {
  const { model } = store;
  let drawn = null;

  function draw(mode) {
    container.textContent = '';
    const { members, diag, order } = layout(model, mode);
    const n = members.length;
    const cell = n <= 20 ? 22 : n <= 40 ? 16 : n <= 150 ? 8 : 4;
    const margin = cell >= 8 ? 34 : 6;
    const size = margin + cell * n + 2;
    const svg = el('svg', { width: size, height: size, viewBox: `0 0 ${size} ${size}`, class: 'matrix' }, container);
    el('rect', { x: margin, y: margin, width: cell * n, height: cell * n, class: 'frame' }, svg);
    const bands = el('g', { class: 'bands' }, svg);
    let maxEntry = 0;
    for (const i of members) for (const j of members) if (i < j) maxEntry = Math.max(maxEntry, model.relation(i, j)?.m || 0);
    const maxDiag = Math.max(...diag, 0);
    const pos = new Map();  // sheet -> row
    order.forEach((k, r) => pos.set(members[k], r));
    order.forEach((ki, r) => {
      const i = members[ki];
      const y = margin + cell * (r + 0.5);
      if (cell >= 8) {
        const t = el('text', { x: margin - 4, y, class: 'label row' }, svg);
        t.textContent = i;
        const u = el('text', { x: margin + cell * (r + 0.5), y: margin - 4, class: 'label col' }, svg);
        u.textContent = i;
      }
      order.forEach((kj, c) => {
        const j = members[kj];
        const x = margin + cell * (c + 0.5);
        if (i === j) {
          const t = maxDiag > 0 ? diag[ki] / maxDiag : 0;
          const side = cell * (0.3 + 0.6 * t);
          const g = Math.round(150 - 110 * t);
          const sq = el('rect', { x: x - side / 2, y: y - side / 2, width: side, height: side,
            fill: `rgb(${g},${g},${g})`, class: 'entry diagonal', 'data-i': i, 'data-j': j, 'data-value': diag[ki] }, svg);
          return;
        }
        const rel = model.relation(i, j);
        if (!rel) return;
        const t = maxEntry > 0 ? rel.m / maxEntry : 0;
        const dot = el('circle', { cx: x, cy: y, r: cell * (0.15 + 0.3 * t), fill: relationCss(rel.kind, t),
          class: `entry ${rel.kind}`, 'data-i': i, 'data-j': j, 'data-value': rel.m }, svg);
      });
    });
    // Each entry's tooltip is made when the pointer first reaches it (a matrix of hundreds of
    // sheets has tens of thousands of entries: half as many elements to lay out at first).
    svg.addEventListener('pointerover', (e) => {
      const t = e.target.closest('.entry');
      if (!t || t.querySelector('title')) return;
      const i = Number(t.dataset.i), j = Number(t.dataset.j);
      const rel = i === j ? null : model.relation(i, j);
      el('title', {}, t).textContent = rel ? `sheets ${i}, ${j}: ${rel.kind}, m = ${rel.m}` : `sheet ${i}: c = ${t.dataset.value}`;
    });
    svg.addEventListener('click', (e) => {
      const t = e.target.closest('.entry');
      if (!t) return;
      const i = Number(t.dataset.i), j = Number(t.dataset.j);
      store.actions.select(i === j ? { sheet: i } : { matrix: [i, j] });
    });
    drawn = { mode, svg, bands, pos, cell, margin, n };
  }

  // The selected sheet's row and column, or the selected entry's row and column.
  function mark(state) {
    const { bands, pos, cell, margin, n } = drawn;
    bands.textContent = '';
    const ids = ['sheet', 'matrix'].includes(state.selected.kind) ? state.selected.ids : [];
    for (const id of new Set(ids)) {
      if (!pos.has(id)) continue;
      const r = pos.get(id);
      el('rect', { x: margin, y: margin + cell * r, width: cell * n, height: cell, class: 'band' }, bands);
      el('rect', { x: margin + cell * r, y: margin, width: cell, height: cell * n, class: 'band' }, bands);
    }
    drawn.svg.querySelectorAll('.entry.selected').forEach((e) => e.classList.remove('selected'));
    if (ids.length) {
      const [i, j] = ids.length === 2 ? ids : [ids[0], ids[0]];
      for (const [a, b] of [[i, j], [j, i]]) {
        drawn.svg.querySelector(`.entry[data-i="${a}"][data-j="${b}"]`)?.classList.add('selected');
      }
    }
  }

  function apply(state) {
    if (!model.analysed) return;
    if (!drawn || drawn.mode !== state.matrixMode) draw(state.matrixMode);
    mark(state);
  }
  store.subscribe(apply);
  apply(store.get());
}
