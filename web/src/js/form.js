// The form <-> the state: writing the state into the inputs, reading it back (exactly as typed),
// the legs table, which inputs apply under the choices made (the others are hidden and disabled),
// the presets, and saving the state (localStorage and the URL hash) on every edit.
import { saveState, stateToHash, isSchedule, MAX_LEGS } from './state.js';
import { REQUEST_FIELDS, holds as holdsFor } from './fields.js';
import { fmt } from './format.js';
import { $, form, app } from './page.js';
import { updateNotes } from './notes.js';
import { updateStale } from './panels.js';

// The inputs with a name (every request field's input but the legs'), in the table's order.
export const SIMPLE_FIELDS = [...new Set(REQUEST_FIELDS.filter((r) => !r.key.startsWith('legs.')).map((r) => r.key))];
const isCheckbox = (e) => e.type === 'checkbox';

// ---- form <-> state -----------------------------------------------------------------------

export function writeForm(s) {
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

// The state the form shows, as typed (the inputs are text: request.js parses them).
export function readForm() {
  const s = { legs: [] };
  for (const k of SIMPLE_FIELDS) {
    const e = form.elements[k];
    s[k] = isCheckbox(e) ? (e.checked ? '1' : '0') : e.value;
  }
  s.vehicleMode = form.elements.vehicleMode.value || 'preset';
  s.thrustMode = form.elements.thrustMode.value || 'actuator';
  for (const row of $('legs-body').rows) {
    const depth = row.querySelector('[data-field="depth"]');
    const dwell = row.querySelector('[data-field="dwell"]');
    s.legs.push({ depth: depth.value, dwell: dwell.value });
  }
  return { state: s };
}

export function renderLegRows(legs) {
  const body = $('legs-body');
  body.replaceChildren(...legs.map((l, i) => legRow(l, i, legs.length)));
  $('add-leg').disabled = legs.length >= MAX_LEGS;
}

function legRow(leg, i, n) {
  const tr = document.createElement('tr');
  const cell = (field, pointer, label, value) => {
    const td = document.createElement('td');
    const id = `leg-${i}-${field}`;
    td.innerHTML = `<label class="sr-only" for="${id}"></label><input id="${id}" type="text" inputmode="decimal" autocomplete="off" spellcheck="false"
      data-field="${field}" data-pointer="${pointer}" aria-describedby="${id}-err"><p class="err" id="${id}-err" hidden></p>`;
    td.querySelector('label').textContent = `Leg ${i + 1} ${label}`;
    const input = td.querySelector('input');
    input.value = value;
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
export function updateForm(s) {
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
  const holds = (cond) => holdsFor(s, cond);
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

export function ensurePresetOption(id) {
  const select = form.elements.preset;
  if (![...select.options].some((o) => o.value === id)) select.add(new Option(id, id));
}

export function populatePresets() {
  const select = form.elements.preset;
  const current = app.state.preset;
  select.replaceChildren(...app.vehicles.map((v) => new Option(`${v.name}`, v.id)));
  ensurePresetOption(current);
  select.value = current;
}

// Copies a preset's numbers into the coefficient and physical inputs (so that switching to them
// starts from the preset); with `thrust`, also its suggested actuator limits and margin.
export function applyPreset(id, { thrust }) {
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

export function persist() {
  saveState(app.state, localStorage);
  const hash = stateToHash(app.state);
  if (location.hash !== hash) history.replaceState(null, '', hash);
}

export function onEdit(e) {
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

export function editLegs(fn, focusIndex) {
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