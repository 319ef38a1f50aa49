// The page's entry: wires the form's and the panels' events, restores the inputs (a shared link,
// else localStorage, else the defaults) and plans them. The modules: page.js (shared elements and
// state), form.js (form <-> state), notes.js (derived notes), panels.js (actions and results),
// fields.js + request.js (the request of every action, from the table of request fields); the
// form's keys and focus (formkeys.js), Defaults and Copy link (inputs.js) and the panels' Export
// buttons (downloads.js) are wired by their own modules.
import { restoreState, stateToHash, hashToState } from './state.js';
import { api, ApiProblem, showBanner } from './api.js';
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
import { wireFormKeys } from './formkeys.js';
import { wireInputActions } from './inputs.js';
import { wireDownloads } from './downloads.js';

// ---- wiring -----------------------------------------------------------------------------------

form.addEventListener('input', onEdit);
wireFormKeys();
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
wireMissions();
wireInputActions();
wireDownloads();
for (const id of ['simulate', 'compare', 'montecarlo']) $(`${id}-reset-zoom`).addEventListener('click', () => groups[id].resetZoom());
$('reset-zoom').addEventListener('click', () => plots.resetZoom());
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