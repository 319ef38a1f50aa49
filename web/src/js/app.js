// The page: the mission form <-> state (kept in localStorage and the URL hash), the actions, and
// the result panels (tabs). Each action is a PANELS entry: how it builds its request from the state,
// and how it renders its answer: Plan, Simulate, Compare and Monte-Carlo (see docs/web.md).
import {
  restoreState, saveState, stateToHash, hashToState, defaultState, buildPlanRequest, buildSimulationRequest,
  designedThrust, actuatorLimits, isSchedule, nominalVehicle, truthFromErrors, SIM_FIELDS, MAX_LEGS,
} from './state.js';
import { api, ApiProblem, clearProblems, showProblem, showBanner, hideBanner } from './api.js';
import { createPlotGroup, trajectoryCharts, trackingCharts, comparisonCharts, monteCarloCharts } from './plots.js';
import { normalize, renderSummary, renderLegs, renderFeasibility } from './results.js';
import {
  renderSimulationSummary, renderGuarantee, renderSimulationMetrics, renderCompareSummary, renderCompareTable,
  renderMonteCarloSummary, renderMonteCarloTable, renderWorst,
} from './simresults.js';
import { samplesToCsv, download, SERIES_COLUMNS, compareToCsv, bandsToCsv } from './export.js';
import { fmt } from './format.js';

const $ = (id) => document.getElementById(id);
const form = $('mission');
const banner = $('banner');

const SIMPLE_FIELDS = ['preset', 'a', 'b', 'n', 'mass', 'addedMass', 'dragPhys', 'weight', 'buoyancy',
  'actMin', 'actMax', 'margin', 'uMin', 'uMax', 'z0', 'v0', 'maxSpeed', 'arriveBy', 'samples', ...Object.keys(SIM_FIELDS)];
const isCheckbox = (e) => e.type === 'checkbox';

const app = {
  state: null,
  vehicles: [],
  results: {}, // panel id -> { endpoint, request, response, text, state, hash, result, replay? }
  active: 'plan', // the tab shown
  emptyFor: null, // the panel whose failure the empty area lists
  seq: 0,
  timing: {}, // panel id -> { requestMs, renderMs } of its last answer
  runs: 0, // completed runs, also in <html data-runs data-outcome> for the browser tests
};

function done(outcome) {
  app.runs += 1;
  document.documentElement.dataset.outcome = outcome;
  document.documentElement.dataset.runs = String(app.runs);
}

// Two rows of plots fit above the fold of a 1366x768 laptop next to the cards. Every group shares
// the cursor's sync key (time is the same axis everywhere); each zooms its own plots together.
const plotHeight = () => Math.round(Math.max(150, Math.min(250, (window.innerHeight - 320) / 2)));
const plots = createPlotGroup($('plots'), { height: plotHeight });
const groups = {
  plan: plots,
  simulate: createPlotGroup($('simulate-plots'), { height: plotHeight }),
  compare: createPlotGroup($('compare-plots'), { height: plotHeight }),
  montecarlo: createPlotGroup($('montecarlo-plots'), { height: () => Math.round(Math.max(170, Math.min(280, window.innerHeight - 480))) }),
};
const simRequest = (kind) => (s, bad) => buildSimulationRequest(kind, s, bad, { vehicles: app.vehicles });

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
  simulate: {
    section: $('panel-simulate'),
    stale: $('simulate-stale'),
    request: simRequest('simulate'),
    render: renderSimulatePanel,
    clear: () => groups.simulate.destroy(),
    prompt: 'No simulation yet: press Simulate (the controller, true vehicle, actuator, disturbance, sensing and simulation groups set it up).',
  },
  compare: {
    section: $('panel-compare'),
    stale: $('compare-stale'),
    request: simRequest('compare'),
    render: renderComparePanel,
    clear: () => groups.compare.destroy(),
    prompt: 'No comparison yet: press Compare (one depth change from rest, through the simulation settings).',
  },
  montecarlo: {
    section: $('panel-montecarlo'),
    stale: $('montecarlo-stale'),
    request: simRequest('montecarlo'),
    render: renderMonteCarloPanel,
    clear: () => groups.montecarlo.destroy(),
    prompt: 'No Monte-Carlo yet: press Monte-Carlo (the true vehicle is drawn within the spread in each run).',
  },
};

// Plots of a panel, or a note when there is nothing to plot.
function renderPlots(id, specs, empty) {
  const g = groups[id];
  if (specs.length > 0) {
    g.render(specs);
  } else {
    g.destroy();
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = empty;
    $(`${id}-plots`).append(p);
  }
  $(`${id}-export-csv`).disabled = specs.length === 0;
  $(`${id}-reset-zoom`).disabled = specs.length === 0;
}

function renderSimulatePanel(res) {
  const r = res.response;
  $('simulate-endpoint').textContent = `POST ${res.endpoint}`;
  const origin = $('simulate-origin');
  origin.hidden = !res.replay;
  if (res.replay) {
    origin.textContent = `Replay of Monte-Carlo run #${res.replay.index} (the worst by ${res.replay.by}): its own request, `
      + 'not the form\'s; its metrics equal that run\'s.';
  }
  renderSimulationSummary($('simulate-summary'), r);
  renderPlots('simulate', trackingCharts(r), 'No series was requested (series points = 0): nothing to plot.');
  $('simulate-guarantee-section').hidden = false;
  renderGuarantee($('simulate-guarantee'), r.sliding_mode);
  renderSimulationMetrics($('simulate-metrics'), r);
  $('simulate-request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

function renderComparePanel(res) {
  const r = res.response;
  $('compare-endpoint').textContent = `POST ${res.endpoint}`;
  renderCompareSummary($('compare-summary'), r);
  renderCompareTable($('compare-table'), r);
  renderPlots('compare', comparisonCharts(r), 'No series was requested (series points = 0): nothing to plot.');
  $('compare-request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

function renderMonteCarloPanel(res) {
  const r = res.response;
  $('montecarlo-endpoint').textContent = `POST ${res.endpoint}`;
  renderMonteCarloSummary($('montecarlo-summary'), r);
  renderPlots('montecarlo', monteCarloCharts(r), 'No bands were requested (band points = 0): nothing to plot.');
  renderMonteCarloTable($('montecarlo-table'), r);
  renderWorst($('montecarlo-worst'), r, nominalVehicle(res.state, app.vehicles));
  $('replay-worst').disabled = !r.worst?.replay;
  $('montecarlo-request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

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

// Shows the active tab: its panel when it has a result, else the empty area (its failure's list of
// invalid inputs, or a prompt).
function showTabs() {
  for (const [id, panel] of Object.entries(PANELS)) {
    const tab = $(`tab-${id}`);
    const on = id === app.active;
    tab.setAttribute('aria-selected', String(on));
    tab.tabIndex = on ? 0 : -1;
    tab.classList.toggle('has-result', Boolean(app.results[id]));
    panel.section.hidden = !(on && app.results[id]);
  }
  const empty = $('empty');
  empty.hidden = Boolean(app.results[app.active]);
  if (!empty.hidden && app.emptyFor !== app.active) {
    empty.replaceChildren(PANELS[app.active].prompt ?? 'Planning…');
  }
}

function activate(id, { focus = false } = {}) {
  app.active = id;
  showTabs();
  if (focus) $(`tab-${id}`).focus();
}

// With no result, the results area lists the marked inputs: each entry focuses its input.
function listInvalid(id) {
  const empty = $('empty');
  app.emptyFor = id;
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
  const req = panel.request(s, bad);
  await post(id, req, { state: s, hash: stateToHash(s) }, focus);
}

// Posts a request for a panel and shows the answer there (the tab becomes the active one).
async function post(id, req, extra, focus) {
  const panel = PANELS[id];
  clearProblems(form);
  hideBanner(banner);
  if (app.active !== id) activate(id);
  if (req.errors.length > 0) {
    const typed = req.errors.every((e) => e.code === 'client_type');
    fail(id, { title: typed ? 'Some inputs are not numbers' : 'The request cannot be made', errors: req.errors }, req.toInput, focus);
    done('problem');
    return;
  }
  const seq = ++app.seq;
  setBusy(true, id);
  try {
    const t0 = performance.now();
    const { data, text } = await api.post(req.endpoint, req.body);
    if (seq !== app.seq) return;
    const t1 = performance.now();
    const res = { endpoint: req.endpoint, request: req.body, response: data, text, ...extra };
    app.results[id] = res;
    if (app.emptyFor === id) app.emptyFor = null;
    activate(id);
    panel.render(res);
    updateStale();
    // Measured for docs/web.md: the API's answer and the page's render of it.
    app.timing[id] = { requestMs: t1 - t0, renderMs: performance.now() - t1 };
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
  showTabs();
  const first = showProblem(form, banner, problem, toInput);
  listInvalid(id);
  if (focus) (first && first.tagName !== 'FIELDSET' ? first : banner.hidden ? null : banner)?.focus();
  updateStale();
}

function setBusy(busy, id) {
  form.setAttribute('aria-busy', String(busy));
  $('results').setAttribute('aria-busy', String(busy));
  for (const b of document.querySelectorAll('[data-action]')) b.classList.toggle('busy', busy && (!id || b.dataset.action === id));
}

// A result is stale when the inputs differ from those it was made with (a replay has its own).
function updateStale() {
  const hash = stateToHash(app.state);
  for (const [id, panel] of Object.entries(PANELS)) {
    const res = app.results[id];
    panel.stale.hidden = !res || res.replay !== undefined || res.hash === hash;
  }
}

// ---- form <-> state -----------------------------------------------------------------------

function writeForm(s) {
  ensurePresetOption(s.preset);
  for (const k of SIMPLE_FIELDS) {
    const e = form.elements[k];
    if (isCheckbox(e)) e.checked = s[k] === '1';
    else e.value = s[k];
  }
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
    s[k] = isCheckbox(e) ? (e.checked ? '1' : '0') : e.value;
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
  // Simulation inputs that apply only with some choices: groups (data-show) are hidden, single
  // fields (data-enable) greyed out; both are disabled, so neither is sent nor given errors.
  const holds = (cond) => {
    const [, key, not, value] = /^(\w+)(!?)=(.*)$/.exec(cond);
    return (s[key] === value) !== (not === '!');
  };
  for (const g of form.querySelectorAll('[data-show]')) {
    const show = holds(g.dataset.show);
    g.hidden = !show;
    for (const e of g.querySelectorAll('input, select')) e.disabled = !show || !enabledBy(e, holds);
  }
  for (const f of form.querySelectorAll('[data-enable]')) {
    if (f.closest('[data-show][hidden]')) continue;
    for (const e of f.querySelectorAll('input, select')) e.disabled = !holds(f.dataset.enable);
  }
  const dwell = s.legs.reduce((t, l) => t + (Number(l.dwell) || 0), 0);
  $('legs-info').textContent = schedule
    ? `${s.legs.length} legs → POST /api/v1/schedule${dwell > 0 ? `, dwells ${fmt(dwell)} s` : ''}`
    : '1 leg → POST /api/v1/plan';
  updateNotes(s);
}

function enabledBy(e, holds) {
  const f = e.closest('[data-enable]');
  return !f || holds(f.dataset.enable);
}

const FOLD_INFO = {
  controller: (s) => ({
    sliding_mode: `sliding mode · λ ${s.smLambda || '1'} 1/s · ${s.smSwitching === 'sign' ? 'sign' : `φ ${s.smPhi || '0.02'} m/s`}${s.smGain ? ` · K ${s.smGain} N` : ''}`,
    pid: `PID · ${s.pidKp || s.pidKi || s.pidKd ? 'gains' : `${s.pidBw || '1'} rad/s`} · ${s.pidAw.replace('_', '-')}`,
    feedforward: 'feedforward, open loop',
  }[s.ctrl]),
  truth: (s) => `a ${signed(s.truthA)} %, b ${signed(s.truthB)} %, N ${signed(s.truthN)} N`,
  actuator: (s) => `${s.simActMin || s.simActMax ? `${s.simActMin || '·'} … ${s.simActMax || '·'} N` : 'limits as thrust'}${Number(s.actLag) > 0 ? ` · τ ${s.actLag} s` : ''}${Number(s.actRate) > 0 ? ` · ${s.actRate} N/s` : ''}`,
  disturbance: (s) => [Number(s.dConst) ? `${s.dConst} N` : '', Number(s.dLoss) ? `loss ${s.dLoss} N` : '',
    Number(s.sineAmp) ? `sine ${s.sineAmp} N ${s.sineFreq} Hz` : '', Number(s.rndRms) ? `random ${s.rndRms} N rms` : ''].filter(Boolean).join(' · ') || 'none',
  sensor: (s) => `${Number(s.senNoise) ? `σ ${s.senNoise} m` : 'exact depth'} · ${{ observer: 'observer', difference_filter: 'difference filter', true_velocity: 'true velocity' }[s.estKind]}`,
  simulation: (s) => `${s.simRate} Hz · step ${s.simStep} s · ${s.seriesPts} points`,
  montecarlo: (s) => `${s.mcRuns} runs · seed ${s.mcSeed} · ±${s.mcSpreadA} % a, ±${s.mcSpreadB} % b`,
};
const signed = (t) => {
  const v = Number(String(t).trim() || 0);
  return Number.isFinite(v) ? `${v > 0 ? '+' : ''}${fmt(v)}` : String(t);
};

function updateSimNotes(s) {
  for (const [id, f] of Object.entries(FOLD_INFO)) $(`${id}-sum`).textContent = f(s);
  const nominal = nominalVehicle(s, app.vehicles);
  let truth;
  try {
    truth = truthFromErrors(s, nominal);
  } catch {
    truth = undefined;
  }
  const info = $('truth-info');
  if (truth === null) info.textContent = 'The true vehicle is the nominal one (no error).';
  else if (!truth || !Object.values(truth).every(Number.isFinite)) info.textContent = 'True vehicle: needs the nominal vehicle and numbers.';
  else info.textContent = `True a = ${fmt(truth.inertia_kg, 5)} kg · b = ${fmt(truth.drag_kg_per_m, 5)} kg/m · N = ${fmt(truth.net_buoyancy_n, 5)} N (sent as truth)`;
  // The uncertainty bounds' defaults, as the API will resolve them.
  const ph = (id, v, unit) => { form.elements[id].placeholder = Number.isFinite(v) ? `${fmt(v)} ${unit}`.trim() : '30 %'; };
  if (nominal) {
    ph('unA', 0.3 * nominal.a, '');
    ph('unB', 0.3 * nominal.b, '');
    ph('unN', 0.3 * Math.abs(nominal.n), '');
    ph('unAmax', nominal.a + (Number(s.unA) || 0.3 * nominal.a), '');
    form.elements.mcSpreadN.placeholder = `${fmt(0.3 * Math.abs(nominal.n))} (30 %)`;
  }
  form.elements.unD.placeholder = 'sure bound';
  const act = actuatorLimits(s), d = designedThrust(s);
  const lim = act ?? d;
  form.elements.simActMin.placeholder = Number.isFinite(lim.min) ? String(lim.min) : '';
  form.elements.simActMax.placeholder = Number.isFinite(lim.max) ? String(lim.max) : '';
}

function updateNotes(s) {
  updateSimNotes(s);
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
showTabs();
persist();
run('plan', { focus: false });
loadVehicles();

// For the browser tests and the console: the state, the results and the plots.
window.heave = { app, plots, groups, restoredFrom: restored.source };
