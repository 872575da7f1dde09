// The tour's text panel (pages written by `hexproof tour`): the stop's explanation, what to look
// at, one thing to try, its citation and the links to the previous and next stops and the index.
// It also applies the stop's highlight: its sheets shown alone, or its failed check's elements.
import { h } from './dom.js';

// The selection that shows the stop's highlight (sheets, else a check by name), or null.
export function tourSelection(model) {
  const hl = model.tour && model.tour.highlight;
  if (!hl) return null;
  if (hl.check) {
    const k = (model.report.checks || []).findIndex((c) => c.name === hl.check);
    if (k < 0) throw new Error(`the tour names check ${hl.check}, which the report does not have`);
    return { check: k };
  }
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
