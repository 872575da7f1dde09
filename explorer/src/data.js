// The page's data: the JSON blob hexproof wrote into the page, its typed arrays decoded, and
// the lookups the views share (sheet list, relations by pair, main sheets).

// The payload is base64 of gzip(meta length u32, meta JSON, padding to 4, the arrays' bytes).
// 4-byte arrays are stored byte plane by byte plane (only the low `planes` that are not all zero); `delta` ones as differences, `quantized`
// ones (points) as zigzag differences of coordinates quantized to meta.frame (docs/explorer.md).
function decodeArray(buffer, at, { type, count, encoding, planes }, frame) {
  if (type === 'u8') return new Uint8Array(buffer, at, count);
  const bytes = new Uint8Array(buffer, at, planes * count);
  const words = new Uint32Array(count);
  for (let b = 0; b < planes; ++b) {
    const plane = bytes.subarray(b * count, (b + 1) * count), shift = 8 * b;
    for (let i = 0; i < count; ++i) words[i] |= plane[i] << shift;
  }
  if (type === 'u32') {
    if (encoding === 'delta') for (let i = 1; i < count; ++i) words[i] = words[i] + words[i - 1];
    return words;
  }
  if (type !== 'f32' || encoding !== 'quantized') throw new Error(`unknown array type ${type} ${encoding}`);
  const out = new Float32Array(count);
  const q = [0, 0, 0];
  for (let i = 0; i < count; ++i) {
    const u = words[i], k = i % 3;
    q[k] += (u >>> 1) ^ -(u & 1);
    out[i] = frame.origin[k] + q[k] * frame.step;
  }
  return out;
}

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
  for (const [name, entry] of Object.entries(meta.arrays)) arrays[name] = decodeArray(buffer, base + entry.offset, entry, meta.frame);
  return { blob: meta, arrays };
}

// Each sheet's component and side-patch lists travel as CSR arrays: back into the sheet objects.
function restoreSheetLists(sheets, arrays) {
  const lists = [['components', 'sheet_component_offsets', 'sheet_components'],
    ['side_patches', 'sheet_side_patch_offsets', 'sheet_side_patches']];
  for (const [key, offsetsName, idsName] of lists) {
    const offsets = arrays[offsetsName], ids = arrays[idsName];
    if (!offsets) continue;
    sheets.forEach((s, i) => { s[key] = Array.from(ids.subarray(offsets[i], offsets[i + 1])); });
  }
}

// Each link's two corner ends (0xffffffff for a closed link): its edge pairs run in walking order.
function linkEnds(A) {
  const n = A.link_closed.length, out = new Uint32Array(2 * n).fill(0xffffffff);
  for (let l = 0; l < n; ++l) {
    const first = A.link_offsets[l], last = A.link_offsets[l + 1];
    if (A.link_closed[l] || first === last) continue;
    out[2 * l] = A.link_edges[2 * first];
    out[2 * l + 1] = A.link_edges[2 * last - 1];
  }
  return out;
}

export async function loadData(doc = document) {
  const { blob, arrays } = await unpack(doc.getElementById('hexproof-data').textContent);
  const report = blob.report;
  const sheets = report.sheets ? report.sheets.list : [];
  restoreSheetLists(sheets, arrays);
  if (arrays.link_closed) arrays.link_ends = linkEnds(arrays);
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
