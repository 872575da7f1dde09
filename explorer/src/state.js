// The one state object: views read it, actions change it through `update`, and every change
// notifies the views once.
export function createState(model) {
  // On fine base complexes (octree meshes) links and corners would hide everything, and the
  // hundreds of sheets cost the first frame most of its time: off at first (built when shown).
  const links = model.analysed ? model.arrays.link_offsets : null;
  const fine = !!links && links[links.length - 1] > 20000;
  const state = {
    selected: { kind: 'none', ids: [] },  // kinds: none, sheet, matrix, candidate, check, surface, curve, vertex, edge
    matrixMode: 'all',                    // all | main
    mainOnly: false,                      // 3D shows the main sheets alone
    mainStep: null,                       // null, or how many main sheets the step-through shows
    layers: { boundary: true, wire: true, curves: true, singular: true, links: !fine, corners: !fine,
      sheets: !fine, chords: false, checks: true, components: false, features: false },
    boundaryOpacity: 0.25,
    highlightOpacity: 0.6,                // of the boundary of highlighted components
    sheetOpacity: 0.8,
    lineWidth: 3,
    explode: 0,
    clip: { axis: 'none', at: 0.5 },
  };
  const listeners = [];
  return {
    model,
    get: () => state,
    update(patch) {
      Object.assign(state, patch);
      for (const f of listeners) f(state);
    },
    subscribe(f) { listeners.push(f); },
  };
}

// The sheets the 3D view shows for a state: the selection wins, then the step-through, then the
// main-sheet toggle, else every sheet.
export function visibleSheets(state, model) {
  const sel = state.selected;
  if (sel.kind === 'sheet' || sel.kind === 'candidate') return [...sel.ids];
  if (sel.kind === 'matrix') return sel.ids[0] === sel.ids[1] ? [sel.ids[0]] : [...sel.ids].sort((a, b) => a - b);
  // A feature of the constraints view is shown with what captures it, and a check with its
  // markers, without the coarse sheets over them.
  if (['surface', 'curve', 'vertex', 'check', 'edge'].includes(sel.kind)) return [];
  if (state.mainStep !== null) return model.main.slice(0, state.mainStep);
  if (state.mainOnly) return [...model.main];
  return model.sheets.map((_, i) => i);
}
