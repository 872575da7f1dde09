// The side panels: the sheet list, the selection's details, main-sheet step-through and
// candidates, the failed checks and the summary lines.
import { coveredComponents, sharedComponents } from './data.js';
import { cssColor, idColor } from './colors.js';
import { h, idList, num } from './dom.js';
import { visibleSheets } from './state.js';
import { FEATURE_KINDS, featurePanel } from './constraints.js';
import { edgePanel } from './fine_dual.js';

export function createSheetList(container, store) {
  const { model } = store;
  const rows = model.sheets.map((s, i) => h('li', { class: 'sheet-item', 'data-sheet': i,
    onclick: () => store.actions.select({ sheet: i }) },
  h('span', { class: 'swatch', style: `background:${cssColor(idColor(i))}` }),
  `sheet ${i}`, h('span', { class: 'muted' }, ` ${s.components.length} comp.`),
  model.isMain(i) ? h('span', { class: 'tag' }, 'main') : null));
  container.append(h('ul', { class: 'sheet-list' }, rows));
  store.subscribe((state) => {
    const shown = new Set(visibleSheets(state, model));
    rows.forEach((r, i) => {
      r.classList.toggle('shown', shown.has(i));
      r.classList.toggle('selected', state.selected.ids.includes(i) && ['sheet', 'matrix', 'candidate'].includes(state.selected.kind));
    });
  });
}

function table(rows) {
  return h('table', { class: 'kv' }, rows.map(([k, v]) => h('tr', {}, h('th', {}, k), h('td', {}, v))));
}

function sheetPanel(model, i) {
  const s = model.sheets[i];
  return [h('h3', {}, h('span', { class: 'swatch', style: `background:${cssColor(idColor(i))}` }), `Sheet ${i}`),
    table([['components', h('span', {}, num(s.components.length), ': ', idList(s.components))],
      ['I2', num(s.i2)], ['I3', num(s.i3)],
      ['side patches', h('span', {}, num(s.side_patch_count), ': ', idList(s.side_patches, model.listedSidePatches, s.side_patch_count))],
      ['c_i', num(model.report.matrix.diagonal[i])],
      ['main sheet', model.isMain(i) ? 'yes' : 'no']])];
}

function relationPanel(model, i, j) {
  const rel = model.relation(i, j);
  const head = h('h3', {}, h('span', { class: 'swatch', style: `background:${cssColor(idColor(i))}` }),
    h('span', { class: 'swatch', style: `background:${cssColor(idColor(j))}` }), `Sheets ${i} and ${j}`);
  if (!rel) return [head, h('p', {}, 'No relation: the sheets share no component and no side patch.')];
  return [head, table([['kind', h('span', { class: `kind ${rel.kind}` }, rel.kind)],
    ['shared components', h('span', {}, num(rel.shared_components), ': ', idList(sharedComponents(model, i, j)))],
    ['shared side patches', num(rel.shared_side_patches)],
    ['I', num(rel.I)], ['p', num(rel.p)], ['m', num(rel.m)]])];
}

export function createInfoPanel(container, store) {
  const { model } = store;
  store.subscribe((state) => {
    const sel = state.selected;
    container.textContent = '';
    if (sel.kind === 'sheet') container.append(...sheetPanel(model, sel.ids[0]));
    else if (sel.kind === 'matrix' && sel.ids[0] === sel.ids[1]) container.append(...sheetPanel(model, sel.ids[0]));
    else if (sel.kind === 'matrix') container.append(...relationPanel(model, sel.ids[0], sel.ids[1]));
    else if (sel.kind === 'edge') container.append(...edgePanel(model, sel.ids[0]).filter(Boolean));
    else if (FEATURE_KINDS.includes(sel.kind)) container.append(...featurePanel(model, sel.kind, sel.ids[0]));
    else if (sel.kind === 'candidate') {
      container.append(h('h3', {}, `Candidate {${sel.ids.join(', ')}}`),
        table([['covered components', num(coveredComponents(model, sel.ids).length)]]));
    } else container.append(h('p', { class: 'muted' }, model.analysed
      ? 'Click a sheet in the list or the 3D view, an entry of the matrix, or a boundary edge where no sheet is.' : ''));
  });
}

export function createMainPanel(container, store) {
  const { model, actions } = store;
  const n = model.main.length;
  const total = model.componentCount;
  const toggle = h('input', { type: 'checkbox', id: 'main-only', onchange: (e) => actions.setMainOnly(e.target.checked) });
  const prev = h('button', { id: 'main-prev', onclick: () => step(-1) }, '◀');
  const next = h('button', { id: 'main-next', onclick: () => step(+1) }, '▶');
  const status = h('div', { id: 'main-status', class: 'status' });
  const bar = h('div', { class: 'bar' }, h('div', { class: 'fill' }));
  function step(d) {
    const k = store.get().mainStep ?? 0;
    actions.stepMain(Math.min(Math.max(k + d, 0), n));
  }
  const candidates = h('ol', { class: 'candidates' }, model.report.main_sheets.top.map((c, r) => h('li', {
    'data-rank': r, onclick: () => actions.select({ sheets: c.ids }) }, `{${c.ids.join(', ')}}`,
  h('span', { class: 'muted' }, ' score '), num(c.score))));
  container.append(h('label', { class: 'row' }, toggle, ' main sheets only'),
    h('div', { class: 'row' }, prev, next, h('span', { class: 'muted' }, ' step through the cover')), status, bar,
    h('h4', {}, `Best candidate covers (${model.report.main_sheets.candidates} found)`), candidates);
  store.subscribe((state) => {
    toggle.checked = state.mainOnly;
    const k = state.mainStep;
    const shown = k === null ? (state.mainOnly ? n : 0) : k;
    const covered = coveredComponents(model, model.main.slice(0, shown)).length;
    status.textContent = '';
    status.append(`${k === null ? 'cover' : 'step'} ${shown} / ${n}: `, k === null ? '' : `sheets {${model.main.slice(0, k).join(', ')}}, `,
      h('span', { id: 'main-covered', 'data-covered': covered, 'data-total': total }, `${covered} / ${total}`),
      ' components covered');
    bar.firstChild.style.width = `${total ? (100 * covered) / total : 0}%`;
  });
}

export function createChecksPanel(container, store) {
  const { model, actions } = store;
  const checks = model.report.checks || [];
  const listed = checks.map((c, k) => [c, k]).filter(([c]) => c.count > 0);
  if (listed.length === 0) {
    container.append(h('p', { class: 'ok' }, `All ${checks.length} checks passed.`));
    return;
  }
  const items = listed.map(([c, k]) => h('li', { class: `check ${c.severity}${c.passed ? '' : ' failed'}`,
    'data-check': c.name, onclick: () => actions.select({ check: k }) },
  h('div', {}, h('b', {}, c.name), ' ', h('span', { class: 'muted' }, `${c.severity}, `), num(c.count), ` ${c.element}(s)`),
  h('div', { class: 'muted' }, c.description),
  h('div', { class: 'ids' }, `${c.element} ids: ${idList(c.examples)}${c.count > c.examples.length ? ' …' : ''}`)));
  container.append(h('ul', { class: 'checks' }, items));
  store.subscribe((state) => {
    listed.forEach(([, k], r) => items[r].classList.toggle('selected', state.selected.kind === 'check' && state.selected.ids[0] === k));
  });
}

export function createSummary(container, store) {
  container.append(h('pre', { class: 'summary' }, store.model.summary.join('\n')));
}
