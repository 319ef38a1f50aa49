// The page: the mission form <-> state (kept in localStorage and the URL hash), the actions, and
// the result panels. Each action is a PANELS entry: how it builds its request from the state, and
// how it renders its answer. Planning is the only one now; Simulate, Compare and Monte-Carlo become
// entries of their own when their endpoints exist (see docs/web.md).
import {
  restoreState, saveState, stateToHash, hashToState, defaultState, buildPlanRequest,
  designedThrust, actuatorLimits, isSchedule, MAX_LEGS,
} from './state.js';
import { api, ApiProblem, clearProblems, showProblem, showBanner, hideBanner } from './api.js';
import { createPlotGroup, trajectoryCharts } from './plots.js';
import { normalize, renderSummary, renderLegs, renderFeasibility } from './results.js';
import { samplesToCsv, download } from './export.js';
import { fmt } from './format.js';

const $ = (id) => document.getElementById(id);
const form = $('mission');
const banner = $('banner');

const SIMPLE_FIELDS = ['preset', 'a', 'b', 'n', 'mass', 'addedMass', 'dragPhys', 'weight', 'buoyancy',
  'actMin', 'actMax', 'margin', 'uMin', 'uMax', 'z0', 'v0', 'maxSpeed', 'arriveBy', 'samples'];

const app = {
  state: null,
  vehicles: [],
  results: {}, // panel id -> { endpoint, request, response, text, state, hash, result }
  seq: 0,
  runs: 0, // completed runs, also in <html data-runs data-outcome> for the browser tests
};

function done(outcome) {
  app.runs += 1;
  document.documentElement.dataset.outcome = outcome;
  document.documentElement.dataset.runs = String(app.runs);
}

// Two rows of plots fit above the fold of a 1366x768 laptop next to the cards.
const plots = createPlotGroup($('plots'), {
  height: () => Math.round(Math.max(150, Math.min(250, (window.innerHeight - 320) / 2))),
});

// ---- panels ---------------------------------------------------------------------------------

// id -> { section, stale (its "inputs changed" note), request(state, bad), render(result), clear() }.
// An element with data-action="<id>" runs the panel (the Plan button is the form's submit).
const PANELS = {
  plan: {
    section: $('panel-plan'),
    stale: $('stale'),
    request: buildPlanRequest,
    render: renderPlanPanel,
    clear: () => plots.destroy(),
  },
};

function renderPlanPanel(res) {
  const r = normalize(res.endpoint, res.response);
  res.result = r;
  $('plan-endpoint').textContent = `POST ${res.endpoint}`;
  renderSummary($('summary'), r);
  const specs = trajectoryCharts(r, { actuator: actuatorLimits(res.state) });
  if (specs.length > 0) {
    plots.render(specs);
  } else {
    plots.destroy();
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = 'No samples were requested (samples = 0): nothing to plot.';
    $('plots').append(p);
  }
  $('export-csv').disabled = specs.length === 0;
  $('reset-zoom').disabled = specs.length === 0;
  $('legs-section').hidden = r.kind !== 'schedule';
  if (r.kind === 'schedule') renderLegs($('legs-table'), r, (leg) => plots.zoomX(leg.start, leg.end));
  renderFeasibility($('feas-table'), r);
  $('request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

function showPanel(id, visible) {
  PANELS[id].section.hidden = !visible;
  $('empty').hidden = Object.keys(PANELS).some((k) => !PANELS[k].section.hidden);
}

// With no result, the results area lists the marked inputs: each entry focuses its input.
function listInvalid() {
  const empty = $('empty');
  const marked = [...form.querySelectorAll('[aria-invalid="true"]')];
  empty.replaceChildren(marked.length > 0 ? 'No result. Invalid inputs:' : 'No result: see the message above.');
  if (marked.length === 0) return;
  const ul = document.createElement('ul');
  ul.className = 'invalid-list';
  for (const input of marked) {
    const li = document.createElement('li');
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'link';
    b.textContent = (input.labels?.[0]?.textContent ?? input.querySelector('legend')?.textContent ?? input.id).replace(/\s+/g, ' ').trim();
    b.addEventListener('click', () => input.focus());
    const msg = $(`${input.id}-err`)?.textContent ?? '';
    li.append(b, ` ${msg}`);
    ul.append(li);
  }
  empty.append(ul);
}

// Runs a panel's action on the current inputs. `focus`: move the focus to the first invalid input
// (after a user action, not on page load).
async function run(id, { focus = true } = {}) {
  const panel = PANELS[id];
  const { state: s, bad } = readForm();
  app.state = s;
  persist();
  clearProblems(form);
  hideBanner(banner);
  const req = panel.request(s, bad);
  if (req.errors.length > 0) {
    fail(id, { title: 'Some inputs are not numbers', errors: req.errors }, req.toInput, focus);
    done('problem');
    return;
  }
  const seq = ++app.seq;
  setBusy(true);
  try {
    const { data, text } = await api.post(req.endpoint, req.body);
    if (seq !== app.seq) return;
    const res = { endpoint: req.endpoint, request: req.body, response: data, text, state: s, hash: stateToHash(s) };
    app.results[id] = res;
    showPanel(id, true);
    panel.render(res);
    updateStale();
    done('ok');
  } catch (e) {
    if (seq !== app.seq) return;
    if (!(e instanceof ApiProblem)) throw e;
    fail(id, e.problem, req.toInput, focus);
    done('problem');
  } finally {
    if (seq === app.seq) setBusy(false);
  }
}

function fail(id, problem, toInput, focus) {
  app.results[id] = null;
  PANELS[id].clear();
  showPanel(id, false);
  const first = showProblem(form, banner, problem, toInput);
  listInvalid();
  if (focus) (first && first.tagName !== 'FIELDSET' ? first : banner.hidden ? null : banner)?.focus();
  updateStale();
}

function setBusy(busy) {
  form.setAttribute('aria-busy', String(busy));
  for (const b of document.querySelectorAll('[data-action]')) b.classList.toggle('busy', busy);
}

function updateStale() {
  const hash = stateToHash(app.state);
  for (const [id, panel] of Object.entries(PANELS)) {
    const res = app.results[id];
    panel.stale.hidden = !res || res.hash === hash;
  }
}

// ---- form <-> state -----------------------------------------------------------------------

function writeForm(s) {
  ensurePresetOption(s.preset);
  for (const k of SIMPLE_FIELDS) form.elements[k].value = s[k];
  form.elements.vehicleMode.value = s.vehicleMode;
  form.elements.thrustMode.value = s.thrustMode;
  renderLegRows(s.legs);
  updateForm(s);
}

// The state the form shows, and which number inputs hold text that is not a number.
function readForm() {
  const s = { legs: [] };
  const bad = new Set();
  for (const k of SIMPLE_FIELDS) {
    const e = form.elements[k];
    s[k] = e.value;
    if (e.validity?.badInput && !e.disabled) bad.add(k);
  }
  s.vehicleMode = form.elements.vehicleMode.value || 'preset';
  s.thrustMode = form.elements.thrustMode.value || 'actuator';
  for (const row of $('legs-body').rows) {
    const i = s.legs.length;
    const depth = row.querySelector('[data-field="depth"]');
    const dwell = row.querySelector('[data-field="dwell"]');
    s.legs.push({ depth: depth.value, dwell: dwell.value });
    if (depth.validity.badInput) bad.add(`legs.${i}.depth`);
    if (dwell.validity.badInput && !dwell.disabled) bad.add(`legs.${i}.dwell`);
  }
  return { state: s, bad };
}

function renderLegRows(legs) {
  const body = $('legs-body');
  body.replaceChildren(...legs.map((l, i) => legRow(l, i, legs.length)));
  $('add-leg').disabled = legs.length >= MAX_LEGS;
}

function legRow(leg, i, n) {
  const tr = document.createElement('tr');
  const cell = (field, pointer, label, value) => {
    const td = document.createElement('td');
    const id = `leg-${i}-${field}`;
    td.innerHTML = `<label class="sr-only" for="${id}"></label><input id="${id}" type="number" step="any" inputmode="decimal"
      data-field="${field}" data-pointer="${pointer}" aria-describedby="${id}-err"><p class="err" id="${id}-err" hidden></p>`;
    td.querySelector('label').textContent = `Leg ${i + 1} ${label}`;
    const input = td.querySelector('input');
    input.value = value;
    if (field === 'dwell') input.min = '0';
    return td;
  };
  const th = document.createElement('th');
  th.scope = 'row';
  th.textContent = String(i + 1);
  const rm = document.createElement('td');
  const btn = document.createElement('button');
  btn.type = 'button';
  btn.className = 'tiny remove-leg';
  btn.textContent = '×';
  btn.setAttribute('aria-label', `Remove leg ${i + 1}`);
  btn.title = `Remove leg ${i + 1}`;
  btn.disabled = n === 1;
  btn.dataset.leg = String(i);
  rm.append(btn);
  tr.append(th, cell('depth', `/legs/${i}/target_depth_m`, 'target depth (m)', leg.depth),
    cell('dwell', `/legs/${i}/dwell_s`, 'dwell (s)', leg.dwell), rm);
  return tr;
}

// Shows the inputs of the chosen vehicle and thrust forms (the others are hidden and disabled, so
// they are neither sent, nor focusable, nor given errors), and the derived notes.
function updateForm(s) {
  for (const [fs, mode] of [[$('fs-vehicle'), s.vehicleMode], [$('fs-thrust'), s.thrustMode]]) {
    for (const g of fs.querySelectorAll(':scope > [data-mode]')) {
      const on = g.dataset.mode === mode;
      g.hidden = !on;
      for (const e of g.querySelectorAll('input, select')) e.disabled = !on;
    }
  }
  const schedule = isSchedule(s);
  form.elements.arriveBy.disabled = schedule;
  $('arriveBy-note').textContent = schedule
    ? 'Arrive-by applies to a single leg only: it is not sent for a schedule.'
    : 'Arrive-by: the plan with the lowest speed limit that still arrives by then.';
  for (const input of $('legs-body').querySelectorAll('[data-field="dwell"]')) {
    input.disabled = !schedule;
    input.title = schedule ? '' : 'A dwell applies to schedules (two legs or more)';
  }
  const dwell = s.legs.reduce((t, l) => t + (Number(l.dwell) || 0), 0);
  $('legs-info').textContent = schedule
    ? `${s.legs.length} legs → POST /api/v1/schedule${dwell > 0 ? `, dwells ${fmt(dwell)} s` : ''}`
    : '1 leg → POST /api/v1/plan';
  updateNotes(s);
}

function updateNotes(s) {
  const v = app.vehicles.find((p) => p.id === s.preset);
  const info = $('preset-info');
  info.replaceChildren();
  if (v) {
    const m = v.vehicle, t = v.thrust;
    info.append(`a = ${fmt(m.inertia_kg)} kg · b = ${fmt(m.drag_kg_per_m)} kg/m · N = ${fmt(m.net_buoyancy_n)} N; `
      + `suggested actuator ${fmt(t.actuator_min_n)} … ${fmt(t.actuator_max_n)} N, margin ${fmt(t.margin_n)} N`);
    const src = document.createElement('span');
    src.className = 'source';
    src.textContent = v.source;
    src.title = v.source;
    info.append(src);
  }
  const a = Number(s.mass) + Number(s.addedMass), n = Number(s.buoyancy) - Number(s.weight);
  $('physical-info').textContent = `a = m + added mass = ${fmt(a)} kg · N = B − W = ${fmt(n)} N`;
  const d = designedThrust(s);
  $('thrust-info').textContent = Number.isFinite(d.min) && Number.isFinite(d.max)
    ? `designed u₁ … u₂ = ${fmt(d.min)} … ${fmt(d.max)} N (actuator limits less the margin)`
    : 'designed bounds: actuator limits less the margin';
}

function ensurePresetOption(id) {
  const select = form.elements.preset;
  if (![...select.options].some((o) => o.value === id)) select.add(new Option(id, id));
}

function populatePresets() {
  const select = form.elements.preset;
  const current = app.state.preset;
  select.replaceChildren(...app.vehicles.map((v) => new Option(`${v.name}`, v.id)));
  ensurePresetOption(current);
  select.value = current;
}

// Copies a preset's numbers into the coefficient and physical inputs (so that switching to them
// starts from the preset); with `thrust`, also its suggested actuator limits and margin.
function applyPreset(id, { thrust }) {
  const v = app.vehicles.find((p) => p.id === id);
  if (!v) return;
  const s = app.state;
  Object.assign(s, {
    a: String(v.vehicle.inertia_kg), b: String(v.vehicle.drag_kg_per_m), n: String(v.vehicle.net_buoyancy_n),
    mass: String(v.physical.mass_kg), addedMass: String(v.physical.added_mass_kg), dragPhys: String(v.physical.drag_kg_per_m),
    weight: String(v.physical.weight_n), buoyancy: String(v.physical.buoyancy_n),
  });
  if (thrust) {
    const t = v.thrust;
    Object.assign(s, {
      thrustMode: 'actuator', actMin: String(t.actuator_min_n), actMax: String(t.actuator_max_n), margin: String(t.margin_n),
      uMin: String(t.actuator_min_n + t.margin_n), uMax: String(t.actuator_max_n - t.margin_n),
    });
  }
  writeForm(s);
}

function persist() {
  saveState(app.state, localStorage);
  const hash = stateToHash(app.state);
  if (location.hash !== hash) history.replaceState(null, '', hash);
}

function onEdit(e) {
  const { state: s } = readForm();
  app.state = s;
  if (e.target === form.elements.preset) applyPreset(s.preset, { thrust: true });
  else updateForm(s);
  // An edited field's old error no longer applies to what it holds.
  if (e.target.getAttribute('aria-invalid') === 'true') {
    e.target.removeAttribute('aria-invalid');
    e.target.closest('.has-error')?.classList.remove('has-error');
    const slot = $(`${e.target.id}-err`);
    if (slot) slot.hidden = true;
  }
  persist();
  updateStale();
}

function editLegs(fn, focusIndex) {
  const { state: s } = readForm();
  fn(s.legs);
  app.state = s;
  renderLegRows(s.legs);
  updateForm(s);
  persist();
  updateStale();
  const i = Math.min(focusIndex, s.legs.length - 1);
  $(`leg-${i}-depth`)?.focus();
}

// ---- wiring -----------------------------------------------------------------------------------

form.addEventListener('input', onEdit);
form.addEventListener('submit', (e) => {
  e.preventDefault();
  run('plan');
});
for (const b of document.querySelectorAll('button[data-action]:not([type="submit"])')) {
  b.addEventListener('click', () => run(b.dataset.action));
}
$('add-leg').addEventListener('click', () => editLegs((legs) => {
  const last = legs[legs.length - 1];
  const depth = Number(last?.depth);
  legs.push({ depth: Number.isFinite(depth) ? String(depth + 5) : '', dwell: last?.dwell || '0' });
}, Infinity));
$('legs-body').addEventListener('click', (e) => {
  const btn = e.target.closest('.remove-leg');
  if (!btn) return;
  const i = Number(btn.dataset.leg);
  editLegs((legs) => legs.splice(i, 1), i);
});
$('reset-inputs').addEventListener('click', () => {
  app.state = defaultState();
  applyPreset(app.state.preset, { thrust: false });
  writeForm(app.state);
  persist();
  run('plan');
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
$('reset-zoom').addEventListener('click', () => plots.resetZoom());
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
  applyPreset(s.preset, { thrust: false });
  writeForm(s);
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
persist();
run('plan', { focus: false });
loadVehicles();

// For the browser tests and the console: the state, the results and the plots.
window.heave = { app, plots, restoredFrom: restored.source };
