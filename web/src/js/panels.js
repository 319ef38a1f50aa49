// The actions and their result panels (tabs). Each action is a PANELS entry: its request, built
// from the state by request.js, and how it renders the answer: Plan, Simulate, Compare and
// Monte-Carlo (see docs/web.md). run() posts the request; a failure marks the inputs it names.
import { stateToHash, actuatorLimits, nominalVehicle } from './state.js';
import { buildRequest } from './request.js';
import { api, ApiProblem, clearProblems, showProblem, hideBanner } from './api.js';
import { createPlotGroup, trajectoryCharts, trackingCharts, comparisonCharts, monteCarloCharts } from './plots.js';
import { renderEnvelopeNote, withEnvelope } from './envelope.js';
import { renderEnergyNote, withEnergy } from './energy.js';
import { normalize, renderSummary, renderLegs, renderFeasibility } from './results.js';
import { legColumns } from './times.js';
import { withVariant, showVariantNote } from './variant.js';
import {
  renderSimulationSummary, renderGuarantee, renderSimulationMetrics, renderCompareSummary, renderCompareTable,
  renderMonteCarloSummary, renderMonteCarloTable, renderWorst,
} from './simresults.js';
import { $, form, banner, app, done, setText, setHidden } from './page.js';
import { readForm, persist, writeForm } from './form.js';
import { renderAdvice, applyChanges } from './advice.js';
import { inDisplayUnits } from './plotunits.js';
import { unitsOf, shownAs } from './units.js';

// Two rows of plots fit above the fold of a 1366x768 laptop next to the cards. Every group shares
const plotHeight = () => Math.round(Math.max(150, Math.min(250, (window.innerHeight - 320) / 2)));
export const plots = createPlotGroup($('plots'), { height: plotHeight });
export const groups = {
  plan: plots,
  simulate: createPlotGroup($('simulate-plots'), { height: plotHeight }),
  compare: createPlotGroup($('compare-plots'), { height: plotHeight }),
  montecarlo: createPlotGroup($('montecarlo-plots'), { height: () => Math.round(Math.max(170, Math.min(280, window.innerHeight - 480))) }),
};
const request = (action) => (s) => buildRequest(action, s, { vehicles: app.vehicles });

// ---- panels ---------------------------------------------------------------------------------

// id -> { section, stale (its "inputs changed" note), request(state), render(result), clear() }.
// An element with data-action="<id>" runs the panel (the Plan button is the form's submit).
export const PANELS = {
  plan: {
    section: $('panel-plan'),
    stale: $('stale'),
    request: request('plan'),
    render: renderPlanPanel,
    clear: () => plots.destroy(),
  },
  simulate: {
    section: $('panel-simulate'),
    stale: $('simulate-stale'),
    request: request('simulate'),
    render: renderSimulatePanel,
    clear: () => groups.simulate.destroy(),
    prompt: 'No simulation yet: press Simulate (the controller, true vehicle, actuator, disturbance, sensing and simulation groups set it up).',
  },
  compare: {
    section: $('panel-compare'),
    stale: $('compare-stale'),
    request: request('compare'),
    render: renderComparePanel,
    clear: () => groups.compare.destroy(),
    prompt: 'No comparison yet: press Compare (one depth change from rest, through the simulation settings).',
  },
  montecarlo: {
    section: $('panel-montecarlo'),
    stale: $('montecarlo-stale'),
    request: request('montecarlo'),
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
  renderSimulationSummary($('simulate-summary'), r, unitsOf(res.state));
  renderEnvelopeNote($('simulate-summary'), r.envelope, unitsOf(res.state));
  renderEnergyNote($('simulate-summary'), r, unitsOf(res.state));
  renderPlots('simulate', inDisplayUnits(withEnvelope(trackingCharts(r), r.envelope), unitsOf(res.state)), 'No series was requested (series points = 0): nothing to plot.');
  $('simulate-guarantee-section').hidden = false;
  renderGuarantee($('simulate-guarantee'), r.sliding_mode, unitsOf(res.state));
  renderAdvice($('simulate-advice'), r.sliding_mode, {
    disabled: res.replay ? 'A replayed run: its request is not the form\'s' : '',
    onApply: (changes) => {
      const { state, error } = applyChanges(app.state, changes);
      if (error) return;
      app.state = state;
      writeForm(state);
      persist();
      run('simulate');
    },
  });
  renderSimulationMetrics($('simulate-metrics'), r, unitsOf(res.state));
  $('simulate-request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

function renderComparePanel(res) {
  const r = res.response;
  $('compare-endpoint').textContent = `POST ${res.endpoint}`;
  renderCompareSummary($('compare-summary'), r, unitsOf(res.state));
  renderCompareTable($('compare-table'), r, unitsOf(res.state));
  renderPlots('compare', inDisplayUnits(comparisonCharts(r), unitsOf(res.state)), 'No series was requested (series points = 0): nothing to plot.');
  $('compare-request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

function renderMonteCarloPanel(res) {
  const r = res.response;
  $('montecarlo-endpoint').textContent = `POST ${res.endpoint}`;
  renderMonteCarloSummary($('montecarlo-summary'), r, unitsOf(res.state));
  renderEnvelopeNote($('montecarlo-summary'), r.envelope, unitsOf(res.state));
  renderEnergyNote($('montecarlo-summary'), r, unitsOf(res.state));
  renderPlots('montecarlo', inDisplayUnits(withEnvelope(monteCarloCharts(r), r.envelope), unitsOf(res.state)), 'No bands were requested (band points = 0): nothing to plot.');
  renderMonteCarloTable($('montecarlo-table'), r, unitsOf(res.state));
  renderWorst($('montecarlo-worst'), r, nominalVehicle(res.state, app.vehicles), unitsOf(res.state));
  $('replay-worst').disabled = !r.worst?.replay;
  $('montecarlo-request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

function renderPlanPanel(res) {
  const r = normalize(res.endpoint, res.response);
  res.result = r;
  setText($('plan-endpoint'), `POST ${res.endpoint}`);
  const u = unitsOf(res.state);
  renderSummary($('summary'), r, u);
  renderEnvelopeNote($('summary'), res.response.envelope, u);
  renderEnergyNote($('summary'), res.response, u);
  // Depth is positive down: a target (or the start) above the surface plans, but is no mission.
  const depth = shownAs('depth', u);
  const above = r.legs.filter((l) => l.target < 0).map((l) => `leg ${l.index + 1} (${depth.withUnit(l.target)})`);
  if (r.start.depth_m < 0) above.unshift(`the start (${depth.withUnit(r.start.depth_m)})`);
  setHidden($('plan-warnings'), above.length === 0);
  setText($('plan-warnings'), above.length ? `Above the surface (depth < 0): ${above.join(', ')}.` : '');
  // Built in SI, shown in the display units (plotunits.js).
  const specs = inDisplayUnits(withEnergy(withEnvelope(withVariant(trajectoryCharts(r, { actuator: actuatorLimits(res.state) })), res.response.envelope), res.response), unitsOf(res.state));
  showVariantNote(res);
  if (specs.length > 0) {
    // The same plots with new data while the profile is edited (cheap); otherwise new plots.
    if (app.editing) plots.update(specs);
    else plots.render(specs);
  } else {
    plots.destroy();
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = 'No samples were requested (samples = 0): nothing to plot.';
    $('plots').append(p);
  }
  $('export-csv').disabled = specs.length === 0;
  $('reset-zoom').disabled = specs.length === 0;
  // While a handle is dragged, the tables wait for the drag's end (renderPlanTables): a 100-leg table
  // per pointer move would block the page.
  if (app.deferTables) app.tablesPending = res;
  else renderPlanTables(res);
  for (const hook of afterPlanRender.hooks) hook(res);
  const once = afterPlanRender.once;
  afterPlanRender.once = null;
  once?.(res);
}

export function renderPlanTables(res) {
  const r = res.result;
  app.tablesPending = null;
  $('legs-section').hidden = r.kind !== 'schedule';
  const u = unitsOf(res.state);
  if (r.kind === 'schedule') renderLegs($('legs-table'), r, (leg) => plots.zoomX(leg.start, leg.end), legColumns(res.state), u);
  renderFeasibility($('feas-table'), r, u);
  $('request-json').textContent = `POST ${res.endpoint}\n${JSON.stringify(res.request, null, 2)}`;
}

// What else draws on a rendered plan (the editor's handles, the brief, the overlaid variant):
// `hooks` after every render, `once` after the next one.
export const afterPlanRender = { hooks: [], once: null };

// Shows the active tab: its panel when it has a result, else the empty area (its failure's list of
// invalid inputs, or a prompt).
export function showTabs() {
  for (const [id, panel] of Object.entries(PANELS)) {
    const tab = $(`tab-${id}`);
    const on = id === app.active;
    if (tab.getAttribute('aria-selected') !== String(on)) tab.setAttribute('aria-selected', String(on));
    if (tab.tabIndex !== (on ? 0 : -1)) tab.tabIndex = on ? 0 : -1;
    tab.classList.toggle('has-result', Boolean(app.results[id]));
    setHidden(panel.section, !(on && app.results[id]));
    panel.section.classList.toggle('failed', Boolean(app.failed[id] && app.results[id]));
  }
  const empty = $('empty');
  // A failed run keeps the last good result (dimmed, marked stale) under the list of what failed.
  setHidden(empty, Boolean(app.results[app.active]) && !app.failed[app.active]);
  if (!empty.hidden && app.emptyFor !== app.active) {
    empty.replaceChildren(PANELS[app.active].prompt ?? 'Planning…');
  }
}

export function activate(id, { focus = false } = {}) {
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
export async function run(id, { focus = true } = {}) {
  const panel = PANELS[id];
  const { state: s } = readForm();
  app.state = s;
  persist();
  const req = panel.request(s);
  await post(id, req, { state: s, hash: stateToHash(s) }, focus);
}

// Posts a request for a panel and shows the answer there (the tab becomes the active one).
export async function post(id, req, extra, focus) {
  const panel = PANELS[id];
  clearProblems(form);
  hideBanner(banner);
  if (app.active !== id) activate(id);
  if (req.errors.length > 0) {
    const typed = req.errors.every((e) => ['client_type', 'client_decimal_comma', 'client_range'].includes(e.code));
    fail(id, { title: typed ? 'Some inputs are not numbers' : 'The request cannot be made', errors: req.errors }, req.toInput, focus);
    done('problem');
    return;
  }
  const seq = ++app.seq;
  // (A re-plan of an edit is drawn in place within a frame or two: no busy note, whose coming and
  // going would move, and repaint, the whole results column on every step of a drag.)
  if (!app.editing) setBusy(true, id, req.endpoint);
  try {
    const t0 = performance.now();
    const { data, text } = await api.post(req.endpoint, req.body);
    if (seq !== app.seq) return;
    const t1 = performance.now();
    const res = { endpoint: req.endpoint, request: req.body, response: data, text, unsent: req.unsent ?? [], ...extra };
    app.results[id] = res;
    app.failed[id] = false;
    if (app.emptyFor === id) app.emptyFor = null;
    activate(id);
    panel.render(res);
    showUnsent(id, res.unsent);
    // One column (tablet, phone): the results sit below the form; an action brings them into view,
    // after the busy note has gone (its removal would move what is shown: scroll anchoring).
    if (focus && window.matchMedia('(max-width: 1100px)').matches) {
      setBusy(false);
      $('results').scrollIntoView({ block: 'start' });
    }
    updateStale();
    // Measured for docs/web.md: the API's answer and the page's render of it.
    app.timing[id] = { requestMs: t1 - t0, renderMs: performance.now() - t1 };
    done('ok');
  } catch (e) {
    if (seq !== app.seq) return;
    if (!(e instanceof ApiProblem)) throw e;
    fail(id, req.inUnits ? req.inUnits(e.problem) : e.problem, req.toInput, focus);
    done('problem');
  } finally {
    if (seq === app.seq && !app.editing) setBusy(false);
  }
}

// The fields the form shows filled in that the action did not send, and why (fields.js `unsent`).
function showUnsent(id, unsent) {
  const note = $(`${id}-unsent`);
  if (!note) return;
  setHidden(note, unsent.length === 0);
  if (unsent.length === 0) {
    setText(note, '');
    return;
  }
  note.replaceChildren();
  const labelOf = (u) => (form.elements[u.key]?.labels?.[0]?.textContent ?? u.key).replace(/\s+/g, ' ').trim();
  note.append('Not applied: ', unsent.map((u) => `${labelOf(u)} = ${u.text} (${u.reason})`).join('; '), '.');
}

function fail(id, problem, toInput, focus) {
  app.failed[id] = true;
  if (!app.results[id]) PANELS[id].clear();
  showTabs();
  const first = showProblem(form, banner, problem, toInput);
  listInvalid(id);
  if (focus) (first && first.tagName !== 'FIELDSET' ? first : banner.hidden ? null : banner)?.focus();
  updateStale();
}

const BUSY_TEXT = { plan: 'Planning', simulate: 'Simulating', compare: 'Comparing', montecarlo: 'Running the Monte-Carlo' };

// A request in flight: its button and the results area say so (the previous result stays until the answer).
function setBusy(busy, id, endpoint) {
  form.setAttribute('aria-busy', String(busy));
  $('results').setAttribute('aria-busy', String(busy));
  for (const b of document.querySelectorAll('[data-action]')) {
    const on = busy && (!id || b.dataset.action === id);
    b.classList.toggle('busy', on);
    if (on) b.setAttribute('aria-busy', 'true');
    else b.removeAttribute('aria-busy');
  }
  const note = $('busy');
  note.hidden = !busy;
  note.textContent = busy ? `${BUSY_TEXT[id] ?? 'Working'}… POST ${endpoint ?? ''}` : '';
}

// A result is stale when the inputs differ from those it was made with (a replay has its own).
export function updateStale() {
  const hash = stateToHash(app.state);
  for (const [id, panel] of Object.entries(PANELS)) {
    const res = app.results[id];
    const failed = Boolean(res && app.failed[id]);
    panel.stale.dataset.text ??= panel.stale.textContent;
    setText(panel.stale, failed ? 'Not updated: the inputs were refused, by the page or the API (the errors are marked at them); this is the result of earlier inputs' : panel.stale.dataset.text);
    setHidden(panel.stale, !res || (!failed && (res.replay !== undefined || res.hash === hash)));
  }
}