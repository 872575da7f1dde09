// Typed-array helpers that turn the blob's arrays into three.js geometry: bounds, segments of
// grouped edges, polygons fanned into triangles.
import * as THREE from 'three';
import { FatLineMaterial, fatLineMesh } from './fat_lines.js';
import { DotMaterial, dotMesh } from './round_dots.js';

export function bounds(points) {
  const box = new THREE.Box3();
  const v = new THREE.Vector3();
  for (let i = 0; i < points.length; i += 3) box.expandByPoint(v.set(points[i], points[i + 1], points[i + 2]));
  if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
  const center = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-9);
  return { box, center, radius };
}

// Segment end points (6 floats per segment) of vertex-pair lists, and one colour per segment
// from colorOfGroup(group) over the CSR groups.
export function groupedSegments(points, offsets, pairs, colorOfGroup) {
  const segs = pairs.length / 2;
  const pos = new Float32Array(6 * segs);
  const col = new Float32Array(6 * segs);
  for (let g = 0; g + 1 < offsets.length; ++g) {
    const c = colorOfGroup(g);
    for (let s = offsets[g]; s < offsets[g + 1]; ++s) {
      for (let k = 0; k < 2; ++k) {
        const v = pairs[2 * s + k], at = 6 * s + 3 * k;
        pos[at] = points[3 * v];
        pos[at + 1] = points[3 * v + 1];
        pos[at + 2] = points[3 * v + 2];
        col[at] = c.r;
        col[at + 1] = c.g;
        col[at + 2] = c.b;
      }
    }
  }
  return { pos, col };
}

// Polylines (CSR over point ids) as segments.
export function polylineSegments(points, offsets, ids, lines) {
  const out = [];
  for (const l of lines) {
    for (let k = offsets[l]; k + 1 < offsets[l + 1]; ++k) {
      const a = ids[k], b = ids[k + 1];
      out.push(points[3 * a], points[3 * a + 1], points[3 * a + 2], points[3 * b], points[3 * b + 1], points[3 * b + 2]);
    }
  }
  return new Float32Array(out);
}

// Segments (6 floats each) `width` pixels wide, coloured per end (`col`) or all alike (`color`).
export function fatLines(pos, { col = null, color = null, width = 3, clipping = [] } = {}) {
  const material = new FatLineMaterial({ linewidth: width, vertexColors: !!col, color: color ?? 0xffffff,
    clippingPlanes: clipping });
  return fatLineMesh(pos, col, material);
}

// Fans polygons (CSR offsets over vertex ids) into triangles: positions (9 floats per triangle)
// and, per triangle vertex, the polygon it came from.
export function fanTriangles(points, offsets, ids, first, last) {
  let tris = 0;
  for (let f = first; f < last; ++f) tris += Math.max(offsets[f + 1] - offsets[f] - 2, 0);
  const pos = new Float32Array(9 * tris);
  const poly = new Uint32Array(3 * tris);
  let t = 0;
  for (let f = first; f < last; ++f) {
    const o = offsets[f], n = offsets[f + 1] - o;
    for (let k = 1; k + 1 < n; ++k, ++t) {
      for (let slot = 0; slot < 3; ++slot) {
        const v = ids[slot === 0 ? o : o + k + slot - 1], at = 9 * t + 3 * slot;
        pos[at] = points[3 * v];
        pos[at + 1] = points[3 * v + 1];
        pos[at + 2] = points[3 * v + 2];
        poly[3 * t + slot] = f;
      }
    }
  }
  return { pos, poly };
}

// Quads (4 ids each) as triangles, in the same shape as fanTriangles.
export function quadTriangles(points, quads) {
  const n = quads.length / 4;
  const offsets = new Uint32Array(n + 1);
  for (let q = 0; q <= n; ++q) offsets[q] = 4 * q;
  return fanTriangles(points, offsets, quads, 0, n);
}

// The quads' edges as segments (each shared edge once).
export function quadEdges(points, quads) {
  const seen = new Set();
  const n = points.length / 3;
  const out = [];
  for (let q = 0; q < quads.length; q += 4) {
    for (let k = 0; k < 4; ++k) {
      const a = quads[q + k], b = quads[q + ((k + 1) % 4)];
      const key = a < b ? a * n + b : b * n + a;
      if (seen.has(key)) continue;
      seen.add(key);
      out.push(points[3 * a], points[3 * a + 1], points[3 * a + 2], points[3 * b], points[3 * b + 1], points[3 * b + 2]);
    }
  }
  return new Float32Array(out);
}

// Round dots of `size` pixels at the given points (ids into `points`, or null for every point):
// cheap even for the tens of thousands of corners of an octree mesh (round_dots.js).
export function dots(points, ids, size, color, clipping) {
  const count = ids ? ids.length : points.length / 3;
  const pos = new Float32Array(3 * count);
  for (let i = 0; i < count; ++i) {
    const v = ids ? ids[i] : i;
    pos[3 * i] = points[3 * v];
    pos[3 * i + 1] = points[3 * v + 1];
    pos[3 * i + 2] = points[3 * v + 2];
  }
  return dotMesh(pos, new DotMaterial({ size, color, clippingPlanes: clipping }));
}

// Quads (12 floats each) as a translucent surface with dark edges: a feature surface, a fine sheet.
export function quadSurface(quads, colour, { opacity = 0.65, clipping = [] } = {}) {
  const n = quads.length / 12;
  const pos = new Float32Array(18 * n), edges = new Float32Array(24 * n);
  for (let q = 0; q < n; ++q) {
    const c = (i) => quads.subarray(12 * q + 3 * i, 12 * q + 3 * i + 3);
    [0, 1, 2, 0, 2, 3].forEach((i, t) => pos.set(c(i), 18 * q + 3 * t));
    [0, 1, 1, 2, 2, 3, 3, 0].forEach((i, t) => edges.set(c(i), 24 * q + 3 * t));
  }
  const g = new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.computeVertexNormals();
  const group = new THREE.Group();
  const mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide,
    transparent: true, opacity, depthWrite: false, clippingPlanes: clipping }));
  mesh.renderOrder = 3;
  const lines = new THREE.LineSegments(new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(edges, 3)),
    new THREE.LineBasicMaterial({ color: 0x0b2545, clippingPlanes: clipping }));
  lines.renderOrder = 4;
  group.add(mesh, lines);
  return group;
}
