// The 3D view: boundary surface, singular curves and vertices, base-complex links and corners,
// one dual surface per sheet with its chord skeletons, and the failed checks' elements. It
// reads the state on every change and draws on demand (no animation loop).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { visibleSheets } from './state.js';
import { FEATURE_KINDS } from './constraints.js';
import { coveredComponents, sharedComponents } from './data.js';
import { BOUNDARY, CHECK, CORNER, HIGHLIGHT, LINK, idColor, valenceColor } from './colors.js';
import { bounds, dots, fanTriangles, fatLines, groupedSegments, polylineSegments, quadEdges,
  quadTriangles } from './geometry.js';

const AXES = { x: 0, y: 1, z: 2 };

export function createScene(container, store) {
  const { model } = store;
  const A = model.arrays;
  // Multisampling costs most on software rasterizers; fine structures do without it.
  const primitives = A.boundary_quads.length / 4 + (A.link_offsets ? A.link_offsets[A.link_offsets.length - 1] : 0)
    + model.count('dual_face_component');
  const renderer = new THREE.WebGLRenderer({ antialias: primitives < 60000, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.localClippingEnabled = true;
  renderer.setClearColor(0xffffff);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  const { box, center, radius } = bounds(A.points);
  const camera = new THREE.PerspectiveCamera(35, 1, radius / 100, radius * 100);
  const controls = new OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.AmbientLight(0xffffff, 1.6));
  const headlight = new THREE.DirectionalLight(0xffffff, 1.8);
  camera.add(headlight);
  scene.add(camera);
  const clipPlane = new THREE.Plane(new THREE.Vector3(-1, 0, 0), 0);
  const clipping = [];  // shared by every material: filled when a clip axis is chosen
  const lineMaterials = [];

  // --- boundary surface and its quad edges -------------------------------------------------
  const boundaryTris = quadTriangles(A.points, A.boundary_quads);
  const boundaryFaceComponent = A.boundary_face_component;
  const boundaryGeometry = new THREE.BufferGeometry();
  boundaryGeometry.setAttribute('position', new THREE.BufferAttribute(boundaryTris.pos.slice(), 3));
  // RGBA per vertex: highlighted components are drawn less transparent than the rest.
  boundaryGeometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array((boundaryTris.pos.length / 3) * 4), 4));
  boundaryGeometry.computeVertexNormals();
  const boundary = new THREE.Mesh(boundaryGeometry, new THREE.MeshLambertMaterial({ vertexColors: true,
    transparent: true, depthWrite: false, side: THREE.DoubleSide, clippingPlanes: clipping }));
  boundary.renderOrder = 2;
  scene.add(boundary);
  const wire = new THREE.LineSegments(
    new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(quadEdges(A.points, A.boundary_quads), 3)),
    new THREE.LineBasicMaterial({ color: 0x7d8794, transparent: true, opacity: 0.35, clippingPlanes: clipping }));
  scene.add(wire);

  // --- structure ---------------------------------------------------------------------------
  const groups = {};
  if (model.analysed) {
    const curves = groupedSegments(A.points, A.curve_offsets, A.curve_edges, (c) => valenceColor(A.curve_valence[c]));
    groups.curves = addLines(curves.pos, { col: curves.col }, 1.4);
    groups.singular = dots(A.points, A.singular_vertices, 1, 0xd62728, clipping);
    scene.add(groups.singular);
  }
  // Links and corners (off at first on octree meshes) are built the first time they are shown.
  function buildStructure(L) {
    if (!model.analysed) return;
    if (L.links && !groups.links) {
      const links = groupedSegments(A.points, A.link_offsets, A.link_edges, () => LINK);
      groups.links = addLines(links.pos, { col: links.col }, 1.0);
    }
    if (L.corners && !groups.corners) {
      groups.corners = dots(A.points, A.corners, 1, CORNER, clipping);
      scene.add(groups.corners);
    }
  }
  const sheetMeshes = [];  // the sheets' meshes built so far, in the order they were first shown
  const sheetBuilt = model.analysed ? model.sheets.map(() => null) : [];
  const chordsOf = model.analysed ? buildChords() : null;
  const chordsBuilt = new Set();  // sheets whose chord lines exist
  const checkDots = buildCheckDots();

  function addLines(pos, opts, widthScale) {
    const lines = fatLines(pos, { ...opts, clipping });
    lines.userData.widthScale = widthScale;
    lines.material.linewidth = store.get().lineWidth * widthScale;
    lines.material.resolution.set(Math.max(container.clientWidth, 1), Math.max(container.clientHeight, 1));
    lineMaterials.push(lines);
    scene.add(lines);
    return lines;
  }

  // One mesh per sheet's dual surface, built the first time the sheet is shown (an octree
  // mesh has hundreds of sheets; its first frame shows none of them, see state.js).
  function sheetMesh(s) {
    if (sheetBuilt[s]) return sheetBuilt[s];
    const t = fanTriangles(A.dual_points, A.dual_face_offsets, A.dual_face_points,
      A.sheet_dual_faces[s], A.sheet_dual_faces[s + 1]);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(t.pos.slice(), 3));
    g.computeVertexNormals();
    const mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: idColor(s), side: THREE.DoubleSide,
      transparent: true, clippingPlanes: clipping, polygonOffset: true, polygonOffsetFactor: 1 }));
    mesh.userData = { sheet: s, base: t.pos, poly: t.poly, placed: 0 };
    mesh.renderOrder = 1;
    sheetBuilt[s] = mesh;
    sheetMeshes.push(mesh);
    scene.add(mesh);
    return mesh;
  }

  // Per sheet: its chords (thin, dark) and its main chords (thick, red), built the first time
  // the sheet is shown with the chords layer on (fine base complexes have hundreds of thousands
  // of skeleton points; the first frame does not wait for them).
  // The lines by sheet are sorted out at the first call (the first frame may come before the
  // chord arrays are decoded, data.js).
  function buildChords() {
    let bySheet = null;
    const built = model.sheets.map(() => null);
    return (s) => {
      if (built[s]) return built[s];
      if (!bySheet) {
        bySheet = model.sheets.map(() => ({ main: [], other: [] }));
        for (let l = 0; l < A.chord_line_sheet.length; ++l) {
          bySheet[A.chord_line_sheet[l]][A.chord_line_main[l] ? 'main' : 'other'].push(l);
        }
      }
      const { main, other } = bySheet[s];
      const seg = (lines) => polylineSegments(A.chord_points, A.chord_line_offsets, A.chord_line_points, lines);
      built[s] = {
        main: main.length ? addLines(seg(main), { color: 0xc1121f }, 1.6) : null,
        other: other.length ? addLines(seg(other), { color: 0x3a3f47 }, 0.8) : null,
      };
      return built[s];
    };
  }

  function buildCheckDots() {
    const pts = A.check_points;
    if (!pts || pts.length === 0) return null;
    const mesh = dots(pts, null, 14, 0xffffff, clipping);
    mesh.material.depthTest = false;
    mesh.renderOrder = 5;
    scene.add(mesh);
    return mesh;
  }

  // --- state -> scene ----------------------------------------------------------------------
  function highlightedComponents(state) {
    const sel = state.selected;
    if (FEATURE_KINDS.includes(sel.kind) || sel.kind === 'edge') return [];
    if (sel.kind === 'matrix' && sel.ids[0] !== sel.ids[1]) return sharedComponents(model, sel.ids[0], sel.ids[1]);
    if (sel.kind === 'sheet' || sel.kind === 'matrix' || sel.kind === 'candidate') return coveredComponents(model, sel.ids);
    if (state.mainStep !== null) return coveredComponents(model, model.main.slice(0, state.mainStep));
    return [];
  }

  let litComponents = [];
  let litFeature = { faces: 0, sheets: [] };  // the selected feature surface's faces drawn lit
  function colourBoundary(state) {
    litComponents = highlightedComponents(state);
    const lit = new Set(litComponents);
    const surface = state.selected.kind === 'surface' && A.feature_face_surface ? state.selected.ids[0] : -1;
    const litSheets = new Set();
    litFeature = { faces: 0, sheets: [] };
    const colors = boundaryGeometry.getAttribute('color');
    const c = new THREE.Color();
    for (let q = 0; q < boundaryFaceComponent.length; ++q) {
      const comp = boundaryFaceComponent[q];
      let alpha = state.boundaryOpacity;
      if (surface >= 0 && A.feature_face_surface[q] === surface) {
        // A feature surface's faces in the colours of the fine sheets that capture them.
        c.copy(idColor(A.feature_face_sheet[q]));
        alpha = Math.max(alpha, 0.75);
        litFeature.faces += 1;
        litSheets.add(A.feature_face_sheet[q]);
      } else if (lit.has(comp)) {
        c.copy(HIGHLIGHT);
        alpha = Math.max(alpha, state.highlightOpacity);
      } else if (state.layers.components && comp !== 0xffffffff) c.copy(idColor(comp)).lerp(BOUNDARY, 0.35);
      else c.copy(BOUNDARY);
      for (let k = 0; k < 6; ++k) colors.setXYZW(6 * q + k, c.r, c.g, c.b, alpha);
    }
    colors.needsUpdate = true;
    litFeature.sheets = [...litSheets].sort((a, b) => a - b);
  }

  // Exploded view: every piece moves away from the centre along its component's centroid.
  function offsetsFor(explode) {
    const cc = A.component_centroids;
    if (!cc || explode === 0) return null;
    const off = new Float32Array(cc.length);
    for (let c = 0; c < cc.length; c += 3) {
      off[c] = (cc[c] - center.x) * explode;
      off[c + 1] = (cc[c + 1] - center.y) * explode;
      off[c + 2] = (cc[c + 2] - center.z) * explode;
    }
    return off;
  }
  function place(attr, base, componentOfVertex, off) {
    for (let v = 0; v < base.length / 3; ++v) {
      const c = off ? 3 * componentOfVertex(v) : -1;
      const ok = c >= 0 && c < (off ? off.length : 0);
      attr.setXYZ(v, base[3 * v] + (ok ? off[c] : 0), base[3 * v + 1] + (ok ? off[c + 1] : 0),
        base[3 * v + 2] + (ok ? off[c + 2] : 0));
    }
    attr.needsUpdate = true;
  }
  // Exploded links and corners: each component's own copy, moved with it (built per amount).
  const exploded = { links: null, corners: null };
  function explodeStructure(off, state) {
    for (const k of ['links', 'corners']) {
      if (!exploded[k]) continue;
      scene.remove(exploded[k]);
      const at = lineMaterials.indexOf(exploded[k]);
      if (at >= 0) lineMaterials.splice(at, 1);
      exploded[k].geometry.dispose();
      exploded[k].material.dispose();
      exploded[k] = null;
    }
    if (!off || !A.component_links || !(state.layers.links || state.layers.corners)) return;
    const seg = [], ends = [];
    const P = A.points;
    for (let c = 0; c + 1 < A.component_link_offsets.length; ++c) {
      const [dx, dy, dz] = [off[3 * c], off[3 * c + 1], off[3 * c + 2]];
      const corners = new Set();
      for (let i = A.component_link_offsets[c]; i < A.component_link_offsets[c + 1]; ++i) {
        const l = A.component_links[i];
        for (let e = A.link_offsets[l]; e < A.link_offsets[l + 1]; ++e) {
          for (const v of [A.link_edges[2 * e], A.link_edges[2 * e + 1]]) seg.push(P[3 * v] + dx, P[3 * v + 1] + dy, P[3 * v + 2] + dz);
        }
        for (const v of [A.link_ends[2 * l], A.link_ends[2 * l + 1]]) if (v !== 0xffffffff) corners.add(v);
      }
      for (const v of corners) ends.push(P[3 * v] + dx, P[3 * v + 1] + dy, P[3 * v + 2] + dz);
    }
    if (seg.length) exploded.links = addLines(new Float32Array(seg), { color: LINK.getHex() }, 1.0);
    exploded.corners = dots(new Float32Array(ends), null, 2 * state.lineWidth + 3, CORNER, clipping);
    scene.add(exploded.corners);
  }

  let placedExplode = 0;
  let placedLayers = '';
  function explode(amount, state) {
    const layerKey = `${state.layers.links}${state.layers.corners}`;
    if (amount === placedExplode && layerKey === placedLayers) return;
    const moved = amount !== placedExplode;
    placedExplode = amount;
    placedLayers = layerKey;
    const off = offsetsFor(amount);
    explodeStructure(off, state);
    if (!moved) return;
    place(boundaryGeometry.getAttribute('position'), boundaryTris.pos, (v) => boundaryFaceComponent[boundaryTris.poly[v]], off);
    boundaryGeometry.computeBoundingSphere();
  }
  // Sheet meshes are moved when first built after an explode, or when the amount changes.
  function explodeSheets(amount) {
    const off = offsetsFor(amount);
    for (const m of sheetMeshes) {
      if (m.userData.placed === amount) continue;
      m.userData.placed = amount;
      place(m.geometry.getAttribute('position'), m.userData.base, (v) => A.dual_face_component[m.userData.poly[v]], off);
      m.geometry.computeBoundingSphere();
    }
  }

  function setClip(clip) {
    clipping.length = 0;
    if (clip.axis === 'none') return;
    const axis = AXES[clip.axis];
    const lo = box.min.getComponent(axis), hi = box.max.getComponent(axis);
    clipPlane.normal.set(0, 0, 0).setComponent(axis, -1);
    clipPlane.constant = lo + (hi - lo) * clip.at;
    clipping.push(clipPlane);
  }

  let litMarkers = 0;  // markers of the selected check (drawn, in the strong colour)
  let litDots = null;  // those markers drawn over the others
  function apply(state) {
    const L = state.layers;
    const shown = new Set(L.sheets ? visibleSheets(state, model) : []);
    boundary.visible = L.boundary;
    // Curves and singular vertices stay where they are: hidden while exploded; links and corners
    // are replaced by each component's moved copy.
    const structure = state.explode === 0;
    buildStructure(L);
    wire.visible = L.wire && structure;  // the quads' edges stay in place too
    for (const k of ['curves', 'links', 'singular', 'corners']) if (groups[k]) groups[k].visible = L[k] && structure;
    for (const s of shown) sheetMesh(s);
    for (const m of sheetMeshes) {
      m.visible = shown.has(m.userData.sheet);
      m.material.opacity = state.sheetOpacity;
      m.material.depthWrite = state.sheetOpacity > 0.95;
    }
    if (chordsOf && L.chords && structure) for (const s of shown) chordsBuilt.add(s);
    for (const s of chordsBuilt) {
      const c = chordsOf(s);
      for (const l of [c.main, c.other]) if (l) l.visible = L.chords && shown.has(s) && structure;
    }
    if (checkDots) {
      checkDots.visible = L.checks;
      const sel = state.selected.kind === 'check' ? state.selected.ids[0] : -1;
      const colors = checkDots.geometry.getAttribute('color');
      const faint = new THREE.Color(0xf2b5c8);
      litMarkers = 0;
      for (let i = 0; i < A.check_point_check.length; ++i) {
        const on = A.check_point_check[i] === sel;
        litMarkers += on && L.checks ? 1 : 0;
        const c = sel < 0 || on ? CHECK : faint;
        for (let k = 0; k < 4; ++k) colors.setXYZ(4 * i + k, c.r, c.g, c.b);
      }
      colors.needsUpdate = true;
      // The selected check's markers again on top: another check may list the same elements.
      if (litDots) {
        scene.remove(litDots);
        litDots.geometry.dispose();
        litDots.material.dispose();
        litDots = null;
      }
      if (sel >= 0 && L.checks) {
        const pts = [];
        for (let i = 0; i < A.check_point_check.length; ++i) {
          if (A.check_point_check[i] === sel) pts.push(A.check_points[3 * i], A.check_points[3 * i + 1], A.check_points[3 * i + 2]);
        }
        litDots = dots(new Float32Array(pts), null, 14, CHECK, clipping);
        litDots.material.depthTest = false;
        litDots.renderOrder = 6;
        scene.add(litDots);
      }
    }
    for (const l of lineMaterials) l.material.linewidth = state.lineWidth * l.userData.widthScale;
    // Dots grow with the line width: corners a little wider than the links they end.
    if (groups.corners) groups.corners.material.size = 2 * state.lineWidth + 3;
    if (groups.singular) groups.singular.material.size = 2 * state.lineWidth + 6;
    colourBoundary(state);
    explode(state.explode, state);
    explodeSheets(state.explode);
    if (exploded.links) exploded.links.visible = L.links;
    if (exploded.corners) {
      exploded.corners.visible = L.corners;
      exploded.corners.material.size = 2 * state.lineWidth + 3;
    }
    setClip(state.clip);
    render();
  }

  // --- camera, size, picking ---------------------------------------------------------------
  // `space` > 1 leaves more room around the mesh (the tour's small meshes); kept for later fits.
  let room = 1;
  function fit(space = room) {
    room = space;
    const dir = new THREE.Vector3(1, 0.8, 1.3).normalize();
    // The bounding sphere fills the narrower of the two fields of view.
    const half = THREE.MathUtils.degToRad(camera.fov / 2);
    const narrow = Math.min(half, Math.atan(Math.tan(half) * camera.aspect));
    const dist = (radius / Math.sin(narrow)) * 0.8 * room;
    camera.position.copy(center).addScaledVector(dir, dist);
    controls.target.copy(center);
    camera.near = dist / 100;
    camera.far = dist * 10;
    camera.updateProjectionMatrix();
    controls.update();
    render();
  }

  function resize() {
    const w = Math.max(container.clientWidth, 1), h = Math.max(container.clientHeight, 1);
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    for (const l of lineMaterials) l.material.resolution.set(w, h);
    render();
  }

  // Draws at most once per animation frame however many changes arrive before it.
  let frames = 0;
  let pending = false;
  const drawn = [];  // resolved after the next frame is drawn
  function render() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      renderer.render(scene, camera);
      frames += 1;
      drawn.splice(0).forEach((f) => f());
    });
  }
  const nextFrame = () => new Promise((resolve) => { drawn.push(resolve); render(); });

  // A click (not a drag) on a shown sheet selects it.
  const ray = new THREE.Raycaster();
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    const r = renderer.domElement.getBoundingClientRect();
    pick(e.clientX - r.left, e.clientY - r.top);
  });
  // A click at (x, y) pixels of the canvas: a shown sheet there is selected, else the boundary
  // quad hit (two triangles per quad) goes to the boundary picker.
  function pick(x, y) {
    const r = renderer.domElement.getBoundingClientRect();
    ray.setFromCamera(new THREE.Vector2((x / r.width) * 2 - 1, -(y / r.height) * 2 + 1), camera);
    const kept = (hits) => hits.filter((h) => clipping.every((p) => p.distanceToPoint(h.point) >= 0));
    const hits = kept(ray.intersectObjects(sheetMeshes.filter((m) => m.visible), false));
    if (hits.length) {
      store.actions.select({ sheet: hits[0].object.userData.sheet });
      return;
    }
    const onBoundary = boundary.visible && boundaryPick ? kept(ray.intersectObject(boundary, false)) : [];
    if (onBoundary.length) boundaryPick(Math.floor(onBoundary[0].faceIndex / 2), onBoundary[0].point);
  }
  let boundaryPick = null;

  controls.addEventListener('change', render);
  new ResizeObserver(resize).observe(container);
  resize();
  fit();
  store.subscribe(apply);
  apply(store.get());

  return {
    canvas: renderer.domElement,
    fit,
    frames: () => frames,
    nextFrame,
    shownSheets: () => sheetMeshes.filter((m) => m.visible).map((m) => m.userData.sheet).sort((a, b) => a - b),
    litComponents: () => [...litComponents],
    // Extra objects (the tour's fine sheets, the constraints view), clipped like the rest.
    add(object) { scene.add(object); render(); },
    addLines,
    onBoundaryPick(f) { boundaryPick = f; },
    click: pick,
    remove(object) {
      scene.remove(object);
      const at = lineMaterials.indexOf(object);
      if (at >= 0) lineMaterials.splice(at, 1);
      object.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
      render();
    },
    render,
    // The exploded copies drawn: link segments and corner dots (0 when not exploded).
    explodedCounts: () => ({
      linkSegments: exploded.links && exploded.links.visible ? exploded.links.userData.segments : 0,
      corners: exploded.corners && exploded.corners.visible ? exploded.corners.userData.dots : 0,
    }),
    litFeatureFaces: () => ({ faces: litFeature.faces, sheets: [...litFeature.sheets] }),
    clipping,
    litCheckMarkers: () => litMarkers,
  };
}
