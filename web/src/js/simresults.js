// The simulation answers (/simulate, /compare, /montecarlo) -> summary cards and tables. Displays
// round, in the page's display units `u` (unitsOf(state)): lengths of errors in mm (in inches when
// depths are in feet), speeds in m/s (ft/s), times in s (mm:ss); every cell and card keeps the API's
// full value, in the API's SI unit, in data-value.
import { el, card } from './results.js';
import { fmt, withUnit } from './format.js';
import { COMPARE_RUNS } from './plots.js';
import { DEFAULT_UNITS, FOOT_M, mmss } from './units.js';

const MM = 1000;
const INCH_M = 0.0254;
const mm = (m, sig = 4) => withUnit(m * MM, 'mm', sig);

// A quantity of `unit` (the API's SI value times `f` is in it) as shown in the units `u`: its unit's
// label and the text of an SI value.
function shown(unit, f, u = DEFAULT_UNITS) {
  if (unit === 'mm' && u.depth === 'ft') return { unit: 'in', text: (v) => fmt(v / INCH_M) };
  if (unit === 'm/s' && u.depth === 'ft') return { unit: 'ft/s', text: (v) => fmt(v / FOOT_M) };
  if (unit === 's' && u.time === 'mmss') return { unit: 'mm:ss', text: (v) => mmss(v, 1) };
  return { unit, text: (v) => fmt(v * f) };
}
// An error length and a time with their units, as shown in `u`.
const errText = (m, u, sig = 4) => (u.depth === 'ft' ? withUnit(m / INCH_M, 'in', sig) : mm(m, sig));
const timeWithUnit = (t, u) => (u.time === 'mmss' ? mmss(t, 1) : withUnit(t, 's'));

// The conditions of the sliding-mode guarantee, in the report's order, with what each means.
export const CONDITIONS = [
  ['gain_covers_bounds', 'gain covers the bounds', 'K ≥ the gain the uncertainty bounds require'],
  ['bounds_cover_truth', 'bounds cover the truth', '|a − â| ≤ Δa, |b − b̂| ≤ Δb, |N − N̂| ≤ ΔN, disturbance ≤ D'],
  ['starts_in_layer', 'starts in the layer', 'the run starts inside the boundary layer, its error within the bound'],
  ['sampling_fast_enough', 'sampling fast enough', 'K·T/(φ·a_min) ≤ 1, and a thrust switch between ticks stays within the layer'],
  ['sensing_exact', 'exact sensing', 'noise-free, unbiased depth at every tick and the true velocity'],
  ['actuator_ideal', 'ideal actuator', 'no lag, no rate limit'],
  ['command_within_actuator', 'command within the actuator', 'the command never left the actuator range'],
];

export const failedConditions = (sm) => CONDITIONS.filter(([k]) => sm[k] === false).map(([, name]) => name);

const verdict = (ok, yes, no) => el('span', { class: ok ? 'ok' : 'bad' }, ok ? `✓ ${yes}` : `✗ ${no}`);

function flag(c, ok) {
  c.classList.add(ok ? 'good' : 'warn');
  return c;
}

// The bound's formula for the settings used (docs/simulation.md section 2).
function boundFormula(smc) {
  if (smc?.switching === 'sign') return 'sign switching, ideal sliding';
  return smc?.surface === 'integral' ? '2φ/(eλ)' : 'φ/λ';
}

// Cards of one run; `m` metrics, `sm` the sliding-mode report (or undefined).
export function renderSimulationSummary(container, sim, u = DEFAULT_UNITS) {
  const m = sim.metrics, sm = sim.sliding_mode;
  const mm = (x, sig) => errText(x, u, sig);
  const cards = [
    card('arrival', 'Arrival', m.arrived ? timeWithUnit(m.arrival_time_s, u) : 'not arrived', m.arrived ? m.arrival_time_s : null,
      `${m.arrived ? 'within' : 'never within'} ${u.depth === 'ft' ? errText(sim.settings?.metrics?.arrival_tolerance_m ?? 0.01, u) : `${fmt((sim.settings?.metrics?.arrival_tolerance_m ?? 0.01) * 100)} cm`} · reference ${timeWithUnit(m.reference_duration_s, u)}`),
    card('max-error', 'Worst error |e|', mm(m.max_error_m), m.max_error_m, 'max |z − z_d|'),
    card('rms-error', 'RMS error', mm(m.rms_error_m), m.rms_error_m, `steady state ${mm(m.steady_state_error_m, 3)}`),
    card('overshoot', 'Overshoot', mm(m.overshoot_m), m.overshoot_m, 'past the target'),
    card('saturated', 'Time saturated', timeWithUnit(m.time_saturated_s, u), m.time_saturated_s, 'command clipped'),
    card('energy', 'Energy ∫u² dt', withUnit(m.thrust_squared_n2_s, 'N²·s'), m.thrust_squared_n2_s, `∫|u| dt ${withUnit(m.thrust_impulse_n_s, 'N·s')}`),
  ];
  if (sm) {
    const failed = failedConditions(sm);
    cards.push(
      card('gain', 'Gain K', withUnit(sm.gain_max_n, 'N'), sm.gain_max_n, `largest used; required ${withUnit(sm.gain_required_n, 'N')}`),
      card('bound', 'Error bound', `±${mm(sm.error_bound_m)}`, sm.error_bound_m,
        `${boundFormula(sim.settings?.controller?.sliding_mode)}: ${sm.guarantee_applies ? 'guaranteed on this run' : 'guaranteed only if all conditions hold'}`),
      flag(card('margin', 'Margin ≥ gain', sm.margin_covers_gain ? 'yes' : 'no', sm.margin_covers_gain,
        `margins ${fmt(sm.margin_low_n)}, ${fmt(sm.margin_high_n)} N; K ${fmt(sm.gain_required_n)} N`), sm.margin_covers_gain),
      flag(card('guarantee', 'Guarantee', sm.guarantee_applies ? 'holds' : 'does not hold', sm.guarantee_applies,
        sm.guarantee_applies ? `all ${CONDITIONS.length} conditions met` : `failed: ${failed.join(', ')}`), sm.guarantee_applies),
      flag(card('bound-held', 'Bound held', sm.bound_held ? 'yes' : 'no', sm.bound_held,
        `max |e| ${mm(m.max_error_m, 3)} ${sm.bound_held ? '≤' : '>'} ${mm(sm.error_bound_m, 3)}`), sm.bound_held),
    );
    const g = cards.find((c) => c.dataset.card === 'guarantee');
    g.classList.add('wide');
    g.querySelector('.card-sub').title = g.querySelector('.card-sub').textContent;
    g.dataset.failed = JSON.stringify(failed);
  }
  container.replaceChildren(...cards);
}

// A table row: label and unit, the value shown as `text` (default: rounded) with the API's full
// value in data-value; `cls` a class for the cell.
const row = (key, label, unit, v, text, cls) => el('tr', { 'data-row': key },
  el('th', { scope: 'row' }, label, unit ? el('span', { class: 'unit' }, ` ${unit}`) : null),
  el('td', { 'data-value': JSON.stringify(v), title: String(v), ...(cls ? { class: cls } : {}) }, text ?? fmt(v)));

// The guarantee's report: the numbers and each condition.
export function renderGuarantee(table, sm, u = DEFAULT_UNITS) {
  if (!sm) {
    table.replaceChildren(el('tbody', {}, el('tr', {}, el('td', { class: 'text muted' }, 'Only the sliding-mode controller has a guarantee.'))));
    return;
  }
  const cond = ([key, name, what]) => el('tr', { 'data-row': key, class: 'cond' },
    el('th', { scope: 'row', title: what }, name),
    el('td', { 'data-value': JSON.stringify(sm[key]) }, verdict(sm[key], 'yes', 'no')));
  table.replaceChildren(el('tbody', {},
    row('guarantee_applies', 'Guarantee applies', '', sm.guarantee_applies, verdict(sm.guarantee_applies, 'holds', 'does not hold')),
    ...CONDITIONS.map(cond),
    row('bound_held', 'Bound held on this run', '', sm.bound_held, verdict(sm.bound_held, 'yes', 'no')),
    row('error_bound_m', 'Error bound', shown('mm', MM, u).unit, sm.error_bound_m, shown('mm', MM, u).text(sm.error_bound_m)),
    row('gain_required_n', 'Gain required', 'N', sm.gain_required_n),
    row('gain_max_n', 'Gain used, max', 'N', sm.gain_max_n),
    row('feedforward', 'Feedforward range', 'N', [sm.feedforward_min_n, sm.feedforward_max_n], `${fmt(sm.feedforward_min_n)} … ${fmt(sm.feedforward_max_n)}`),
    row('margins', 'Margins low / high', 'N', [sm.margin_low_n, sm.margin_high_n], `${fmt(sm.margin_low_n)} / ${fmt(sm.margin_high_n)}`),
    row('margin_covers_gain', 'Margin covers gain', '', sm.margin_covers_gain, verdict(sm.margin_covers_gain, 'yes', 'no (design check)')),
  ));
}

// [key, label, unit shown, factor from the API's unit]
const METRICS = [
  ['arrival_time_s', 'Arrival time', 's', 1],
  ['reference_duration_s', 'Reference duration', 's', 1],
  ['overshoot_m', 'Overshoot', 'mm', MM],
  ['max_error_m', 'Max |e|', 'mm', MM],
  ['rms_error_m', 'RMS e', 'mm', MM],
  ['steady_state_error_m', 'Steady-state e', 'mm', MM],
  ['max_sliding_m_s', 'Max |s|', 'm/s', 1],
  ['time_saturated_s', 'Time saturated', 's', 1],
  ['chattering_n_per_s', 'Chattering', 'N/s', 1],
  ['thrust_impulse_n_s', '∫|u| dt', 'N·s', 1],
  ['thrust_squared_n2_s', '∫u² dt', 'N²·s', 1],
  ['max_velocity_estimate_error_m_s', 'Max |v̂ − ż|', 'm/s', 1],
];

// `d`: shown(...) (or a factor: the value times it, in the API's unit's multiple).
const valueCell = (v, d, key) => (v === undefined
  ? el('td', { 'data-col': key, class: 'muted' }, '—')
  : el('td', { 'data-col': key, 'data-value': JSON.stringify(v), title: String(v) }, typeof d === 'number' ? fmt(v * d) : d.text(v)));

export function renderSimulationMetrics(table, sim, u = DEFAULT_UNITS) {
  const m = sim.metrics, g = sim.grid;
  const rows = METRICS.map(([k, label, unit, f]) => el('tr', { 'data-row': k },
    el('th', { scope: 'row' }, label, el('span', { class: 'unit' }, ` ${shown(unit, f, u).unit}`)),
    k === 'arrival_time_s' && !m.arrived ? el('td', { class: 'muted' }, 'not arrived') : valueCell(m[k], shown(unit, f, u))));
  const extra = [
    ['disturbance_bound_n', 'Disturbance bound', 'N', sim.disturbance_bound_n],
    ['horizon_s', 'Horizon', 's', g.horizon_s],
    ['controller_period_s', 'Controller period', 's', g.controller_period_s],
    ['plant_steps_taken', 'Plant steps', '', g.plant_steps_taken],
  ].map(([k, label, unit, v]) => el('tr', { 'data-row': k },
    el('th', { scope: 'row' }, label, unit ? el('span', { class: 'unit' }, ` ${unit}`) : null), valueCell(v, 1)));
  table.replaceChildren(el('tbody', {}, rows), el('tfoot', {}, extra));
}

// ---- Compare -------------------------------------------------------------------------------------

export function renderCompareSummary(container, cmp, u = DEFAULT_UNITS) {
  const d = cmp.durations;
  const cards = [
    card('time_optimal', 'Time-optimal', timeWithUnit(d.time_optimal_s, u), d.time_optimal_s, 'reference duration'),
    card('quintic', 'Quintic', timeWithUnit(d.quintic_s, u), d.quintic_s, d.quintic_longer_percent !== undefined ? `+${fmt(d.quintic_longer_percent, 3)} % longer` : 'no depth change'),
    card('filtered_step', 'Filtered step', timeWithUnit(d.filtered_step_s, u), d.filtered_step_s, d.filtered_step_longer_percent !== undefined ? `+${fmt(d.filtered_step_longer_percent, 3)} % longer` : 'no depth change'),
  ];
  const to = cmp.runs.time_optimal;
  if (to?.sliding_mode) {
    const held = COMPARE_RUNS.filter(([k]) => cmp.runs[k]?.sliding_mode?.guarantee_applies).length;
    cards.push(flag(card('guarantees', 'Guarantee holds', `${held} of 3`, held, 'references whose guarantee holds'), held === 3));
  }
  container.replaceChildren(...cards);
}

export function renderCompareTable(table, cmp, u = DEFAULT_UNITS) {
  const d = cmp.durations;
  const T = shown('s', 1, u), E = shown('mm', MM, u);
  const cols = [
    ['Reference', 'text'], [`Duration (${T.unit})`], ['Longer (%)'], [`Arrival (${T.unit})`], [`Max |e| (${E.unit})`], [`RMS e (${E.unit})`],
    [`Overshoot (${E.unit})`], [`Satur. (${T.unit})`], ['∫u² dt (N²·s)'], ['Guarantee', 'text'], ['Bound held', 'text'],
  ];
  const head = el('thead', {}, el('tr', {}, cols.map(([h, c]) => el('th', { scope: 'col', class: c }, h))));
  const longer = { time_optimal: undefined, quintic: d.quintic_longer_percent, filtered_step: d.filtered_step_longer_percent };
  const durations = { time_optimal: d.time_optimal_s, quintic: d.quintic_s, filtered_step: d.filtered_step_s };
  const rows = COMPARE_RUNS.map(([k, name]) => {
    const run = cmp.runs[k];
    const m = run.metrics, sm = run.sliding_mode, ff = run.reference.feedforward_thrust;
    return el('tr', { 'data-run': k },
      el('th', { scope: 'row', class: `text run-${k}`, title: `nominal feedforward thrust ${fmt(ff.min_n)} … ${fmt(ff.max_n)} N` }, name),
      valueCell(durations[k], T, 'duration'),
      valueCell(longer[k], 1, 'longer'),
      m.arrived ? valueCell(m.arrival_time_s, T, 'arrival') : el('td', { 'data-col': 'arrival', class: 'muted' }, 'not arrived'),
      valueCell(m.max_error_m, E, 'max_error'),
      valueCell(m.rms_error_m, E, 'rms_error'),
      valueCell(m.overshoot_m, E, 'overshoot'),
      valueCell(m.time_saturated_s, T, 'saturated'),
      valueCell(m.thrust_squared_n2_s, 1, 'squared'),
      sm ? el('td', { class: 'text', 'data-col': 'guarantee', 'data-value': JSON.stringify(sm.guarantee_applies), title: sm.guarantee_applies ? '' : `failed: ${failedConditions(sm).join(', ')}` },
        verdict(sm.guarantee_applies, 'holds', 'does not hold')) : el('td', { class: 'text muted' }, '—'),
      sm ? el('td', { class: 'text', 'data-col': 'bound_held', 'data-value': JSON.stringify(sm.bound_held) }, verdict(sm.bound_held, 'yes', 'no')) : el('td', { class: 'text muted' }, '—'));
  });
  table.replaceChildren(head, el('tbody', {}, rows));
}

// ---- Monte-Carlo ---------------------------------------------------------------------------------

const SUMMARY = [
  ['arrival_time_s', 'Arrival time', 's', 1],
  ['max_error_m', 'Max |e|', 'mm', MM],
  ['rms_error_m', 'RMS e', 'mm', MM],
  ['overshoot_m', 'Overshoot', 'mm', MM],
  ['abs_steady_state_error_m', '|Steady-state e|', 'mm', MM],
  ['time_saturated_s', 'Time saturated', 's', 1],
  ['thrust_squared_n2_s', '∫u² dt', 'N²·s', 1],
  ['thrust_impulse_n_s', '∫|u| dt', 'N·s', 1],
  ['max_sliding_m_s', 'Max |s|', 'm/s', 1],
  ['chattering_n_per_s', 'Chattering', 'N/s', 1],
  ['max_velocity_estimate_error_m_s', 'Max |v̂ − ż|', 'm/s', 1],
];

export function renderMonteCarloSummary(container, mc, u = DEFAULT_UNITS) {
  const n = mc.runs;
  const mm = (x, sig) => errText(x, u, sig);
  const frac = (k) => `${mc[k]} of ${n}`;
  const cards = [
    card('runs', 'Runs', String(n), n, `seed ${mc.settings?.monte_carlo?.seed} · ${mc.settings?.monte_carlo?.sampling}`),
    flag(card('arrived', 'Arrived', frac('arrived'), mc.arrived, `within ${fmt((mc.settings?.metrics?.arrival_tolerance_m ?? 0.01) * 100)} cm by the end`), mc.arrived === n),
    flag(card('saturated', 'Saturated', frac('saturated'), mc.saturated, 'runs whose command was clipped'), mc.saturated === 0),
  ];
  if (mc.bound_held !== undefined) {
    cards.push(
      flag(card('bound-held', 'Bound held', frac('bound_held'), mc.bound_held, 'runs with max |e| ≤ φ/λ'), mc.bound_held === n),
      flag(card('guarantee', 'Guarantee holds', frac('guarantee_applies'), mc.guarantee_applies, `runs meeting all ${CONDITIONS.length} conditions`), mc.guarantee_applies === n),
    );
  }
  const me = mc.summary.max_error_m;
  cards.push(card('p95-max-error', 'P95 max |e|', mm(me.p95), me.p95, `P50 ${mm(me.p50, 3)} · max ${mm(me.max, 3)}`));
  container.replaceChildren(...cards);
}

export function renderMonteCarloTable(table, mc, u = DEFAULT_UNITS) {
  const head = el('thead', {}, el('tr', {}, ['Metric', 'min', 'mean', 'P50', 'P95', 'max'].map((h, i) => el('th', { scope: 'col', class: i === 0 ? 'text' : undefined }, h))));
  const rows = SUMMARY.filter(([k]) => mc.summary[k]).map(([k, label, unit, f]) => {
    const st = mc.summary[k];
    return el('tr', { 'data-row': k },
      el('th', { scope: 'row' }, label, el('span', { class: 'unit' }, ` ${shown(unit, f, u).unit}`)),
      ...['min', 'mean', 'p50', 'p95', 'max'].map((q) => (st[q] === undefined
        ? el('td', { 'data-col': q, class: 'muted', title: 'infinite: a run never arrived' }, '∞')
        : valueCell(st[q], shown(unit, f, u), q))));
  });
  table.replaceChildren(head, el('tbody', {}, rows));
}

export function renderWorst(container, mc, nominal, u = DEFAULT_UNITS) {
  const w = mc.worst;
  if (!w) {
    container.replaceChildren(el('p', { class: 'note' }, 'No worst run reported.'));
    return;
  }
  const p = w.inputs.plant;
  const pct = (v, n) => (nominal && n ? ` (${v >= n ? '+' : ''}${fmt((v / n - 1) * 100, 3)} %)` : '');
  const dN = (v, n) => (nominal ? ` (${v >= n ? '+' : ''}${fmt(v - n, 3)} N)` : '');
  const byLabel = SUMMARY.find(([k]) => k === w.by)?.[1] ?? w.by;
  const sm = w.sliding_mode;
  // In a scroll box, the guarantee's list of failed conditions wrapping: the card is half the width.
  container.replaceChildren(el('div', { class: 'scroll-x' }, el('table', { class: 'data', id: 'montecarlo-worst-table' }, el('tbody', {},
    row('index', 'Run', '', w.index, `#${w.index} (largest ${byLabel})`),
    row('inertia_kg', 'Drawn a', 'kg', p.inertia_kg, `${fmt(p.inertia_kg, 5)}${pct(p.inertia_kg, nominal?.a)}`),
    row('drag_kg_per_m', 'Drawn b', 'kg/m', p.drag_kg_per_m, `${fmt(p.drag_kg_per_m, 5)}${pct(p.drag_kg_per_m, nominal?.b)}`),
    row('net_buoyancy_n', 'Drawn N', 'N', p.net_buoyancy_n, `${fmt(p.net_buoyancy_n, 5)}${dN(p.net_buoyancy_n, nominal?.n)}`),
    row('sine_phase_rad', 'Wave phase', 'rad', w.inputs.sine_phase_rad),
    row('seed', 'Run seed', '', w.inputs.seed, String(w.inputs.seed)),
    row('max_error_m', 'Max |e|', shown('mm', MM, u).unit, w.metrics.max_error_m, shown('mm', MM, u).text(w.metrics.max_error_m)),
    row('arrival_time_s', 'Arrival', shown('s', 1, u).unit, w.metrics.arrived ? w.metrics.arrival_time_s : null, w.metrics.arrived ? shown('s', 1, u).text(w.metrics.arrival_time_s) : 'not arrived'),
    ...(sm ? [row('guarantee_applies', 'Guarantee', '', sm.guarantee_applies, sm.guarantee_applies ? '✓ holds' : `✗ failed: ${failedConditions(sm).join(', ')}`, 'wrap')] : []),
  ))));
}
