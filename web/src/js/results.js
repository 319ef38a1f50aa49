// API results -> one shape for display, and the summary cards and tables. A plan is shown as a
// schedule of one leg, so the plots, cards and exports need no special case. Depths, speeds and
// times are shown in the display units `u` (unitsOf(state): m or ft, s or mm:ss; forces stay N);
// every card and cell keeps the API's SI value in data-value.
import { fmt, withUnit, longDuration, planKind, phaseKind } from './format.js';
import { DEFAULT_UNITS, shownAs } from './units.js';

// r = { kind: 'plan'|'schedule', duration, planKind|null, switchTimes (absolute, s), peakSpeed,
//       speedLimit|null, energy: {impulse, squared}, start, phases (absolute), legs, feasibility, samples }
export function normalize(endpoint, response) {
  const f = response.feasibility;
  if (endpoint.endsWith('/plan')) {
    const p = response.plan;
    return {
      kind: 'plan', duration: p.duration_s, planKind: p.kind, switchTimes: p.switch_times_s,
      peakSpeed: p.peak_speed_m_s, speedLimit: p.speed_limit_m_s ?? null,
      energy: { impulse: p.energy_thrust_impulse_n_s, squared: p.energy_thrust_squared_n2_s },
      start: p.start, phases: p.phases,
      legs: [{ index: 0, start: 0, arrival: p.duration_s, end: p.duration_s, dwell: 0, target: p.target_depth_m,
        energy: { impulse: p.energy_thrust_impulse_n_s, squared: p.energy_thrust_squared_n2_s }, plan: p }],
      feasibility: f, samples: response.samples ?? null,
    };
  }
  const s = response.schedule;
  const legs = s.legs.map((l, i) => ({
    index: i, start: l.start_s, arrival: l.arrival_s, end: l.end_s, dwell: l.dwell_s, target: l.target_depth_m, by: l.arrive_by_s ?? null,
    energy: { impulse: l.energy_thrust_impulse_n_s, squared: l.energy_thrust_squared_n2_s }, plan: l.plan,
  }));
  return {
    kind: 'schedule', duration: s.duration_s, planKind: null,
    switchTimes: legs.flatMap((l) => l.plan.switch_times_s.map((t) => l.start + t)),
    peakSpeed: Math.max(0, ...legs.map((l) => l.plan.peak_speed_m_s)),
    speedLimit: legs.find((l) => l.plan.speed_limit_m_s !== undefined)?.plan.speed_limit_m_s ?? null,
    energy: { impulse: s.energy_thrust_impulse_n_s, squared: s.energy_thrust_squared_n2_s },
    start: legs[0]?.plan.start ?? { depth_m: 0, velocity_m_s: 0 },
    phases: legs.flatMap((l) => l.plan.phases.map((p) => ({ ...p, start_s: p.start_s + l.start, end_s: p.end_s + l.start }))),
    legs, feasibility: f, samples: response.samples ?? null,
  };
}

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null) continue;
    if (k === 'class') e.className = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  e.append(...children.flat().filter((c) => c !== null && c !== undefined && c !== false));
  return e;
}

// Puts `nodes` in `container` in place of its children, keeping each child equal to its new node
// (isEqualNode): a re-plan that changes one figure re-lays out one card, not the row.
export function patchChildren(container, nodes) {
  const old = [...container.children];
  if (old.length !== nodes.length || container.childNodes.length !== old.length) {
    container.replaceChildren(...nodes);
    return;
  }
  nodes.forEach((n, i) => { if (!old[i].isEqualNode(n)) old[i].replaceWith(n); });
}

// A card: label, value (full value in data-value and title), optional sub line.
export function card(key, label, text, value, sub) {
  return el('div', { class: 'card', 'data-card': key },
    el('div', { class: 'card-label' }, label),
    el('div', { class: 'card-value', 'data-value': value === undefined ? undefined : JSON.stringify(value), title: value === undefined ? undefined : String(value) }, text),
    sub ? el('div', { class: 'card-sub' }, sub) : null);
}

export function renderSummary(container, r, u = DEFAULT_UNITS) {
  const depth = shownAs('depth', u), speed = shownAs('speed', u), time = shownAs('time', u);
  const dwell = r.legs.reduce((t, l) => t + l.dwell, 0);
  const sub = [u.time === 'mmss' ? null : longDuration(r.duration), r.kind === 'schedule' ? (dwell > 0 ? `${time.withUnit(dwell)} dwell` : 'no dwell') : `to ${depth.withUnit(r.legs[0].target)}`];
  const cards = [card('duration', 'Duration', time.withUnit(r.duration), r.duration, sub.filter(Boolean).join(' · '))];
  if (r.kind === 'plan') {
    const seq = r.phases.map((p) => phaseKind(p.kind)).join(' → ');
    cards.push(card('kind', 'Plan kind', planKind(r.planKind), r.planKind, seq && seq !== planKind(r.planKind) ? seq : null));
    cards[cards.length - 1].classList.add('wide');
  } else {
    const kinds = r.legs.map((l) => l.plan.kind);
    const cruise = kinds.filter((k) => k === 'accelerate_cruise_brake').length;
    cards.push(card('kind', 'Schedule', `${r.legs.length} legs`, r.legs.length, `${cruise} with a cruise`));
  }
  const sw = r.switchTimes;
  const times = (list) => (u.time === 'mmss' ? list.map(time.text).join(', ') : `${list.map(time.text).join(', ')} s`);
  const swText = sw.length === 0 ? 'none' : sw.length <= 3 ? times(sw) : `${sw.length} switches`;
  cards.push(card('switches', 'Switch times', swText, sw, sw.length > 3 ? `${time.text(sw[0])} … ${time.withUnit(sw[sw.length - 1])}` : 'thrust switches'));
  cards.push(card('peak', 'Peak speed', speed.withUnit(r.peakSpeed), r.peakSpeed,
    r.speedLimit !== null ? `limit ${speed.withUnit(r.speedLimit)}` : 'no speed limit'));
  cards.push(card('impulse', 'Energy ∫|u| dt', withUnit(r.energy.impulse, 'N·s'), r.energy.impulse, 'thrust impulse'));
  cards.push(card('squared', 'Energy ∫u² dt', withUnit(r.energy.squared, 'N²·s'), r.energy.squared, 'thrust squared'));
  patchChildren(container, cards);
}

// Per-leg table of a schedule; `onZoom(leg)` zooms the plots to a leg; `extra`: more columns
// [{ head, cell(leg) -> td }] before the zoom button (the arrive-by and clock times: times.js).
export function renderLegs(table, r, onZoom, extra = [], u = DEFAULT_UNITS) {
  const depth = shownAs('depth', u), speed = shownAs('speed', u), time = shownAs('time', u);
  const heads = [['#'], ['Target', depth], ['Start', time], ['Arrival', time], ['Travel', time], ['Dwell', time], ['End', time],
    ['Kind', null, 'text'], ['Switches', time, 'text'], ['Peak', speed], ['∫|u| dt', { unit: 'N·s' }], ['∫u² dt', { unit: 'N²·s' }], ['']];
  const head = el('thead', {}, el('tr', {},
    ...heads.map(([h, q, cls]) => el('th', { scope: 'col', class: cls }, q ? `${h} (${q.unit})` : h))));
  if (extra.length > 0) head.firstChild.lastChild.before(...extra.map((c) => el('th', { scope: 'col', class: 'text' }, c.head)));
  const rows = r.legs.map((l) => el('tr', { 'data-leg': String(l.index), class: l.target < 0 ? 'warn' : undefined },
    el('th', { scope: 'row' }, String(l.index + 1)),
    l.target < 0
      ? el('td', { 'data-value': JSON.stringify(l.target), title: `${l.target} m: above the surface`, class: 'above-surface' }, `${depth.text(l.target)} ⚠ above the surface`)
      : num(l.target, undefined, depth),
    num(l.start, undefined, time), num(l.arrival, 'arrival', time), num(l.plan.duration_s, undefined, time), num(l.dwell, undefined, time), num(l.end, undefined, time),
    el('td', { class: 'text', 'data-col': 'kind', 'data-value': JSON.stringify(l.plan.kind) }, planKind(l.plan.kind)),
    el('td', { class: 'text', 'data-col': 'switches', 'data-value': JSON.stringify(l.plan.switch_times_s.map((t) => l.start + t)) }, l.plan.switch_times_s.length ? l.plan.switch_times_s.map((t) => time.text(l.start + t)).join(', ') : '—'),
    num(l.plan.peak_speed_m_s, undefined, speed), num(l.energy.impulse), num(l.energy.squared),
    ...extra.map((c) => c.cell(l)),
    el('td', {}, el('button', { type: 'button', class: 'tiny', title: `Zoom the plots to leg ${l.index + 1}`, onclick: () => onZoom(l) }, 'zoom'))));
  table.replaceChildren(head, el('tbody', {}, rows));
}

// A cell of an SI value `v`, shown by `q` (shownAs: a depth, speed or time in the display units;
// default: the number as it is). data-value and the title keep the SI value.
export function num(v, key, q = null) {
  return el('td', { 'data-value': JSON.stringify(v), 'data-col': key, title: String(v) }, q ? q.text(v) : fmt(v));
}

export function renderFeasibility(table, r, u = DEFAULT_UNITS) {
  const f = r.feasibility;
  const depth = shownAs('depth', u), speed = shownAs('speed', u);
  // `q`: how the row's values are shown (a length or a speed in the display units), or a unit (N).
  const row = (label, q, d, a, key) => el('tr', { 'data-row': key },
    el('th', { scope: 'row' }, label, q ? el('span', { class: 'unit' }, ` ${q.unit ?? q}`) : null),
    typeof d === 'string' ? el('td', {}, d) : num(d, undefined, q?.text ? q : null), typeof a === 'string' ? el('td', {}, a) : num(a, undefined, q?.text ? q : null));
  const binds = (dir) => (dir.speed_limit_binds ? 'yes' : 'no');
  const cruise = (dir, k) => (dir.speed_limit_binds ? dir[k] : '—');
  table.replaceChildren(
    el('thead', {}, el('tr', {}, el('th', {}, ''), el('th', { scope: 'col' }, 'Descent ↓'), el('th', { scope: 'col' }, 'Ascent ↑'))),
    el('tbody', {},
      row('Net force', 'N', f.descent.net_force_n, f.ascent.net_force_n, 'net'),
      row('Braking force', 'N', f.descent.braking_force_n, f.ascent.braking_force_n, 'braking'),
      row('Terminal speed', speed, f.descent.terminal_speed_m_s, f.ascent.terminal_speed_m_s, 'terminal'),
      row('Speed limit binds', '', binds(f.descent), binds(f.ascent), 'binds'),
      row('Cruise speed', speed, cruise(f.descent, 'cruise_speed_m_s'), cruise(f.ascent, 'cruise_speed_m_s'), 'cruise-speed'),
      row('Cruise thrust', 'N', cruise(f.descent, 'cruise_thrust_n'), cruise(f.ascent, 'cruise_thrust_n'), 'cruise-thrust'),
      row('Cruise threshold', depth, cruise(f.descent, 'cruise_threshold_m'), cruise(f.ascent, 'cruise_threshold_m'), 'cruise-threshold')),
    el('tfoot', {},
      el('tr', { 'data-row': 'hover' }, el('th', { scope: 'row' }, 'Hover thrust ', el('span', { class: 'unit' }, 'N')), num(f.hover_thrust_n), el('td', { class: 'muted' }, 'u = N')),
      el('tr', { 'data-row': 'designed' }, el('th', { scope: 'row' }, 'Designed thrust ', el('span', { class: 'unit' }, 'N')),
        el('td', { colSpan: 2, 'data-value': JSON.stringify([f.designed_thrust.min_n, f.designed_thrust.max_n]) }, `[${fmt(f.designed_thrust.min_n)}, ${fmt(f.designed_thrust.max_n)}]`)),
      el('tr', { 'data-row': 'length' }, el('th', { scope: 'row' }, 'Length scale a/b ', el('span', { class: 'unit' }, depth.unit)), num(f.length_scale_m, undefined, depth), el('td', {}, ''))),
  );
}
