// The page's data: the JSON blob hexproof wrote into the page, its typed arrays decoded, and
// the lookups the views share (sheet list, relations by pair, main sheets).

function decodeArray({ type, count, data }) {
  const text = atob(data);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
  if (type === 'u8') return bytes;
  if (type === 'u32') return new Uint32Array(bytes.buffer, 0, count);
  if (type === 'f32') return new Float32Array(bytes.buffer, 0, count);
  throw new Error(`unknown array type ${type}`);
}

export function loadData(doc = document) {
  const blob = JSON.parse(doc.getElementById('hexproof-data').textContent);
  const arrays = {};
  for (const [name, a] of Object.entries(blob.arrays)) arrays[name] = decodeArray(a);
  const report = blob.report;
  const sheets = report.sheets ? report.sheets.list : [];
  const relations = report.relations && report.relations.list ? report.relations.list : [];
  const n = sheets.length;
  const relationOf = new Map();  // a * n + b (a < b) -> relation
  for (const r of relations) relationOf.set(r.a * n + r.b, r);
  const main = report.main_sheets ? report.main_sheets.ids : [];
  return {
    title: blob.title,
    summary: blob.summary,
    analysed: blob.analysed,
    reason: blob.reason,
    report,
    arrays,
    sheets,
    relations,
    main,
    componentCount: report.base_complex ? report.base_complex.components : 0,
    relation(i, j) {
      if (i === j) return null;
      const a = Math.min(i, j), b = Math.max(i, j);
      return relationOf.get(a * n + b) || null;
    },
    isMain(i) { return main.includes(i); },
  };
}

// Components in both sheets, increasing.
export function sharedComponents(model, i, j) {
  const b = new Set(model.sheets[j].components);
  return model.sheets[i].components.filter((c) => b.has(c));
}

// Components covered by a set of sheets, increasing.
export function coveredComponents(model, ids) {
  const s = new Set();
  for (const i of ids) for (const c of model.sheets[i].components) s.add(c);
  return [...s].sort((a, b) => a - b);
}
