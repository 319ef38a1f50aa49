// Energy on the page (issue 15): the thruster power table typed as text, the energy figure of a plan or
// schedule (the cumulative energy in Wh against time, exact from the phases' constant power, with the
// battery's usable energy and capacity as lines) and a one-line report of the energy, the time-optimal
// plan beside a least-energy one, the battery and a simulation's or Monte-Carlo's energy.
import { fmt } from './format.js';
import { parseNumber } from './fields.js';
import { DEFAULT_UNITS, shownAs } from './units.js';

export const ENERGY_COLORS = { energy: '#7c3aed', usable: '#b45309', capacity: '#6b7280' };

// "thrust:power" pairs separated by commas, semicolons or line breaks: "-40:420, 0:0, 40:300" ->
// { value: [[-40, 420], [0, 0], [40, 300]] } | { empty: true } | { message, code }. Each number is
// read by parseNumber: what is typed is what is sent, or the pair is refused with its position.
export function parsePowerTable(text) {
  const t = String(text ?? '').trim();
  if (t === '') return { empty: true };
  const pairs = t.split(/[,;\n]+/).map((p) => p.trim()).filter((p) => p !== '');
  const value = [];
  for (const [i, p] of pairs.entries()) {
    const parts = p.split(':');
    if (parts.length !== 2) {
      return { message: `point ${i + 1} "${p}" is not a thrust:power pair (write e.g. -40:420, 0:0, 40:300)`, code: 'client_type' };
    }
    const nums = parts.map((x) => parseNumber(x));
    const bad = nums.find((r) => r.message || r.empty);
    if (bad) return { message: `point ${i + 1} "${p}": ${bad.empty ? 'a number is missing' : bad.message}`, code: bad.code ?? 'client_type' };
    value.push([nums[0].value, nums[1].value]);
  }
  return { value };
}

// The pieces of constant electrical power of a /plan or /schedule answer with a power model, in time
// order: [{ from, to, power_w }] (a schedule's legs offset by their start, each dwell at hover power).
export function powerPieces(response) {
  const hover = response.feasibility?.hover_power_w;
  const phasesOf = (plan, t0) => (plan?.phases ?? []).map((p) => ({ from: t0 + p.start_s, to: t0 + p.end_s, power_w: p.power_w }));
  if (response.plan) return phasesOf(response.plan, 0);
  const out = [];
  for (const leg of response.schedule?.legs ?? []) {
    out.push(...phasesOf(leg.plan, leg.start_s));
    if (leg.dwell_s > 0) out.push({ from: leg.arrival_s, to: leg.end_s, power_w: hover });
  }
  return out;
}

// The energy used from 0 to each time of `times` (sorted) [Wh], exact for piecewise-constant power.
export function cumulativeEnergy(pieces, times) {
  const out = new Array(times.length);
  let done = 0; // Wh of the pieces wholly before the current time
  let k = 0;
  for (let i = 0; i < times.length; i++) {
    const t = times[i];
    while (k < pieces.length && pieces[k].to <= t) {
      done += (pieces[k].power_w * (pieces[k].to - pieces[k].from)) / 3600;
      k++;
    }
    const part = k < pieces.length && pieces[k].from < t ? (pieces[k].power_w * (t - pieces[k].from)) / 3600 : 0;
    out[i] = done + part;
  }
  return out;
}

// The plan's charts with the energy figure after them, when the answer has a power model and samples.
export function withEnergy(specs, response) {
  const total = response.plan?.energy_wh ?? response.schedule?.energy_wh;
  const depth = specs.find((s) => s.key === 'depth');
  if (!Number.isFinite(total) || !depth) return specs;
  const battery = response.feasibility?.battery;
  const hlines = [];
  if (battery && battery.usable_wh === battery.capacity_wh) {
    // No reserve: one line, not two labels written over each other.
    hlines.push({ y: battery.capacity_wh, color: ENERGY_COLORS.usable, dash: [6, 3], label: `battery ${fmt(battery.capacity_wh)} Wh, all usable`, align: 'left' });
  } else if (battery) {
    hlines.push(
      { y: battery.usable_wh, color: ENERGY_COLORS.usable, dash: [6, 3], label: `usable ${fmt(battery.usable_wh)} Wh`, align: 'left' },
      { y: battery.capacity_wh, color: ENERGY_COLORS.capacity, dash: [2, 3], label: `battery ${fmt(battery.capacity_wh)} Wh`, align: 'left' },
    );
  }
  return [...specs, {
    x: depth.x, vlines: depth.vlines, strips: depth.strips,
    key: 'energy', title: 'Energy used', symbol: 'E', unit: 'Wh',
    series: [{ label: 'E', values: cumulativeEnergy(powerPieces(response), depth.x), color: ENERGY_COLORS.energy, width: 2 }],
    hlines, include: [0, total, ...(battery ? [battery.usable_wh, battery.capacity_wh] : [])],
  }];
}

// One line of energy facts for a result card ('' without a power model); speeds and times in the
// display units `u` (unitsOf), energies in Wh.
export function energyText(response, u = DEFAULT_UNITS) {
  const speed = shownAs('speed', u), time = shownAs('time', u);
  const parts = [];
  const plan = response.plan ?? response.schedule;
  if (Number.isFinite(plan?.energy_wh)) parts.push(`${fmt(plan.energy_wh)} Wh`);
  if (response.objective === 'energy' && response.time_optimal) {
    const cruise = response.plan?.speed_limit_m_s;
    parts.push(Number.isFinite(cruise) ? `least energy: cruise ${speed.withUnit(cruise)}` : 'least energy: no cruise phase');
    parts.push(`time-optimal ${fmt(response.time_optimal.energy_wh)} Wh in ${time.withUnit(response.time_optimal.duration_s)}`);
  }
  const b = response.feasibility?.battery;
  if (b) {
    parts.push(`battery ${b.fits ? 'fits' : 'does NOT fit'}: needs ${fmt(b.required_wh)} of ${fmt(b.usable_wh)} Wh usable, ${fmt(b.remaining_wh)} Wh left`);
  }
  const ref = response.reference?.plan ?? response.reference?.schedule;
  if (Number.isFinite(ref?.energy_wh)) parts.push(`reference ${fmt(ref.energy_wh)} Wh`);
  if (Number.isFinite(response.metrics?.energy_wh)) parts.push(`flown ${fmt(response.metrics.energy_wh)} Wh`);
  const e = response.energy_wh;
  if (e && typeof e === 'object') parts.push(`runs P5 ${fmt(e.p5)}, P50 ${fmt(e.p50)}, P95 ${fmt(e.p95)}, max ${fmt(e.max)} Wh`);
  return parts.join(' · ');
}

// The energy line under a panel's summary cards: a note after `container` (after the envelope's note
// when there is one), hidden without a power model.
export function renderEnergyNote(container, response, u = DEFAULT_UNITS) {
  if (!container) return;
  let after = container;
  while (after.nextElementSibling?.classList.contains('envelope-note')) after = after.nextElementSibling;
  let note = after.nextElementSibling;
  if (!note || !note.classList.contains('energy-note')) {
    note = document.createElement('p');
    note.className = 'note energy-note';
    after.after(note);
  }
  const text = energyText(response, u);
  note.hidden = !text;
  note.textContent = text ? `Energy: ${text}` : '';
  note.classList.toggle('breach', Boolean(response.feasibility?.battery && !response.feasibility.battery.fits));
}
