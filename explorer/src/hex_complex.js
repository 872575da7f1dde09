// When the base complex is the mesh itself (every component one hex, every link one edge: fine
// octree meshes), the page gets each component's 8 corners (`component_corners`) instead of the
// links' chains and the dual surfaces' vertices and polygons, and rebuilds those here exactly as
// reference/export/explorer_hex_complex.cpp does (hexproof sends the corners only when that gives
// back the analysis's arrays): links numbered by their ends' sorted pair, sheets the classes of
// links parallel in a hex numbered by their smallest link, each sheet's polygons its (hex, axis)
// pairs in order, each polygon from its smallest link towards the smaller neighbour.

// Each axis's 4 local edges in cyclic order (reference/mesh/reference_cell.h: consecutive edges
// share a face), as vertex pairs of the hex.
// (Flat typed arrays: the loops below run over every hex and stay monomorphic.)
const EDGE_FROM = Int8Array.of(0, 3, 4, 7, 0, 1, 4, 5, 0, 1, 2, 3), EDGE_TO = Int8Array.of(1, 2, 5, 6, 3, 2, 7, 6, 4, 5, 6, 7);
const CYCLES = Int8Array.of(0, 1, 3, 2, 4, 5, 7, 6, 8, 9, 10, 11);  // axis g's edges: CYCLES[4 g .. 4 g + 3]

// The root of x's class, halving the path on the way.
function root(parent, x) {
  while (parent[x] !== x) x = parent[x] = parent[parent[x]];
  return x;
}

// The link of each of the hexes' 12 local edges: the rank of its sorted end pair among all
// pairs, found per lower end (each end's upper ends sorted), with no global sort.
function edgeLinks(corners, linkCount) {
  const hexes = corners.length / 8, n = 12 * hexes;
  let points = 0;
  for (let i = 0; i < corners.length; ++i) points = Math.max(points, corners[i] + 1);
  const low = new Uint32Array(n), high = new Uint32Array(n), start = new Uint32Array(points + 1);
  for (let h = 0; h < hexes; ++h) {
    for (let e = 0; e < 12; ++e) {
      const a = corners[8 * h + EDGE_FROM[e]], b = corners[8 * h + EDGE_TO[e]], i = 12 * h + e;
      low[i] = Math.min(a, b);
      high[i] = Math.max(a, b);
      start[low[i] + 1] += 1;
    }
  }
  for (let v = 0; v < points; ++v) start[v + 1] += start[v];
  const uppers = new Uint32Array(n), fill = start.slice(0, points);
  for (let i = 0; i < n; ++i) uppers[fill[low[i]]++] = high[i];
  // Each lower end's distinct upper ends, increasing, at the front of its row; its first link.
  const distinct = new Uint32Array(points), firstLink = new Uint32Array(points);
  let links = 0;
  for (let v = 0; v < points; ++v) {
    const row = uppers.subarray(start[v], start[v + 1]).sort();
    let k = 0;
    for (let j = 0; j < row.length; ++j) if (j === 0 || row[j] !== row[j - 1]) row[k++] = row[j];
    distinct[v] = k;
    firstLink[v] = links;
    links += k;
  }
  if (links !== linkCount) throw new Error(`component corners give ${links} links, the report ${linkCount}`);
  const link = new Uint32Array(n), ends = new Uint32Array(2 * linkCount);
  for (let i = 0; i < n; ++i) {
    const v = low[i], first = start[v];
    let j = 0;
    while (uppers[first + j] !== high[i]) j += 1;
    link[i] = firstLink[v] + j;
    ends[2 * link[i]] = v;
    ends[2 * link[i] + 1] = high[i];
  }
  return { link, ends };
}

export function hexComplex(corners, linkCount) {
  const hexes = corners.length / 8;
  const { link, ends } = edgeLinks(corners, linkCount);
  // Classes of parallel links; the smaller root wins, so each root is its class's smallest link.
  const parent = new Uint32Array(linkCount);
  for (let l = 0; l < linkCount; ++l) parent[l] = l;
  for (let h = 0; h < hexes; ++h) {
    for (let g = 0; g < 3; ++g) {
      for (let k = 1; k < 4; ++k) {
        const x = root(parent, link[12 * h + CYCLES[4 * g]]), y = root(parent, link[12 * h + CYCLES[4 * g + k]]);
        parent[Math.max(x, y)] = Math.min(x, y);
      }
    }
  }
  const sheetOf = new Uint32Array(linkCount), number = new Uint32Array(linkCount).fill(0xffffffff);
  let sheets = 0;
  for (let l = 0; l < linkCount; ++l) {
    const r = root(parent, l);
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
  for (let h = 0; h < hexes; ++h) for (let g = 0; g < 3; ++g) sheetFaces[sheetOf[link[12 * h + CYCLES[4 * g]]] + 1] += 1;
  for (let s = 0; s < sheets; ++s) sheetFaces[s + 1] += sheetFaces[s];
  const faces = sheetFaces[sheets];
  const faceOffsets = new Uint32Array(faces + 1);
  for (let f = 0; f <= faces; ++f) faceOffsets[f] = 4 * f;
  const facePoints = new Uint32Array(4 * faces), faceComponent = new Uint32Array(faces);
  const faceFill = sheetFaces.slice(0, sheets), ring = new Uint32Array(4);
  for (let h = 0; h < hexes; ++h) {
    for (let g = 0; g < 3; ++g) {
      for (let k = 0; k < 4; ++k) ring[k] = link[12 * h + CYCLES[4 * g + k]];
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
