// The explorer's entry point: data, state, views, and the scripting interface
// window.hexproofExplorer (read-only state plus the actions the controls use).
import { loadData, coveredComponents } from './data.js';
import { createState, visibleSheets } from './state.js';
import { makeActions } from './actions.js';
import { createScene } from './scene.js';
import { createMatrix } from './matrix.js';
import { createChecksPanel, createInfoPanel, createMainPanel, createSheetList, createSummary } from './panels.js';
import { createControls, createLegend } from './controls.js';
import { addFineSheets, createTourPanel, drawnFineSheets } from './tour.js';
import { h } from './dom.js';
import { createConstraintScene, createConstraintsPanel } from './constraints.js';
import { createFineDualScene } from './fine_dual.js';

function byId(id) { return document.getElementById(id); }

function header(model) {
  const r = model.report;
  const m = r.mesh;
  byId('title').textContent = model.title;
  byId('verdict').textContent = r.valid ? 'valid' : 'INVALID';
  byId('verdict').className = r.valid ? 'badge ok' : 'badge bad';
  byId('counts').textContent = `${m.vertices} vertices, ${m.hexes} hexes` + (model.analysed
    ? `, ${r.sheets.count} sheets, ${r.main_sheets.count} main` : ` (not analysed: ${model.reason})`);
}

// The feature counts the constraints view lists (the report's `constraints` numbers).
function constraintCounts(model) {
  const c = model.report.constraints;
  if (!c) return null;
  return { surfaces: c.surface_list.length, curves: c.curve_list.length, vertices: c.vertex_list.length,
    satisfied: c.boundary };
}

const timings = {};
function timed(name, f) {
  const t = performance.now();
  const out = f();
  timings[name] = Math.round(performance.now() - t);
  return out;
}

async function main() {
  const t0 = performance.now();
  timings.start = Math.round(t0);  // from navigation start: the page code inflated and run
  const model = await loadData();
  document.body.classList.add('loading');
  const store = createState(model);
  store.actions = makeActions(store);
  // The first frame draws from the first piece of the payload alone when it shows the boundary
  // and the singular structure only (fine base complexes, state.js); otherwise it waits for all.
  const early = store.get().layers;
  if (early.links || early.corners || early.sheets) await model.complete();
  timings.load = Math.round(performance.now() - t0);
  header(model);
  if (!model.analysed) document.body.classList.add('unanalysed');
  const scene = timed('scene', () => createScene(byId('view3d'), store));
  createControls(byId('controls'), store, scene);
  createLegend(byId('legend'), model);
  createChecksPanel(byId('checks'), store);
  createSummary(byId('summary'), store);
  // The 3D view's first frame before the panels: on fine base complexes the matrix alone is
  // tens of thousands of SVG elements, and software WebGL rasterizes that frame meanwhile.
  timed('firstUpdate', () => store.update({}));
  const animationFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  await scene.nextFrame();
  timings.drawn = Math.round(performance.now() - t0);  // drawing commands issued
  await animationFrame();  // the frame drawn is on screen once the next one starts
  timings.firstFrame = Math.round(performance.now());  // from navigation start, the rest from t0
  document.body.dataset.firstFrame = 'true';
  await animationFrame();  // lets watchers of the page see that before the panels are built
  await model.complete();
  timings.complete = Math.round(performance.now() - t0);  // every array decoded
  document.body.classList.remove('loading');
  if (model.analysed) {
    timed('sheetList', () => createSheetList(byId('sheets'), store));
    timed('matrix', () => createMatrix(byId('matrix'), store));
    createInfoPanel(byId('info'), store);
    createMainPanel(byId('main'), store);
    createConstraintsPanel(byId('constraints'), store);
    byId('matrix-mode').addEventListener('change', (e) => store.actions.setMatrixMode(e.target.value));
    store.subscribe((s) => { byId('matrix-mode').value = s.matrixMode; });
  } else {
    byId('sheets').append(h('p', { class: 'muted' }, `No structure: ${model.reason}`));
  }
  const constraintView = createConstraintScene(scene, store);
  const fineDualView = createFineDualScene(scene, store);
  timed('panelsUpdate', () => store.update({}));
  if (model.tour) {
    byId('tour').hidden = false;
    // Small meshes whose insides matter: more room around them, the boundary nearly clear.
    store.actions.set({ boundaryOpacity: 0.1, highlightOpacity: 0.25 });
    scene.fit(1.6);
    addFineSheets(scene, model);
    createTourPanel(byId('tour'), store);
  }

  // What the views show highlighted: the sheets drawn for a selection (a sheet, matrix entry or
  // candidate), the components lit in 3D, and the check whose markers are lit.
  const highlighted = (s) => {
    const check = s.selected.kind === 'check' ? (model.report.checks || [])[s.selected.ids[0]] : null;
    return {
      sheets: ['sheet', 'matrix', 'candidate'].includes(s.selected.kind) ? scene.shownSheets() : [],
      components: scene.litComponents(),
      checks: check ? [check.name] : [],
      checkMarkers: scene.litCheckMarkers(),
      fineSheets: drawnFineSheets(),  // [{sheet, quads}] (tour pages)
      feature: constraintView.highlighted(),  // the constraints view's selection, or null
      fineEdge: fineDualView.highlighted(),  // the clicked boundary edge's fine sheet and chord, or null
    };
  };
  window.hexproofExplorer = Object.freeze({
    state() {
      const s = store.get();
      const step = s.mainStep;
      return JSON.parse(JSON.stringify({
        analysed: model.analysed,
        sheets: model.sheets.length,
        mainSheets: model.main,
        components: model.componentCount,
        selected: s.selected,
        visibleSheets: model.analysed ? visibleSheets(s, model) : [],
        drawnSheets: scene.shownSheets(),
        matrixMode: s.matrixMode,
        mainOnly: s.mainOnly,
        mainStep: step,
        coveredComponents: step === null ? null : coveredComponents(model, model.main.slice(0, step)).length,
        failedChecks: (model.report.failed_checks || []),
        constraints: constraintCounts(model),
        frames: scene.frames(),
        explode: s.explode,
        exploded: scene.explodedCounts(),
        highlighted: highlighted(s),
        tour: model.tour ? { name: model.tour.name, highlight: model.tour.highlight } : null,
      }));
    },
    timings: () => ({ ...timings }),
    select: (arg) => store.actions.select(arg),
    // What a click at canvas pixel (x, y) would select, done as the click does it.
    click: (x, y) => scene.click(x, y),
    setMainOnly: (on) => store.actions.setMainOnly(on),
    stepMain: (k) => store.actions.stepMain(k),
  });
  await scene.nextFrame();
  timings.ready = Math.round(performance.now() - t0);
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  console.error(e);
  document.body.prepend(h('p', { class: 'fatal' }, `The explorer could not start: ${e.message}`));
});
