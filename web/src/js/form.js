// The form <-> the state: writing the state into the inputs, reading it back (exactly as typed),
// the legs table, which inputs apply under the choices made (the others are hidden and disabled),
// the presets, and saving the state (localStorage and the URL hash) on every edit.
import { saveState, stateToHash, isSchedule, MAX_LEGS, LEG_KEYS, PAGE_SETTINGS } from './state.js';
import { unitsOf, readQuantity, shownAs, DEPTH_UNITS, TIME_UNITS } from './units.js';
import { REQUEST_FIELDS, holds as holdsFor } from './fields.js';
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
  for (const k of PAGE_SETTINGS) $(k).value = s[k];
  renderLegRows(s.legs, s);
  updateForm(s);
}

// The named inputs are static (index.html): looked up once, as a form's named lookup walks every
// control after each change of the form's DOM (the legs table).
const named = new Map();
const input = (k) => {
  if (!named.has(k)) named.set(k, form.elements[k]);
  return named.get(k);
};

// The state the form shows, as typed (the inputs are text: request.js parses them).
export function readForm() {
  const s = { legs: [] };
  for (const k of SIMPLE_FIELDS) {
    const e = input(k);
    s[k] = isCheckbox(e) ? (e.checked ? '1' : '0') : e.value;
  }
  s.vehicleMode = form.elements.vehicleMode.value || 'preset';
  s.thrustMode = form.elements.thrustMode.value || 'actuator';
  for (const k of PAGE_SETTINGS) s[k] = $(k).value;
  for (const row of $('legs-body').rows) {
    s.legs.push(Object.fromEntries(LEG_KEYS.map((k) => [k, row.querySelector(`[data-field="${k}"]`).value])));
  }
  return { state: s };
}

export function renderLegRows(legs, s = app.state) {
  const body = $('legs-body');
  const units = unitsOf(s);
  body.replaceChildren(...legs.map((l, i) => legRow(l, i, legs.length, units)));
  $('add-leg').disabled = legs.length >= MAX_LEGS;
}

// A row of the legs table: its four inputs (in the display units) and its actions: insert a leg after
// it, move it up or down, remove it (legActions in app.js reads data-act and data-leg).
const LEG_COLUMNS = [
  ['depth', 'target_depth_m', 'target depth', 'depth'],
  ['dwell', 'dwell_s', 'dwell', 'time'],
  ['vmax', 'max_speed_m_s', 'speed limit', 'speed'],
  ['by', 'arrive_by_s', 'arrive by', 'time'],
];
function legRow(leg, i, n, units) {
  const tr = document.createElement('tr');
  const cell = (field, key, label, kind) => {
    const td = document.createElement('td');
    const id = `leg-${i}-${field}`;
    td.innerHTML = `<label class="sr-only" for="${id}"></label><input id="${id}" type="text" inputmode="decimal" autocomplete="off" spellcheck="false"
      data-field="${field}" data-pointer="/legs/${i}/${key}" aria-describedby="${id}-err"><p class="err" id="${id}-err" hidden></p>`;
    td.querySelector('label').textContent = `Leg ${i + 1} ${label} (${unitLabel(kind, units)})`;
    const input = td.querySelector('input');
    input.value = leg[field] ?? '';
    return td;
  };
  const th = document.createElement('th');
  th.scope = 'row';
  th.textContent = String(i + 1);
  const actions = document.createElement('td');
  actions.className = 'leg-actions';
  const button = (act, text, label, disabled) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = `tiny ${act === 'remove' ? 'remove-leg' : `leg-${act}`}`;
    b.textContent = text;
    b.setAttribute('aria-label', label);
    b.title = label;
    b.disabled = disabled;
    b.dataset.act = act;
    b.dataset.leg = String(i);
    return b;
  };
  actions.append(button('up', '↑', `Move leg ${i + 1} up`, i === 0), button('down', '↓', `Move leg ${i + 1} down`, i === n - 1),
    button('insert', '+', `Insert a leg after leg ${i + 1}`, n >= MAX_LEGS), button('remove', '×', `Remove leg ${i + 1}`, n === 1));
  tr.append(th, ...LEG_COLUMNS.map((c) => cell(...c)), actions);
  return tr;
}

const unitLabel = (kind, u) => (kind === 'time' ? TIME_UNITS[u.time].label : kind === 'speed' ? DEPTH_UNITS[u.depth].speed : DEPTH_UNITS[u.depth].label);

// The unit labels of the inputs (data-unit="depth|speed|time") in the display units.
export function showUnits(s) {
  const u = unitsOf(s);
  for (const e of document.querySelectorAll('[data-unit]')) e.textContent = unitLabel(e.dataset.unit, u);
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
  for (const input of $('legs-body').querySelectorAll('[data-field="dwell"], [data-field="vmax"], [data-field="by"]')) {
    input.disabled = !schedule;
    input.title = schedule ? '' : 'A dwell, and a leg\'s own speed limit and arrive-by, apply to schedules (two legs or more); one leg takes the speed limit and arrive-by below';
  }
  // An empty leg speed limit is the request's Speed limit (below): its placeholder shows that value.
  const shared = String(s.maxSpeed ?? '').trim();
  for (const input of $('legs-body').querySelectorAll('[data-field="vmax"]')) {
    input.placeholder = shared || 'none';
    if (schedule) input.title = `empty: the Speed limit below (${shared ? `${shared} ${unitLabel('speed', unitsOf(s))}` : 'none'})`;
  }
  showUnits(s);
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
  // (the dwells as typed, in the display units: a dwell that does not read counts 0 here, and is
  // refused at its field when planned)
  const u = unitsOf(s);
  const dwell = s.legs.reduce((t, l) => t + (readQuantity(l.dwell, 'time', u).value || 0), 0);
  $('legs-info').textContent = schedule
    ? `${s.legs.length} legs → POST /api/v1/schedule${dwell > 0 ? `, dwells ${shownAs('time', u).withUnit(dwell)}` : ''}`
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
  if (app.deferTables) return; // a drag: saved once, when it ends (editor.js)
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
