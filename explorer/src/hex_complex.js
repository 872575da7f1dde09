// When the base complex is the mesh itself (every component one hex, every link one edge: fine
// octree meshes), the page gets each component's 8 corners (`component_corners`) instead of the
// links' chains and the dual surfaces' vertices and polygons, and rebuilds those here exactly as
// reference/export/explorer_hex_complex.cpp does (hexproof sends the corners only when that gives
// back the analysis's arrays): links numbered by their ends' sorted pair, sheets the classes of
// links parallel in a hex numbered by their smallest link, each sheet's polygons its (hex, axis)
// pairs in order, each polygon from its smallest link towards the smaller neighbour.

// Each axis's 4 local edges in cyclic order (reference/mesh/reference_cell.h: consecutive edges
// share a face), as vertex pairs of the hex.
const EDGES = [[0, 1], [3, 2], [4, 5], [7, 6], [0, 3], [1, 2], [4, 7], [5, 6], [0, 4], [1, 5], [2, 6], [3, 7]];
const CYCLES = [[0, 1, 3, 2], [4, 5, 7, 6], [8, 9, 10, 11]];

// The link of each of the hexes' 12 local edges: the rank of its sorted end pair among all pairs.
function edgeLinks(corners, linkCount) {
  const hexes = corners.length / 8, n = 12 * hexes;
  let points = 0;
  for (let i = 0; i < corners.length; ++i) points = Math.max(points, corners[i] + 1);
  const keys = new Float64Array(n);
  for (let h = 0; h < hexes; ++h) {
    for (let e = 0; e < 12; ++e) {
      const a = corners[8 * h + EDGES[e][0]], b = corners[8 * h + EDGES[e][1]];
      keys[12 * h + e] = Math.min(a, b) * points + Math.max(a, b);
    }
  }
  const sorted = keys.slice().sort();
  const unique = new Float64Array(linkCount);
  let m = 0;
  for (let i = 0; i < n; ++i) if (i === 0 || sorted[i] !== sorted[i - 1]) unique[m++] = sorted[i];
  if (m !== linkCount) throw new Error(`component corners give ${m} links, the report ${linkCount}`);
  const link = new Uint32Array(n), ends = new Uint32Array(2 * linkCount);
  for (let i = 0; i < n; ++i) {
    let lo = 0, hi = m - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (unique[mid] < keys[i]) lo = mid + 1; else hi = mid;
    }
    link[i] = lo;
    ends[2 * lo] = Math.floor(keys[i] / points);
    ends[2 * lo + 1] = keys[i] - ends[2 * lo] * points;
  }
  return { link, ends };
}

export function hexComplex(corners, linkCount) {
  const hexes = corners.length / 8;
  const { link, ends } = edgeLinks(corners, linkCount);
  // Classes of parallel links; the smaller root wins, so each root is its class's smallest link.
  const parent = Uint32Array.from({ length: linkCount }, (_, i) => i);
  const root = (x) => {
    while (parent[x] !== x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (let h = 0; h < hexes; ++h) {
    for (const cycle of CYCLES) {
      for (let k = 1; k < 4; ++k) {
        const x = root(link[12 * h + cycle[0]]), y = root(link[12 * h + cycle[k]]);
        parent[Math.max(x, y)] = Math.min(x, y);
      }
    }
  }
  const sheetOf = new Uint32Array(linkCount), number = new Uint32Array(linkCount).fill(0xffffffff);
  let sheets = 0;
  for (let l = 0; l < linkCount; ++l) {
    const r = root(l);
    if (number[r] === 0xffffffff) number[r] = sheets++;
    sheetOf[l] = number[r];
  }
  // Each sheet's links increasing, sheet after sheet: the dual vertices.
  const vertexStart = new Uint32Array(sheets + 1);
  for (let l = 0; l < linkCount; ++l) vertexStart[sheetOf[l] + 1] += 1;
  for (let s = 0; s < sheets; ++s) vertexStart[s + 1] += vertexStart[s];
  const vertexLink = new Uint32Array(linkCount), vertexOf = new Uint32Array(linkCount), fill = vertexStart.slice(0, sheets);
  for (let l = 0; l < linkCount; ++l) {
    vertexOf[l] = fill[sheetOf[l]]++;
    vertexLink[vertexOf[l]] = l;
  }
  // The (hex, axis) polygons grouped by sheet, in (hex, axis) order within each.
  const sheetFaces = new Uint32Array(sheets + 1);
  for (let h = 0; h < hexes; ++h) for (const cycle of CYCLES) sheetFaces[sheetOf[link[12 * h + cycle[0]]] + 1] += 1;
  for (let s = 0; s < sheets; ++s) sheetFaces[s + 1] += sheetFaces[s];
  const faces = sheetFaces[sheets];
  const faceOffsets = Uint32Array.from({ length: faces + 1 }, (_, f) => 4 * f);
  const facePoints = new Uint32Array(4 * faces), faceComponent = new Uint32Array(faces);
  const faceFill = sheetFaces.slice(0, sheets), ring = [0, 0, 0, 0];
  for (let h = 0; h < hexes; ++h) {
    for (const cycle of CYCLES) {
      for (let k = 0; k < 4; ++k) ring[k] = link[12 * h + cycle[k]];
      let first = 0;
      for (let k = 1; k < 4; ++k) if (ring[k] < ring[first]) first = k;
      const step = ring[(first + 1) % 4] < ring[(first + 3) % 4] ? 1 : 3;
      const f = faceFill[sheetOf[ring[0]]]++;
      faceComponent[f] = h;
      for (let k = 0; k < 4; ++k) facePoints[4 * f + k] = vertexOf[ring[(first + k * step) % 4]];
    }
  }
  return { link_vertices: ends, dual_vertex_link: vertexLink, dual_closed_points: new Uint32Array(0),
    dual_face_offsets: faceOffsets, dual_face_points: facePoints, dual_face_component: faceComponent,
    sheet_dual_faces: sheetFaces };
}
