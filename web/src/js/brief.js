// The printable mission brief: the plan shown, on one or two A4 pages: the date, the vehicle and its
// thrust, the units, the depth profile (the depth plot as drawn, variant B included), the legs with
// their times (since the start and, with a mission start, on the clock), deadlines and speed limits,
// the feasibility and energy figures. "Mission brief" fills #brief and opens the print dialog (print,
// or save as PDF); the print stylesheet shows only the brief.
import { el } from './results.js';
import { fmt, planKind } from './format.js';
import { unitsOf, unitsNote, readClock, clockText, showDepth, showSpeed, showTime, DEPTH_UNITS } from './units.js';
import { $, app } from './page.js';
import { plots } from './panels.js';
import { variantLabel } from './variant.js';

export function buildBrief(res = app.results.plan, now = new Date()) {
  const brief = $('brief');
  if (!res?.result) return false;
  const r = res.result;
  const u = unitsOf(res.state);
  const start = readClock(u.start).value;
  const f = r.feasibility;
  const top = res.response.plan ?? res.response.schedule;
  const clock = (t) => (start === undefined ? '' : ` · ${clockText(start, t)}`);
  const row = (label, value, key) => el('tr', { 'data-row': key }, el('th', { scope: 'row' }, label), el('td', {}, value));

  const vehicle = describeVehicle(res.state, f);
  const figures = el('table', { class: 'data brief-figures' }, el('tbody', {},
    row('Duration', `${showTime(r.duration, u.time)}${u.time === 's' ? '' : ` (${fmt(r.duration)} s)`}${start === undefined ? '' : `, ${clockText(start, 0)} → ${clockText(start, r.duration)}`}`, 'duration'),
    row('Legs', String(r.legs.length), 'legs'),
    row('Peak speed', showSpeed(r.peakSpeed, u.depth), 'peak'),
    row('Thrust impulse ∫|u| dt', `${fmt(r.energy.impulse)} N·s`, 'impulse'),
    row('Thrust squared ∫u² dt', `${fmt(r.energy.squared)} N²·s`, 'squared'),
    Number.isFinite(top?.energy_wh) ? row('Energy', `${fmt(top.energy_wh)} Wh`, 'energy-wh') : null,
    row('Hover thrust N', `${fmt(f.hover_thrust_n)} N`, 'hover'),
    row('Designed thrust', `${fmt(f.designed_thrust.min_n)} … ${fmt(f.designed_thrust.max_n)} N`, 'designed'),
    f.actuator_thrust ? row('Actuator limits', `${fmt(f.actuator_thrust.min_n)} … ${fmt(f.actuator_thrust.max_n)} N`, 'actuator') : null,
    row('Terminal speed ↓ / ↑', `${showSpeed(f.descent.terminal_speed_m_s, u.depth)} / ${showSpeed(f.ascent.terminal_speed_m_s, u.depth)}`, 'terminal'),
    row('Speed limit binds ↓ / ↑', `${f.descent.speed_limit_binds ? 'yes' : 'no'} / ${f.ascent.speed_limit_binds ? 'yes' : 'no'}`, 'binds')));

  const t = (x) => `${showTime(x, u.time)}${clock(x)}`;
  const legs = el('table', { class: 'data brief-legs' },
    el('thead', {}, el('tr', {}, ...['#', `Target (${DEPTH_UNITS[u.depth].label})`, 'Start', 'Arrival', 'Dwell', 'End', 'Speed limit', 'Arrive by (slack)', 'Kind']
      .map((h) => el('th', { scope: 'col' }, h)))),
    el('tbody', {}, r.legs.map((l) => el('tr', { 'data-leg': String(l.index) },
      el('th', { scope: 'row' }, String(l.index + 1)),
      el('td', { 'data-col': 'target' }, showDepth(l.target, u.depth).replace(/ \S+$/, '')),
      el('td', { 'data-col': 'start' }, t(l.start)),
      el('td', { 'data-col': 'arrival' }, t(l.arrival)),
      el('td', { 'data-col': 'dwell' }, showTime(l.dwell, u.time)),
      el('td', { 'data-col': 'end' }, t(l.end)),
      el('td', { 'data-col': 'limit' }, l.plan.speed_limit_m_s === undefined ? '—' : showSpeed(l.plan.speed_limit_m_s, u.depth)),
      el('td', { 'data-col': 'by' }, l.by === null || l.by === undefined ? '—' : `${showTime(l.by, u.time)} (${showTime(l.by - l.arrival, u.time)})`),
      el('td', { 'data-col': 'kind' }, planKind(l.plan.kind))))));

  const depth = plots.charts.find((c) => c.root.closest('figure')?.dataset.key === 'depth');
  const profile = depth
    ? el('img', { class: 'brief-profile', src: depth.ctx.canvas.toDataURL('image/png'), alt: `Depth profile: ${r.legs.length} legs over ${showTime(r.duration, u.time)}${app.variant ? `, with ${variantLabel(app.variant, u)}` : ''}` })
    : el('p', { class: 'note' }, 'No samples were requested: no profile to draw.');

  // (replaceChildren would write a null as the text "null": only the parts there are)
  brief.replaceChildren(...[
    el('header', { class: 'brief-head' },
      el('h1', {}, 'heave mission brief'),
      el('p', { 'data-brief': 'date' }, `Planned ${now.toISOString().slice(0, 16).replace('T', ' ')} UTC${u.start ? ` · mission start ${u.start}` : ''}`)),
    el('p', { 'data-brief': 'vehicle' }, el('strong', {}, 'Vehicle: '), vehicle),
    el('p', { 'data-brief': 'units' }, el('strong', {}, 'Units: '), `${unitsNote(u)}; thrust in N. The API's answer is SI; this brief converts.`),
    app.variant ? el('p', { 'data-brief': 'variant' }, el('strong', {}, 'Overlaid: '), `${variantLabel(app.variant, u)} (grey, dashed)`) : null,
    el('figure', {}, profile, el('figcaption', {}, `The depth plot as drawn on the page: depth z (${DEPTH_UNITS[u.depth].label}, down is down) against time since the start (${u.time === 'mmss' ? 'm:ss' : 's'}).`)),
    el('h2', {}, 'Feasibility and energy'), figures,
    el('h2', {}, 'Legs'), legs,
    el('p', { class: 'note', 'data-brief': 'source' }, `POST ${res.endpoint}; the full answer is the page's Export JSON.`)].filter(Boolean));
  return true;
}

function describeVehicle(s, f) {
  let v;
  if (s.vehicleMode === 'preset') {
    const p = app.vehicles.find((x) => x.id === s.preset);
    v = p ? `${p.name} (preset ${p.id}: a = ${fmt(p.vehicle.inertia_kg)} kg, b = ${fmt(p.vehicle.drag_kg_per_m)} kg/m, N = ${fmt(p.vehicle.net_buoyancy_n)} N)` : `preset ${s.preset}`;
  } else if (s.vehicleMode === 'coefficients') {
    v = `a = ${s.a} kg, b = ${s.b} kg/m, N = ${s.n} N`;
  } else {
    v = `m = ${s.mass} kg, added mass ${s.addedMass} kg, b = ${s.dragPhys} kg/m, W = ${s.weight} N, B = ${s.buoyancy} N`;
  }
  const name = $('savedVehicle')?.selectedOptions?.[0]?.value;
  const saved = name && s.vehicleMode !== 'preset' ? ` — saved vehicle "${name}"` : '';
  return `${v}${saved}; designed thrust ${fmt(f.designed_thrust.min_n)} … ${fmt(f.designed_thrust.max_n)} N`;
}

export function printBrief() {
  if (buildBrief()) window.print();
}
