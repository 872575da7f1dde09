// The page's data: the JSON blob hexproof wrote into the page, its typed arrays decoded, and
// the lookups the views share (sheet list, relations by pair, main sheets).

// The payload is base64 of gzip(meta length u32, meta JSON, padding to 4, the arrays' bytes).
async function unpack(text) {
  const raw = atob(text.trim());
  const packed = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; ++i) packed[i] = raw.charCodeAt(i);
  const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('gzip'));
  const buffer = await new Response(stream).arrayBuffer();
  const n = new DataView(buffer).getUint32(0, true);
  const meta = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, n)));
  const base = Math.ceil((4 + n) / 4) * 4;
  const arrays = {};
  for (const [name, { type, count, offset }] of Object.entries(meta.arrays)) {
    const at = base + offset;
    if (type === 'u8') arrays[name] = new Uint8Array(buffer, at, count);
    else if (type === 'u32') arrays[name] = new Uint32Array(buffer, at, count);
    else if (type === 'f32') arrays[name] = new Float32Array(buffer, at, count);
    else throw new Error(`unknown array type ${type}`);
  }
  return { blob: meta, arrays };
}

export async function loadData(doc = document) {
  const { blob, arrays } = await unpack(doc.getElementById('hexproof-data').textContent);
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
    tour: blob.tour || null,  // only on pages of `hexproof tour`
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
