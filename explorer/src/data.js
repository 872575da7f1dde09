// The page's data: the JSON blob hexproof wrote into the page, its typed arrays decoded, and
// the lookups the views share (sheet list, relations by pair, main sheets).

import { hexComplex } from './hex_complex.js';

// The payload is base64 of gzip(meta length u32, meta JSON, padding to 4, the arrays' bytes).
// 4-byte arrays are stored byte plane by byte plane (only the low `planes` that are not all zero); `delta` ones as differences,
// `zigzag` ones as zigzagged signed differences, `quantized`
// ones (points) as zigzag differences of coordinates quantized to meta.frame (docs/explorer.md).
function decodeArray(buffer, at, entry, frame) {
  const { type, count, encoding, planes } = entry;
  if (type === 'u8') return new Uint8Array(buffer, at, count);
  const bytes = new Uint8Array(buffer, at, planes * count);
  const words = new Uint32Array(count);
  for (let b = 0; b < planes; ++b) {
    const plane = bytes.subarray(b * count, (b + 1) * count), shift = 8 * b;
    for (let i = 0; i < count; ++i) words[i] |= plane[i] << shift;
  }
  if (type === 'u32') {
    if (encoding === 'delta') for (let i = 1; i < count; ++i) words[i] = words[i] + words[i - 1];
    // Each value against the one `stride` before (1 unless the meta says).
    if (encoding === 'zigzag') {
      const stride = entry.stride || 1;
      for (let i = 0; i < count; ++i) {
        const u = words[i];
        words[i] = ((i >= stride ? words[i - stride] : 0) + ((u >>> 1) ^ -(u & 1))) >>> 0;
      }
    }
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

// One gzip member of the payload (base64) inflated.
async function inflate(part) {
  const raw = atob(part);
  const packed = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; ++i) packed[i] = raw.charCodeAt(i);
  const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// The payload's pieces (one gzip member each, in base64, separated by newlines) inflate into
// one buffer. The first piece holds the meta and the arrays the first frame draws (on large
// pages; on small ones it is the whole payload): those are decoded at once, the others by
// `rest()`, which inflates the other pieces the first time it is called.
async function unpack(text) {
  const parts = text.trim().split(/\s+/);
  const first = await inflate(parts[0]);
  const n = new DataView(first.buffer, first.byteOffset, first.byteLength).getUint32(0, true);
  const meta = JSON.parse(new TextDecoder().decode(first.subarray(4, 4 + n)));
  const base = Math.ceil((4 + n) / 4) * 4;
  const arrays = {};
  const decodeWithin = (buffer, size) => {
    for (const [name, entry] of Object.entries(meta.arrays)) {
      const end = base + entry.offset + (entry.type === 'u8' ? 1 : entry.planes) * entry.count;
      if (!(name in arrays) && end <= size) arrays[name] = decodeArray(buffer, base + entry.offset, entry, meta.frame);
    }
  };
  decodeWithin(first.buffer, first.byteLength);
  let whole = null;
  const rest = () => {
    whole = whole || Promise.all(parts.slice(1).map(inflate)).then((pieces) => {
      const all = new Uint8Array(pieces.reduce((s, p) => s + p.length, first.length));
      all.set(first);
      let at = first.length;
      for (const p of pieces) { all.set(p, at); at += p.length; }
      decodeWithin(all.buffer, all.length);
    });
    return whole;
  };
  return { blob: meta, arrays, rest };
}

// Each sheet's component and side-patch lists travel as CSR arrays: back into the sheet objects
// (`side_patches`: the first ones, `side_patch_count`: how many).
// (Components only when they are not the dual faces' own, blob.derived.sheet_components_from_dual_faces.)
function restoreSheetLists(sheets, arrays) {
  const lists = [['components', 'sheet_component_offsets', 'sheet_components'],
    ['side_patches', 'sheet_side_patch_offsets', 'sheet_side_patches']];
  for (const [key, offsetsName, idsName] of lists) {
    const offsets = arrays[offsetsName], ids = arrays[idsName];
    if (!offsets) continue;
    sheets.forEach((s, i) => { s[key] = Array.from(ids.subarray(offsets[i], offsets[i + 1])); });
  }
  // Only each sheet's first side patches travel (as many as the panel lists), with the count.
  if (arrays.sheet_side_patch_counts) sheets.forEach((s, i) => { s.side_patch_count = arrays.sheet_side_patch_counts[i]; });
  // Or each sheet's components are those of its dual faces, increasing.
  if (arrays.sheet_components || !arrays.sheet_dual_faces) return;
  sheets.forEach((s, i) => {
    const faces = arrays.dual_face_component.subarray(arrays.sheet_dual_faces[i], arrays.sheet_dual_faces[i + 1]);
    s.components = [...new Set(faces)].sort((a, b) => a - b);
  });
}

// Links travel as vertex chains (link l's edge k joins chain entries offsets[l] + l + k and the
// next one): back into one vertex pair per edge, and each link's two corner ends (0xffffffff
// for a closed link).
// (Singular curves travel the same way: curve_vertices over curve_offsets.)
function chainPairs(off, chain) {
  const n = off.length - 1, pairs = new Uint32Array(2 * off[n]);
  for (let l = 0; l < n; ++l) {
    for (let e = off[l]; e < off[l + 1]; ++e) {
      pairs[2 * e] = chain[e + l];
      pairs[2 * e + 1] = chain[e + l + 1];
    }
  }
  return pairs;
}

function linkEdges(A) {
  const n = A.link_closed.length, off = A.link_offsets, chain = A.link_vertices;
  const pairs = chainPairs(off, chain), ends = new Uint32Array(2 * n).fill(0xffffffff);
  for (let l = 0; l < n; ++l) {
    if (A.link_closed[l] || off[l] === off[l + 1]) continue;
    ends[2 * l] = chain[off[l] + l];
    ends[2 * l + 1] = chain[off[l + 1] + l];
  }
  return { pairs, ends };
}

// Where the dual surfaces' vertices are, as the C++ link_point places them: an open link's
// vertex at the arc-length midpoint of the link, a closed link's at the listed link vertex.
function dualPoints(A) {
  const P = A.points, off = A.link_offsets, chain = A.link_vertices, links = A.dual_vertex_link;
  const out = new Float32Array(3 * links.length);
  const dist = (a, b) => Math.hypot(P[3 * a] - P[3 * b], P[3 * a + 1] - P[3 * b + 1], P[3 * a + 2] - P[3 * b + 2]);
  let closed = 0;
  for (let k = 0; k < links.length; ++k) {
    const l = links[k], first = off[l] + l, last = off[l + 1] + l;  // chain entries first..last
    if (A.link_closed[l]) {
      out.set(P.subarray(3 * A.dual_closed_points[closed], 3 * A.dual_closed_points[closed] + 3), 3 * k);
      closed += 1;
      continue;
    }
    let total = 0;
    for (let i = first; i < last; ++i) total += dist(chain[i], chain[i + 1]);
    let run = 0, at = first, t = 0;
    for (let i = first; i < last; ++i) {
      const d = dist(chain[i], chain[i + 1]);
      if (run + d >= total / 2) {
        at = i;
        t = d > 0 ? (total / 2 - run) / d : 0;
        break;
      }
      run += d;
    }
    const a = chain[at], b = chain[Math.min(at + 1, last)];
    for (let x = 0; x < 3; ++x) out[3 * k + x] = P[3 * a + x] + t * (P[3 * b + x] - P[3 * a + x]);
  }
  return out;
}

// The sides of the dual-surface polygons (side i joins corner i and the next corner of its
// polygon), as reference/export/explorer_chord_nodes.cpp numbers them: their ends, and the side
// across a quad from a side, seen from the polygon beyond (the opposite side's one other side
// with the same ends, else the opposite side itself; -1 when the polygon is not a quad).
function polygonSides(A) {
  const F = A.dual_face_offsets, P = A.dual_face_points, n = P.length, nv = A.dual_vertex_link.length;
  const face = new Uint32Array(n);
  for (let f = 0; f + 1 < F.length; ++f) face.fill(f, F[f], F[f + 1]);
  const next = (s) => (s + 1 < F[face[s] + 1] ? s + 1 : F[face[s]]);
  const low = (s) => Math.min(P[s], P[next(s)]), high = (s) => Math.max(P[s], P[next(s)]);
  const lowOffsets = new Uint32Array(nv + 1), bySide = new Uint32Array(n);
  for (let s = 0; s < n; ++s) lowOffsets[low(s) + 1] += 1;
  for (let v = 0; v < nv; ++v) lowOffsets[v + 1] += lowOffsets[v];
  const fill = lowOffsets.slice(0, nv);
  for (let s = 0; s < n; ++s) bySide[fill[low(s)]++] = s;
  const across = (side) => {
    const first = F[face[side]];
    if (F[face[side] + 1] - first !== 4) return -1;
    const opposite = first + ((side - first + 2) % 4), lo = low(opposite), hi = high(opposite);
    let other = -1, others = 0;
    for (let i = lowOffsets[lo]; i < lowOffsets[lo + 1]; ++i) {
      const s = bySide[i];
      if (s !== opposite && high(s) === hi) { other = s; others += 1; }
    }
    return others === 1 ? other : opposite;
  };
  return { ends: (s) => [P[s], P[next(s)]], across };
}

// The chord skeletons' points, as chord_skeletons places them: a 2D link's node at the
// arc-length midpoint of its chain of dual-surface vertices, a hub at the mean of its list.
// Each point goes as a code (explorer_chord_nodes.h): 0 the edge across the quad from the point
// before, 1 the edge of the next `chord_point_sides` entry, 2 the next chain and 3 the next hub
// of `chord_point_offsets`/`chord_point_vertices`.
function chordPoints(A) {
  const D = A.dual_points, off = A.chord_point_offsets, V = A.chord_point_vertices, code = A.chord_point_code;
  const n = code.length, out = new Float32Array(3 * n), sides = polygonSides(A);
  const dist = (a, b) => Math.hypot(D[3 * a] - D[3 * b], D[3 * a + 1] - D[3 * b + 1], D[3 * a + 2] - D[3 * b + 2]);
  const midpoint = (k, chain) => {
    let total = 0;
    for (let i = 0; i + 1 < chain.length; ++i) total += dist(chain[i], chain[i + 1]);
    let run = 0, a = chain[0], b = chain[0], t = 0;
    for (let i = 0; i + 1 < chain.length; ++i) {
      const d = dist(chain[i], chain[i + 1]);
      if (run + d >= total / 2 && d > 0) {
        [a, b, t] = [chain[i], chain[i + 1], (total / 2 - run) / d];
        break;
      }
      run += d;
    }
    for (let x = 0; x < 3; ++x) out[3 * k + x] = D[3 * a + x] + t * (D[3 * b + x] - D[3 * a + x]);
  };
  let at = -1, side = 0, list = 0;
  for (let k = 0; k < n; ++k) {
    if (code[k] <= 1) {
      at = code[k] === 1 ? A.chord_point_sides[side++] : sides.across(at);
      midpoint(k, sides.ends(at));
      continue;
    }
    at = -1;
    const first = off[list], last = off[list + 1];
    list += 1;
    if (last === first) continue;
    if (code[k] === 3) {
      for (let i = first; i < last; ++i) for (let x = 0; x < 3; ++x) out[3 * k + x] += D[3 * V[i] + x] / (last - first);
      continue;
    }
    midpoint(k, V.subarray(first, last));
  }
  return out;
}

// Each component's links (increasing), when the page may take them from the dual faces' corners.
function componentLinks(A, components) {
  const counts = new Uint32Array(components + 1);
  const F = A.dual_face_offsets, comp = A.dual_face_component;
  for (let f = 0; f < comp.length; ++f) counts[comp[f] + 1] += F[f + 1] - F[f];
  for (let c = 0; c < components; ++c) counts[c + 1] += counts[c];
  const fill = counts.slice(0, components), all = new Uint32Array(counts[components]);
  for (let f = 0; f < comp.length; ++f) {
    for (let i = F[f]; i < F[f + 1]; ++i) all[fill[comp[f]]++] = A.dual_vertex_link[A.dual_face_points[i]];
  }
  const offsets = new Uint32Array(components + 1), links = new Uint32Array(all.length);
  let n = 0;
  for (let c = 0; c < components; ++c) {
    const row = all.subarray(counts[c], counts[c + 1]).sort();
    for (let i = 0; i < row.length; ++i) if (i === 0 || row[i] !== row[i - 1]) links[n++] = row[i];
    offsets[c + 1] = n;
  }
  return { offsets, links: links.slice(0, n) };
}

// Each component's anchor for the exploded view: the mean of its links' dual-surface points
// (every link is a vertex of a dual surface: the first one met stands for it).
function linkCentroids(A) {
  const D = A.dual_points, links = A.dual_vertex_link, n = A.component_link_offsets.length - 1;
  const at = new Uint32Array(A.link_closed.length).fill(0xffffffff);
  for (let k = 0; k < links.length; ++k) if (at[links[k]] === 0xffffffff) at[links[k]] = k;
  const out = new Float32Array(3 * n);
  for (let c = 0; c < n; ++c) {
    const first = A.component_link_offsets[c], last = A.component_link_offsets[c + 1];
    for (let i = first; i < last; ++i) {
      const k = at[A.component_links[i]];
      for (let x = 0; x < 3; ++x) out[3 * c + x] += D[3 * k + x] / (last - first);
    }
  }
  return out;
}

// Arrays the page computes from others, each the first time it is read.
function lazy(A, names, make) {
  let made = null;
  for (const name of names) {
    Object.defineProperty(A, name, { enumerable: true, get() { made = made || make(); return made[name]; } });
  }
}

function deriveArrays(A, blob) {
  if (!A.link_vertices) return;
  lazy(A, ['link_edges', 'link_ends'], () => { const { pairs, ends } = linkEdges(A); return { link_edges: pairs, link_ends: ends }; });
  lazy(A, ['dual_points'], () => ({ dual_points: dualPoints(A) }));
  // Each polyline point is sent on its own, in line order: the lines' point ids count up.
  lazy(A, ['chord_points', 'chord_line_points'], () => ({ chord_points: chordPoints(A),
    chord_line_points: Uint32Array.from({ length: A.chord_point_code.length }, (_, i) => i) }));
  if (blob.derived && blob.derived.component_links_from_dual_faces) {
    lazy(A, ['component_link_offsets', 'component_links'], () => {
      const { offsets, links } = componentLinks(A, blob.report.base_complex.components);
      return { component_link_offsets: offsets, component_links: links };
    });
    lazy(A, ['component_centroids'], () => ({ component_centroids: linkCentroids(A) }));
  }
}

// The relations travel as arrays (a, b, kind, I, shared components and side patches) and JSON
// columns (m, p): back into one object per relation, in the keys' order of the JSON report.
// With blob.derived.relation_p_from_side_patches the columns are not sent: p is the shared side
// patches over the two sheets' side-patch counts and m is p, I or (p + 1) I by the kind, the
// same IEEE operations as reference/matrix/complexity_matrix.cpp (hexproof checked that they give
// the report's doubles).
function relationList(relations, A, pDerived) {
  const names = relations.kind_names, columns = relations.columns;
  const n = A.relation_a ? A.relation_a.length : 0, sides = A.sheet_side_patch_counts;
  const pOf = (i) => {
    const denom = sides[A.relation_a[i]] + sides[A.relation_b[i]];
    return denom > 0 ? A.relation_shared_side_patches[i] / denom : 0;
  };
  const mOf = (i, p) => [p, A.relation_I[i], (p + 1) * A.relation_I[i]][A.relation_kind[i]];
  return Array.from({ length: n }, (_, i) => {
    const p = pDerived ? pOf(i) : columns.p[i];
    return { I: A.relation_I[i], a: A.relation_a[i], b: A.relation_b[i], kind: names[A.relation_kind[i]],
      m: pDerived ? mOf(i, p) : columns.m[i], p,
      shared_components: A.relation_shared_components[i], shared_side_patches: A.relation_shared_side_patches[i] };
  });
}

export async function loadData(doc = document) {
  const { blob, arrays, rest } = await unpack(doc.getElementById('hexproof-data').textContent);
  // The singular curves are in the first frame: their edge pairs are rebuilt at once.
  if (arrays.curve_vertices) arrays.curve_edges = chainPairs(arrays.curve_offsets, arrays.curve_vertices);
  const report = blob.report;
  const sheets = report.sheets ? report.sheets.list : [];
  const derived = blob.derived || {};
  // A base complex rebuilt from its components' corners (hex_complex.js): every link is one
  // edge, its offsets and closed flags (the first frame's) are made here, the rest by complete().
  const fromCorners = Boolean(derived.base_complex_from_corners);
  if (fromCorners) {
    const links = report.base_complex.links;
    arrays.link_offsets = Uint32Array.from({ length: links + 1 }, (_, l) => l);
    arrays.link_closed = new Uint8Array(links);
  }
  // The relations are put back with the other arrays, by complete().
  const relations = [];
  const n = sheets.length;
  const relationOf = new Map();  // a * n + b (a < b) -> relation
  const restoreRelations = () => {
    if (!report.relations || !report.relations.columns) return;
    report.relations.list = relationList(report.relations, arrays, Boolean(derived.relation_p_from_side_patches));
    for (const r of report.relations.list) {
      relations.push(r);
      relationOf.set(r.a * n + r.b, r);
    }
  };
  const main = report.main_sheets ? report.main_sheets.ids : [];
  let completed = null;
  return {
    title: blob.title,
    summary: blob.summary,
    analysed: blob.analysed,
    reason: blob.reason,
    tour: blob.tour || null,  // only on pages of `hexproof tour`
    report,
    arrays,  // the first frame's arrays at first, every array once complete() has resolved
    sheets,
    relations,  // filled by complete()
    main,
    componentCount: report.base_complex ? report.base_complex.components : 0,
    // How many of a sheet's side patches travel (sheet.side_patches; sheet.side_patch_count counts them all).
    listedSidePatches: blob.derived ? blob.derived.sheet_side_patches_listed : 0,
    // An array's length (known before it is decoded), 0 when the page has no such array.
    // (The polygons rebuilt from the corners: 3 per hex.)
    count(name) {
      if (fromCorners && name === 'dual_face_component') return 3 * report.base_complex.components;
      return blob.arrays[name] ? blob.arrays[name].count : 0;
    },
    // Every array decoded, the sheets' lists and the derived arrays in place (once).
    complete() {
      completed = completed || rest().then(() => {
        if (fromCorners) Object.assign(arrays, hexComplex(arrays.component_corners, report.base_complex.links));
        restoreSheetLists(sheets, arrays);
        restoreRelations();
        deriveArrays(arrays, blob);
      });
      return completed;
    },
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
