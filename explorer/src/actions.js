import { FEATURE_KINDS, featureLists } from './constraints.js';

// What the controls do (and what window.hexproofExplorer.select does): each action checks its
// argument against the data and changes the state once.
export function makeActions(store) {
  const { model } = store;
  const checkSheet = (i) => {
    if (!Number.isInteger(i) || i < 0 || i >= model.sheets.length) throw new RangeError(`no sheet ${i}`);
  };
  // Choosing sheets to look at turns the sheets layer on (it starts off on octree meshes).
  const sheetsOn = () => ({ layers: { ...store.get().layers, sheets: true } });
  return {
    select(arg) {
      if (!arg || arg.none) return store.update({ selected: { kind: 'none', ids: [] } });
      if (arg.sheet !== undefined) {
        checkSheet(arg.sheet);
        return store.update({ selected: { kind: 'sheet', ids: [arg.sheet] }, ...sheetsOn() });
      }
      if (arg.matrix !== undefined) {
        const [i, j] = arg.matrix;
        checkSheet(i);
        checkSheet(j);
        return store.update({ selected: { kind: 'matrix', ids: [i, j] }, ...sheetsOn() });
      }
      if (arg.sheets !== undefined) {
        arg.sheets.forEach(checkSheet);
        return store.update({ selected: { kind: 'candidate', ids: [...arg.sheets] }, ...sheetsOn() });
      }
      for (const kind of FEATURE_KINDS) {
        if (arg[kind] === undefined) continue;
        const k = arg[kind];
        if (!Number.isInteger(k) || k < 0 || k >= featureLists(model)[kind].length) throw new RangeError(`no feature ${kind} ${k}`);
        return store.update({ selected: { kind, ids: [k] } });
      }
      if (arg.edge !== undefined) {
        const n = model.arrays.fine_edge_ids ? model.arrays.fine_edge_ids.length : 0;
        if (!Number.isInteger(arg.edge) || arg.edge < 0 || arg.edge >= n) throw new RangeError(`no boundary edge ${arg.edge}`);
        return store.update({ selected: { kind: 'edge', ids: [arg.edge] } });
      }
      if (arg.check !== undefined) return store.update({ selected: { kind: 'check', ids: [arg.check] } });
      throw new TypeError('select({sheet: i} | {matrix: [i, j]} | {sheets: [...]} | {check: k} | {surface|curve|vertex: k} | {edge: k} | {none: true})');
    },
    setMainOnly(on) {
      store.update({ mainOnly: !!on, matrixMode: on ? 'main' : 'all', mainStep: null,
        selected: { kind: 'none', ids: [] }, ...(on ? sheetsOn() : {}) });
    },
    // k main sheets shown (0..count), or null to leave the step-through.
    stepMain(k) {
      if (k !== null && (!Number.isInteger(k) || k < 0 || k > model.main.length)) throw new RangeError(`no step ${k}`);
      store.update({ mainStep: k, selected: { kind: 'none', ids: [] }, ...(k !== null ? sheetsOn() : {}) });
    },
    setMatrixMode(mode) { store.update({ matrixMode: mode }); },
    setLayer(name, on) { store.update({ layers: { ...store.get().layers, [name]: on } }); },
    set(patch) { store.update(patch); },
  };
}
