// The page's entry: wires the form's and the panels' events, restores the inputs (a shared link,
// else localStorage, else the defaults) and plans them. The modules: page.js (shared elements and
// state), form.js (form <-> state), notes.js (derived notes), panels.js (actions and results),
// fields.js + request.js (the request of every action, from the table of request fields).
import { restoreState, stateToHash, hashToState, defaultState, cloneState } from './state.js';
import { api, ApiProblem, showBanner } from './api.js';
import { samplesToCsv, download, SERIES_COLUMNS, compareToCsv, bandsToCsv } from './export.js';
import { $, form, banner, app } from './page.js';
import { writeForm, populatePresets, applyPreset, persist, onEdit } from './form.js';
import {
  editor, initHistory, addLeg, legAction, recordTyped, undo, redo, fillYoyo, barAction, placeHandles, changeUnits, checkMissionStart,
} from './editor.js';
import { updateNotes } from './notes.js';
import { listSaved, saveShown, useSelected, deleteSelected } from './garage.js';
import { keepVariant, clearVariant } from './variant.js';
import { buildBrief, printBrief } from './brief.js';
import { PANELS, plots, groups, run, post, activate, showTabs, afterPlanRender } from './panels.js';
import { wireMissions } from './missions.js';

// ---- wiring -----------------------------------------------------------------------------------

form.addEventListener('input', onEdit);
// A focused input is never left under the sticky action bar (scroll-padding is not honoured by every
// focus scroll): the form, or the page on a phone, scrolls it clear.
// A click's focus is left alone: what was clicked is in view, and scrolling under the pointer between
// the press and the release would lose the click (a checkbox would not toggle).
let pressed = false;
form.addEventListener('pointerdown', () => {
  pressed = true;
  setTimeout(() => { pressed = false; }, 0);
}, true);
form.addEventListener('focusin', (e) => {
  if (pressed) return;
  const bar = $('actions');
  if (e.target === bar || bar.contains(e.target) || getComputedStyle(bar).position !== 'sticky') return;
  const r = e.target.getBoundingClientRect(), b = bar.getBoundingClientRect();
  if (r.bottom <= b.top || r.top >= b.bottom) return;
  const scroller = form.scrollHeight > form.clientHeight + 1 ? form : document.scrollingElement;
  scroller.scrollBy(0, r.bottom - b.top + 12);
});
// Enter in a field submits the form: it plans, or runs the action of the group the field is in
// (data-enter: the simulation groups simulate, the Monte-Carlo group runs it).
// (An implicit submission's submitter is the Plan button, so the group is read on the key.)
form.addEventListener('keydown', (e) => {
  if (e.key !== 'Enter' || e.isComposing || !(e.target instanceof HTMLInputElement) || e.target.type === 'checkbox') return;
  const action = e.target.closest('[data-enter]')?.dataset.enter;
  if (!action || !PANELS[action]) return;
  e.preventDefault();
  run(action);
});
form.addEventListener('submit', (e) => {
  e.preventDefault();
  run('plan');
});
const tabs = Object.keys(PANELS);
for (const id of tabs) {
  const tab = $(`tab-${id}`);
  tab.addEventListener('click', () => activate(id));
  tab.addEventListener('keydown', (e) => {
    const step = { ArrowRight: 1, ArrowLeft: -1 }[e.key];
    if (!step) return;
    e.preventDefault();
    activate(tabs[(tabs.indexOf(id) + step + tabs.length) % tabs.length], { focus: true });
  });
}
// The worst run of the Monte-Carlo shown, replayed through /simulate from the response's own
// document (seeds are below 2^53: exact as JavaScript numbers).
$('replay-worst').addEventListener('click', () => {
  const mc = app.results.montecarlo;
  const w = mc?.response.worst;
  if (!w?.replay) return;
  const req = { endpoint: '/api/v1/simulate', body: w.replay, errors: [], toInput: () => '' };
  post('simulate', req, { state: mc.state, hash: null, replay: { index: w.index, by: w.by } }, true);
});
for (const b of document.querySelectorAll('button[data-action]:not([type="submit"])')) {
  b.addEventListener('click', () => run(b.dataset.action));
}
// The profile editor (editor.js): the legs table's buttons, undo and redo, the yo-yo generator, the
// handles on the depth plot and the bar of the selected leg, the display units.
$('add-leg').addEventListener('click', addLeg);
$('legs-body').addEventListener('click', (e) => {
  const btn = e.target.closest('button[data-act]');
  if (btn) legAction(btn.dataset.act, Number(btn.dataset.leg));
});
$('legs-body').addEventListener('change', recordTyped);
$('undo').addEventListener('click', undo);
$('redo').addEventListener('click', redo);
$('yoyo-fill').addEventListener('click', fillYoyo);
$('edit-bar').addEventListener('click', (e) => {
  const btn = e.target.closest('button[data-edit]');
  if (btn) barAction(btn.dataset.edit);
});
// On input, before the form's own listener reads the new unit into the state: the values are in the old one.
for (const id of ['depthUnit', 'timeUnit']) $(id).addEventListener('input', changeUnits);
$('missionStart').addEventListener('change', checkMissionStart);
// Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo the legs, except in a text field (its own undo).
document.addEventListener('keydown', (e) => {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
  const t = e.target;
  if (t instanceof HTMLInputElement && t.type === 'text') return;
  const key = e.key.toLowerCase();
  if (key === 'z' && !e.shiftKey) { e.preventDefault(); undo(); }
  else if ((key === 'z' && e.shiftKey) || key === 'y') { e.preventDefault(); redo(); }
});
afterPlanRender.hooks.push(placeHandles);
// Saved vehicles (garage.js).
$('save-vehicle').addEventListener('click', saveShown);
$('use-vehicle').addEventListener('click', useSelected);
$('delete-vehicle').addEventListener('click', deleteSelected);
$('vehicleName').addEventListener('keydown', (e) => {
  if (e.key !== 'Enter') return;
  e.preventDefault();
  e.stopPropagation();
  saveShown();
});
listSaved();
// A second plan overlaid, and the printable brief (variant.js, brief.js).
$('keep-variant').addEventListener('click', keepVariant);
$('clear-variant').addEventListener('click', clearVariant);
$('print-brief').addEventListener('click', printBrief);
window.addEventListener('beforeprint', () => buildBrief());
// Defaults replaces every input; the inputs before it are one Undo away (the note offers it until the next edit).
function restoreInputs(s) {
  app.state = s;
  if (s.vehicleMode === 'preset') applyPreset(s.preset, { thrust: false });
  writeForm(s);
  persist();
  run('plan', { focus: false });
}
$('reset-inputs').addEventListener('click', () => {
  const before = cloneState(app.state);
  restoreInputs(defaultState());
  const status = $('link-status');
  const undo = document.createElement('button');
  undo.type = 'button';
  undo.className = 'small';
  undo.id = 'undo-defaults';
  undo.textContent = 'Undo';
  undo.addEventListener('click', () => {
    status.replaceChildren('Inputs restored.');
    restoreInputs(before);
  });
  status.replaceChildren('Inputs reset to the defaults. ', undo);
  undo.focus();
});
$('copy-link').addEventListener('click', async () => {
  persist();
  const status = $('link-status');
  try {
    await navigator.clipboard.writeText(location.href);
    status.textContent = 'Link copied: opening it restores these inputs.';
  } catch {
    status.textContent = `Link: ${location.href}`;
  }
});
wireMissions();
$('reset-zoom').addEventListener('click', () => plots.resetZoom());
for (const id of ['simulate', 'compare', 'montecarlo']) {
  $(`${id}-reset-zoom`).addEventListener('click', () => groups[id].resetZoom());
  $(`${id}-export-json`).addEventListener('click', () => {
    const res = app.results[id];
    if (res) download(`heave-${id}.json`, res.text, 'application/json');
  });
}
$('simulate-export-csv').addEventListener('click', () => {
  const r = app.results.simulate?.response;
  if (r?.series) download('heave-simulation.csv', samplesToCsv(r.series, SERIES_COLUMNS), 'text/csv');
});
$('compare-export-csv').addEventListener('click', () => {
  const r = app.results.compare?.response;
  if (r) download('heave-compare.csv', compareToCsv(r), 'text/csv');
});
$('montecarlo-export-csv').addEventListener('click', () => {
  const r = app.results.montecarlo?.response;
  if (r?.bands) download('heave-montecarlo-bands.csv', bandsToCsv(r.bands), 'text/csv');
});
$('export-csv').addEventListener('click', () => {
  const res = app.results.plan;
  if (res?.response.samples) download(`heave-${res.result.kind}.csv`, samplesToCsv(res.response.samples), 'text/csv');
});
$('export-json').addEventListener('click', () => {
  const res = app.results.plan;
  if (res) download(`heave-${res.result.kind}.json`, res.text, 'application/json');
});
window.addEventListener('hashchange', () => {
  const s = hashToState(location.hash);
  if (!s || stateToHash(s) === stateToHash(app.state)) return;
  app.state = s;
  // A link in coefficient or physical form carries its own numbers: only a preset link takes the preset's.
  if (s.vehicleMode === 'preset') applyPreset(s.preset, { thrust: false });
  writeForm(s);
  initHistory(s.legs);
  run('plan', { focus: false });
});

async function loadVehicles() {
  try {
    const { data } = await api.vehicles();
    app.vehicles = data.vehicles;
    populatePresets();
    if (app.state.vehicleMode === 'preset') applyPreset(app.state.preset, { thrust: false });
    else updateNotes(app.state);
    persist();
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    showBanner(banner, { ...e.problem, title: `Vehicle presets: ${e.problem.title}` });
  }
}

// ---- start ---------------------------------------------------------------------------------

const restored = restoreState(location, localStorage);
app.state = restored.state;
writeForm(app.state);
initHistory(app.state.legs);
showTabs();
persist();
run('plan', { focus: false });
loadVehicles();

// For the browser tests and the console: the state, the results and the plots.
window.heave = { app, plots, groups, editor, buildBrief, restoredFrom: restored.source };