// A few DOM helpers the panels share.
export function h(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (v !== false && v !== null && v !== undefined) e.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined) e.append(c instanceof Node ? c : String(c));
  return e;
}

// A number as the page shows it: 4 significant digits, with the report's exact value kept in
// data-value and the tooltip.
export function num(v) {
  const text = Number.isInteger(v) ? String(v) : Number(v.toPrecision(4)).toString();
  return h('span', { class: 'num', 'data-value': v, title: String(v) }, text);
}

export function idList(ids, limit = 40, count = ids.length) {
  const shown = ids.slice(0, limit).join(', ');
  return count > limit ? `${shown}, … (${count})` : shown || '(none)';
}
