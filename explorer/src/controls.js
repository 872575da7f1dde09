// The 3D view's controls: layers, sliders (transparency, line width, explode), clipping plane,
// fit to view, and the valence legend.
import { h } from './dom.js';
import { valenceCss } from './colors.js';

const LAYERS = [['boundary', 'boundary', 'the boundary surface'], ['wire', 'quads', 'the boundary quads'],
  ['curves', 'curves', 'singular curves, coloured by valence'], ['singular', 'sing. vertices', 'singular vertices'],
  ['links', 'links', 'base-complex links'], ['corners', 'corners', 'base-complex corners'],
  ['sheets', 'sheets', 'sheets, each drawn as its dual surface'], ['chords', 'chords', 'chord skeletons of the sheets'],
  ['components', 'components', 'boundary coloured by base-complex component'],
  ['checks', 'checks', 'elements of failed and warning checks'],
  ['features', 'features', 'feature curves and vertices of the constraints view']];

function slider(id, label, min, max, step, value, onInput) {
  const out = h('span', { class: 'value' }, String(value));
  const input = h('input', { type: 'range', id, min, max, step, value,
    oninput: (e) => { out.textContent = e.target.value; onInput(Number(e.target.value)); } });
  return h('label', { class: 'slider' }, h('span', {}, label), input, out);
}

export function createControls(container, store, scene) {
  const { actions, model } = store;
  const s = store.get();
  const layers = LAYERS.filter(([k]) => model.analysed || ['boundary', 'wire', 'checks'].includes(k)).map(([k, label, tip]) => h('label',
    { class: 'layer', title: tip }, h('input', { type: 'checkbox', 'data-layer': k, checked: s.layers[k],
      onchange: (e) => actions.setLayer(k, e.target.checked) }), ` ${label}`));
  const axis = h('select', { id: 'clip-axis', onchange: (e) => actions.set({ clip: { ...store.get().clip, axis: e.target.value } }) },
    ['none', 'x', 'y', 'z'].map((a) => h('option', { value: a }, a === 'none' ? 'no clipping' : `clip ${a}`)));
  container.append(h('div', { class: 'layers' }, layers),
    slider('boundary-opacity', 'boundary opacity', 0, 1, 0.05, s.boundaryOpacity, (v) => actions.set({ boundaryOpacity: v })),
    slider('sheet-opacity', 'sheet opacity', 0.1, 1, 0.05, s.sheetOpacity, (v) => actions.set({ sheetOpacity: v })),
    slider('line-width', 'line width', 1, 10, 0.5, s.lineWidth, (v) => actions.set({ lineWidth: v })),
    model.analysed ? slider('explode', 'explode', 0, 1.5, 0.05, s.explode, (v) => actions.set({ explode: v })) : null,
    h('div', { class: 'row' }, axis,
      slider('clip-at', 'at', 0, 1, 0.01, s.clip.at, (v) => actions.set({ clip: { ...store.get().clip, at: v } }))),
    h('div', { class: 'row' }, h('button', { id: 'fit', onclick: () => scene.fit() }, 'fit to view'),
      h('button', { id: 'clear', onclick: () => actions.select({ none: true }) }, 'show all')));
  // The controls follow the state, whoever changed it (a tour stop sets the boundary opacity).
  const follow = { 'boundary-opacity': (t) => t.boundaryOpacity, 'sheet-opacity': (t) => t.sheetOpacity,
    'line-width': (t) => t.lineWidth, explode: (t) => t.explode, 'clip-at': (t) => t.clip.at };
  store.subscribe((t) => {
    for (const [id, value] of Object.entries(follow)) {
      const input = container.querySelector(`#${id}`);
      if (!input || Number(input.value) === value(t)) continue;
      input.value = value(t);
      input.nextElementSibling.textContent = String(value(t));
    }
    for (const box of container.querySelectorAll('input[data-layer]')) box.checked = t.layers[box.dataset.layer];
    axis.value = t.clip.axis;
  });
}

export function createLegend(container, model) {
  if (!model.analysed) return;
  const v = model.arrays.curve_valence, b = model.arrays.curve_on_boundary;
  const kinds = new Map();
  for (let c = 0; c < v.length; ++c) {
    const key = `${b[c] ? 'boundary' : 'interior'} valence ${v[c]}`;
    kinds.set(key, { valence: v[c], count: (kinds.get(key)?.count || 0) + 1 });
  }
  const items = [...kinds.entries()].sort().map(([k, { valence, count }]) => h('li', {},
    h('span', { class: 'line', style: `background:${valenceCss(valence)}` }), `${k} (${count} curves)`));
  items.push(h('li', {}, h('span', { class: 'dot', style: 'background:#d62728' }), 'singular vertex'),
    h('li', {}, h('span', { class: 'line', style: 'background:#222831' }), 'base-complex link'),
    h('li', {}, h('span', { class: 'dot', style: 'background:#111' }), 'corner'),
    h('li', {}, h('span', { class: 'line', style: 'background:#c1121f' }), 'main chord'),
    h('li', {}, h('span', { class: 'swatch', style: 'background:#ffb000' }), 'highlighted components'));
  container.append(h('ul', { class: 'legend' }, items));
}
