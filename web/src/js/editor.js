// The profile editor: every edit of the legs (the table's buttons, the yo-yo generator, the handles
// on the depth plot, undo and redo) goes through applyLegs(), which writes the legs into the form,
// records the edit in the history and re-plans. Re-planning is serialised: while a plan request is in
// flight, further edits only mark the plan as wanted again, and the latest legs are planned when the
// answer is in, so a drag never queues requests nor blocks the page.
//
// On the depth plot, each leg has a handle at its arrival (drag up and down: the target depth) and,
// in a schedule, one at the end of its dwell (drag sideways: the dwell). A handle is a focusable
// button: arrows move it (Shift: 10 times, Alt: a tenth), Delete removes the leg; the bar above the
// plot moves the selected leg earlier or later, inserts one after it or removes it. Shift+click on the
// plot inserts a leg at that depth after the leg flying at that time (a double click resets the zoom).
import uPlot from '../vendor/uplot.js';
import { LEG_KEYS, MAX_LEGS } from './state.js';
import { insertLeg, deleteLeg, moveLeg, setLeg, cloneLegs, createHistory, yoyoLegs } from './profile.js';
import { unitsOf, readQuantity, readClock, depthText, timeText, DEPTH_UNITS } from './units.js';
import { $, app } from './page.js';
import { readForm, renderLegRows, updateForm, persist, writeForm } from './form.js';
import { run, updateStale, plots, afterPlanRender, renderPlanTables } from './panels.js';

export const editor = {
  history: null,
  selected: null, // index of the leg selected on the plot
  drag: null, // { leg, kind: 'depth'|'dwell', pointerId }
  planning: false,
  wanted: false,
  edits: 0, // edits applied, for the tests
  replans: 0, // plans requested by edits
  editAt: null, // performance.now() of the first edit the plan on screen does not show yet
  latencies: [], // edit -> replot times [ms] (docs/web.md): from an edit to the plan drawn with it
};

const legsNow = () => readForm().state.legs;

export function initHistory(legs) {
  editor.history = createHistory(cloneLegs(legs));
  updateUndo();
}

function updateUndo() {
  $('undo').disabled = !editor.history?.canUndo;
  $('redo').disabled = !editor.history?.canRedo;
}

// Writes `legs` into the form and the state, records the edit (unless `record` is false: a drag
// records once, when it ends) and re-plans.
// `cell` {index, field}: only that input changed (a drag), so the rows are not rebuilt.
export function applyLegs(legs, { record = true, focus = null, replan = true, cell = null } = {}) {
  // (One cell of a drag: the state is the form's already, every input event keeps it so; reading the
  // whole form, 400 leg inputs, at every pointer move would be most of the move's work.)
  const s = cell ? { ...app.state } : readForm().state;
  s.legs = cloneLegs(legs).slice(0, MAX_LEGS);
  app.state = s;
  if (cell) {
    const input = $(`leg-${cell.index}-${cell.field}`);
    if (input) input.value = s.legs[cell.index][cell.field];
  } else {
    renderLegRows(s.legs, s);
    updateForm(s);
  }
  persist();
  if (!app.deferTables) updateStale();
  if (record) editor.history.push(cloneLegs(s.legs));
  updateUndo();
  editor.edits += 1;
  editor.editAt ??= performance.now();
  if (focus !== null) $(`leg-${Math.min(focus.index, s.legs.length - 1)}-${focus.field ?? 'depth'}`)?.focus();
  if (replan) replanSoon();
}

// Records typed edits of the table (on change, i.e. when a cell is left) without re-planning: typing
// plans on Enter or Plan, as in the rest of the form.
export function recordTyped() {
  if (editor.history.push(cloneLegs(legsNow()))) updateUndo();
}

export function undo() {
  const legs = editor.history.undo();
  if (legs) applyLegs(legs, { record: false });
  updateUndo();
}

export function redo() {
  const legs = editor.history.redo();
  if (legs) applyLegs(legs, { record: false });
  updateUndo();
}

export async function replanSoon() {
  if (editor.planning) {
    editor.wanted = true;
    return;
  }
  editor.planning = true;
  try {
    do {
      editor.wanted = false;
      editor.replans += 1;
      const since = editor.editAt;
      editor.editAt = null;
      app.editing = true;
      try {
        await run('plan', { focus: false });
      } finally {
        app.editing = false;
      }
      if (since !== null) editor.latencies.push(performance.now() - since);
    } while (editor.wanted);
  } finally {
    editor.planning = false;
  }
}

// The table's row buttons (data-act on a button of row data-leg).
export function legAction(act, i) {
  const legs = legsNow();
  if (act === 'remove') applyLegs(deleteLeg(legs, i), { focus: { index: i } });
  else if (act === 'up') applyLegs(moveLeg(legs, i, i - 1), { focus: { index: i - 1 } });
  else if (act === 'down') applyLegs(moveLeg(legs, i, i + 1), { focus: { index: i + 1 } });
  else if (act === 'insert') applyLegs(insertLeg(legs, i + 1, { ...legs[i], by: '' }), { focus: { index: i + 1 } });
}

export function addLeg() {
  const legs = legsNow();
  const last = legs[legs.length - 1];
  const u = unitsOf(app.state);
  const d = readQuantity(last?.depth, 'depth', u).value;
  const depth = Number.isFinite(d) ? depthText(d + 5 * DEPTH_UNITS[u.depth].toSI, u.depth) : '';
  applyLegs(insertLeg(legs, legs.length, { depth, dwell: last?.dwell || '0' }), { focus: { index: legs.length } });
}

// ---- the yo-yo generator ------------------------------------------------------------------

const YOYO = { top: 'yoyoTop', bottom: 'yoyoBottom', cycles: 'yoyoCycles', dwell: 'yoyoDwell', vmax: 'yoyoVmax' };

export function fillYoyo() {
  const u = unitsOf(app.state);
  const kinds = { top: 'depth', bottom: 'depth', dwell: 'time', dwellTop: 'time', vmax: 'speed' };
  const read = (key, text) => {
    if (key === 'cycles') return /^\d+$/.test(text) ? { value: Number(text) } : { error: 'must be a whole number' };
    const r = readQuantity(text, kinds[key], u);
    return r.message ? { error: r.message } : r;
  };
  const input = Object.fromEntries(Object.entries(YOYO).map(([k, id]) => [k, $(id).value]));
  const out = yoyoLegs(input, { maxLegs: MAX_LEGS, read });
  for (const id of Object.values(YOYO)) showFieldError(id, null);
  if (out.errors) {
    for (const e of out.errors) showFieldError(YOYO[e.key], e.message);
    $(YOYO[out.errors[0].key]).focus();
    return false;
  }
  applyLegs(out.legs);
  return true;
}

function showFieldError(id, message) {
  const input = $(id), slot = $(`${id}-err`);
  if (!input || !slot) return;
  slot.hidden = !message;
  slot.textContent = message ?? '';
  if (message) input.setAttribute('aria-invalid', 'true');
  else input.removeAttribute('aria-invalid');
}

// ---- the handles on the depth plot ----------------------------------------------------------

let layer = null; // the handles' container, inside the depth plot's overlay
let shown = null; // the result the handles stand for
const hooked = new WeakSet(); // the plots whose draw hook places the handles

function depthChart() {
  return plots.charts.find((u) => u.root.closest('figure')?.dataset.key === 'depth') ?? null;
}

// Called after every render of the Plan panel: the handles of the result's legs.
export function placeHandles(res) {
  shown = res;
  const u = depthChart();
  if (!u || !res?.result) {
    layer = null;
    showBar();
    return;
  }
  const r = res.result;
  const schedule = r.kind === 'schedule';
  const u0 = unitsOf(res.state);
  // The handles: those of the plot kept (an update) when there are as many, else new ones.
  const wanted = r.legs.length * (schedule ? 2 : 1);
  const old = u.over.querySelector(':scope > .edit-layer');
  if (old && old.childElementCount === wanted) {
    layer = old;
  } else {
    old?.remove();
    layer = document.createElement('div');
    layer.className = 'edit-layer';
    r.legs.forEach((leg, i) => {
      layer.append(handle('depth', i));
      if (schedule) layer.append(handle('dwell', i));
    });
    u.over.append(layer);
  }
  // A plot with handles is a group of controls, not a picture (an img's children are presentational:
  // axe's nested-interactive rule); its label still describes the plot.
  u.root.parentElement?.setAttribute('role', 'group');
  const buttons = layer.children;
  r.legs.forEach((leg, i) => {
    const k = schedule ? 2 * i : i;
    label(buttons[k], leg.arrival, leg.target,
      `Leg ${i + 1} target depth ${depthText(leg.target, u0.depth)} ${DEPTH_UNITS[u0.depth].label}: arrows move it, Delete removes the leg`);
    if (schedule) label(buttons[k + 1], leg.end, leg.target, `Leg ${i + 1} dwell ${timeText(leg.dwell, u0.time)}: left and right arrows change it`);
  });
  // Once per plot (an update keeps the plot): Shift+click inserts, and the handles' positions follow
  // the plot's scales on every draw (first draw, zoom, resize, new data).
  if (!hooked.has(u)) {
    hooked.add(u);
    u.over.addEventListener('click', (e) => { if (e.shiftKey) insertAt(u, e); });
    (u.hooks.draw ??= []).push(() => positionHandles(u, u.over.querySelector(':scope > .edit-layer')));
  }
  positionHandles(u, layer);
  showBar();
}

// A handle's leg time and depth (SI) are properties, not attributes: 200 attribute writes per plan
// would each be a DOM mutation; its label is rewritten only when it changes.
function label(b, t, z, text) {
  b.classList.toggle('selected', editor.selected === Number(b.dataset.leg));
  if (b.dataset.label !== text) {
    b.dataset.label = text;
    b.setAttribute('aria-label', text);
    b.title = text;
  }
  b.legT = t;
  b.legZ = z;
}

function handle(kind, i) {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = `handle handle-${kind}`;
  b.dataset.leg = String(i);
  b.dataset.kind = kind;
  b.addEventListener('pointerdown', (e) => startDrag(e, kind, i));
  b.addEventListener('keydown', (e) => handleKey(e, kind, i));
  b.addEventListener('focus', () => select(i));
  b.addEventListener('click', (e) => e.stopPropagation());
  b.addEventListener('mousemove', (e) => { if (editor.drag) e.stopPropagation(); });
  return b;
}

// The depth plot's y in metres: its values are in the display unit of the plan shown (plotunits.js).
const plotToSI = () => DEPTH_UNITS[unitsOf(shown?.state).depth].toSI;

function positionHandles(u, own) {
  if (!own?.isConnected) return;
  // The plot area's size from uPlot's own numbers (reading the layout would force one).
  const w = u.bbox.width / uPlot.pxRatio, h = u.bbox.height / uPlot.pxRatio;
  const d = editor.drag;
  const toSI = plotToSI();
  for (const b of own.children) {
    let x = u.valToPos(b.legT, 'x'), y = u.valToPos(b.legZ / toSI, 'y');
    // The handle being dragged stays under the pointer while the plans catch up.
    if (d && d.at && Number(b.dataset.leg) === d.leg && b.dataset.kind === d.kind) {
      if (d.kind === 'depth') y = d.at;
      else x = d.at;
    }
    // (Before the plot's first draw its scales are not set yet: the draw hook places them then.)
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    // Written only when moved: most handles stay put while one leg is dragged.
    const off = x < -1 || x > w + 1 || y < -1 || y > h + 1;
    if (b.hidden !== off) b.hidden = off;
    if (b.atX !== x) { b.atX = x; b.style.left = `${x}px`; }
    if (b.atY !== y) { b.atY = y; b.style.top = `${y}px`; }
  }
}

function select(i) {
  editor.selected = i;
  for (const h of layer?.querySelectorAll('.handle') ?? []) h.classList.toggle('selected', Number(h.dataset.leg) === i);
  showBar();
}

// The bar is always there (no layout shift under a drag); its buttons act on the selected leg.
function showBar() {
  const i = editor.selected;
  const n = shown?.result?.legs.length ?? 0;
  if (i === null || i >= n) {
    $('edit-leg').textContent = 'Select a handle on the depth plot to edit its leg';
    for (const id of ['edit-earlier', 'edit-later', 'edit-delete', 'edit-insert']) $(id).disabled = true;
    return;
  }
  $('edit-leg').textContent = `Leg ${i + 1} of ${n}`;
  $('edit-earlier').disabled = i === 0;
  $('edit-later').disabled = i >= n - 1;
  $('edit-delete').disabled = n <= 1;
  $('edit-insert').disabled = n >= MAX_LEGS;
}

export function barAction(act) {
  const i = editor.selected;
  if (i === null) return;
  const legs = legsNow();
  if (act === 'earlier') { editor.selected = Math.max(0, i - 1); applyLegs(moveLeg(legs, i, i - 1)); }
  else if (act === 'later') { editor.selected = Math.min(legs.length - 1, i + 1); applyLegs(moveLeg(legs, i, i + 1)); }
  else if (act === 'delete') { editor.selected = Math.min(i, legs.length - 2); applyLegs(deleteLeg(legs, i)); }
  else if (act === 'insert') { editor.selected = i + 1; applyLegs(insertLeg(legs, i + 1, { ...legs[i], by: '' })); }
}

// A step of a handle's value in display units: 1 (Shift 10, Alt 0.1).
const stepOf = (e) => (e.shiftKey ? 10 : e.altKey ? 0.1 : 1);

function handleKey(e, kind, i) {
  const legs = legsNow();
  const u = unitsOf(app.state);
  if (e.key === 'Delete' || e.key === 'Backspace') {
    e.preventDefault();
    if (legs.length > 1) {
      editor.selected = Math.min(i, legs.length - 2);
      applyLegs(deleteLeg(legs, i));
    }
    return;
  }
  const dir = kind === 'depth' ? { ArrowDown: 1, ArrowUp: -1 }[e.key] : { ArrowRight: 1, ArrowLeft: -1 }[e.key];
  if (!dir) return;
  e.preventDefault();
  if (kind === 'depth') {
    const z = readQuantity(legs[i].depth, 'depth', u).value ?? shown?.result?.legs[i]?.target ?? 0;
    const next = z + dir * stepOf(e) * DEPTH_UNITS[u.depth].toSI;
    applyLegs(setLeg(legs, i, { depth: depthText(roundTo(next, u), u.depth) }));
  } else {
    const d = readQuantity(legs[i].dwell, 'time', u).value ?? 0;
    applyLegs(setLeg(legs, i, { dwell: timeText(Math.max(0, round6(d + dir * stepOf(e))), u.time) }));
  }
  refocus(kind, i);
}

// The handle of the same leg again once the plan is redrawn (a render replaces the handles).
function refocus(kind, i) {
  // After the redrawn plot's first draw has placed (and shown) the new handles.
  const again = () => requestAnimationFrame(() => layer?.querySelector(`.handle[data-leg="${i}"][data-kind="${kind}"]`)?.focus({ preventScroll: true }));
  afterPlanRender.once = again;
}

// Depths dragged or typed with arrows are rounded to a hundredth of the display unit.
function roundTo(metres, u) {
  const k = DEPTH_UNITS[u.depth].toSI;
  return (Math.round((metres / k) * 100) / 100) * k;
}
const round6 = (x) => Math.round(x * 1e6) / 1e6;

function startDrag(e, kind, i) {
  if (e.button !== 0) return;
  // Not a zoom of the plot (uPlot drags on mousedown, which a cancelled pointerdown suppresses).
  e.preventDefault();
  e.stopPropagation();
  e.currentTarget.focus({ preventScroll: true });
  // The handle holds the pointer for the whole drag, and its moves stop there (handle()): the plots'
  // cursor and live legends (uPlot listens on the plot) are not redrawn under every step.
  e.currentTarget.setPointerCapture?.(e.pointerId);
  select(i);
  editor.drag = { leg: i, kind, pointerId: e.pointerId, moved: false };
  app.deferTables = true;
  const move = (ev) => {
    if (ev.pointerId !== editor.drag?.pointerId) return;
    dragTo(ev);
  };
  const up = (ev) => {
    if (ev.pointerId !== editor.drag?.pointerId) return;
    window.removeEventListener('pointermove', move);
    window.removeEventListener('pointerup', up);
    window.removeEventListener('pointercancel', up);
    const { moved } = editor.drag;
    editor.drag = null;
    app.deferTables = false;
    persist();
    updateStale();
    if (app.tablesPending) setTimeout(() => { if (app.tablesPending) renderPlanTables(app.tablesPending); }, 0);
    if (moved) {
      editor.history.push(cloneLegs(legsNow()));
      updateUndo();
    }
  };
  window.addEventListener('pointermove', move);
  window.addEventListener('pointerup', up);
  window.addEventListener('pointercancel', up);
}

function dragTo(ev) {
  const u = depthChart();
  if (!u) return;
  const box = u.over.getBoundingClientRect();
  const { leg: i, kind } = editor.drag;
  const legs = app.state.legs;
  const units = unitsOf(app.state);
  const h = layer?.querySelector(`.handle[data-leg="${i}"][data-kind="${kind}"]`);
  if (kind === 'depth') {
    const y = Math.max(0, Math.min(box.height, ev.clientY - box.top));
    const z = roundTo(u.posToVal(y, 'y') * plotToSI(), units);
    const text = depthText(z, units.depth);
    if (text === legs[i].depth) return;
    if (h) { h.atY = y; h.style.top = `${y}px`; }
    editor.drag.at = y;
    editor.drag.moved = true;
    applyLegs(setLeg(legs, i, { depth: text }), { record: false, cell: { index: i, field: 'depth' } });
  } else {
    const leg = shown?.result?.legs[i];
    if (!leg) return;
    const x = Math.max(0, Math.min(box.width, ev.clientX - box.left));
    const t = u.posToVal(x, 'x');
    // A tenth of a second: a dwell dragged on a plot of minutes needs no finer grain.
    const dwell = Math.max(0, Math.round((t - leg.arrival) * 10) / 10);
    const text = timeText(dwell, units.time);
    if (text === legs[i].dwell) return;
    if (h) { h.atX = x; h.style.left = `${x}px`; }
    editor.drag.at = x;
    editor.drag.moved = true;
    applyLegs(setLeg(legs, i, { dwell: text }), { record: false, cell: { index: i, field: 'dwell' } });
  }
}

function insertAt(u, e) {
  const r = shown?.result;
  if (!r) return;
  const box = u.over.getBoundingClientRect();
  const t = u.posToVal(e.clientX - box.left, 'x');
  const units = unitsOf(app.state);
  const z = roundTo(u.posToVal(e.clientY - box.top, 'y') * plotToSI(), units);
  // After the last leg that has started by t.
  let after = -1;
  r.legs.forEach((leg, i) => { if (leg.start <= t) after = i; });
  const legs = legsNow();
  if (legs.length >= MAX_LEGS) return;
  editor.selected = after + 1;
  applyLegs(insertLeg(legs, after + 1, { depth: depthText(z, units.depth), dwell: legs[Math.max(0, after)]?.dwell || '0' }));
}

export { LEG_KEYS };

// ---- display units --------------------------------------------------------------------------
// Switching a unit rewrites every typed value that has one (start, legs, limits, arrive-by, envelope) in the
// new unit (depthText/timeText: 10 significant digits), then re-plans; a value that does not read as a
// number is left as typed, for its field to refuse.
// Ten digits move a value by up to 5e-10 of itself, so converting back would not always give the
// text typed (50 m -> 164.0419948 ft -> 50.00000002 m). The text as typed is therefore remembered
// with its unit: switching back to that unit restores it, as long as the field still holds exactly
// the converted text (any edit forgets it).
const typedBeforeSwitch = new Map(); // field -> { unit, text, shown }
export function changeUnits() {
  const { state: next } = readForm();
  const before = unitsOf(app.state), after = unitsOf(next);
  const unitOf = (kind, u) => (kind === 'time' ? u.time : u.depth);
  const convert = (field, text, kind) => {
    const r = readQuantity(text, kind, before);
    if (r.value === undefined) { typedBeforeSwitch.delete(field); return text; }
    const remembered = typedBeforeSwitch.get(field);
    const typed = remembered && remembered.shown === text ? remembered : { unit: unitOf(kind, before), text };
    const shown = typed.unit === unitOf(kind, after) ? typed.text
      : kind === 'time' ? timeText(r.value, after.time) : depthText(r.value, after.depth);
    typedBeforeSwitch.set(field, { unit: typed.unit, text: typed.text, shown });
    return shown;
  };
  for (const [key, kind] of [['z0', 'depth'], ['v0', 'speed'], ['maxSpeed', 'speed'], ['arriveBy', 'time'],
    ['envMin', 'depth'], ['envMax', 'depth'], ['envSeabed', 'depth'], ['envAltitude', 'depth']]) next[key] = convert(key, next[key], kind);
  for (const [id, kind] of [['yoyoTop', 'depth'], ['yoyoBottom', 'depth'], ['yoyoDwell', 'time'], ['yoyoVmax', 'speed']]) $(id).value = convert(id, $(id).value, kind);
  next.legs = next.legs.map((l, i) => ({
    depth: convert(`leg${i}.depth`, l.depth, 'depth'), dwell: convert(`leg${i}.dwell`, l.dwell, 'time'),
    vmax: convert(`leg${i}.vmax`, l.vmax, 'speed'), by: convert(`leg${i}.by`, l.by, 'time'),
  }));
  app.state = next;
  writeForm(next);
  persist();
  editor.history.reset(cloneLegs(next.legs));
  updateUndo();
  replanSoon();
}

// The mission start is a page setting: refused at its field when it is not a time of day; the
// legs table shows its clock times once the plan is redrawn.
export function checkMissionStart() {
  const r = readClock($('missionStart').value);
  showFieldError('missionStart', r.message ?? null);
  if (!r.message && app.results.plan) replanSoon();
}
