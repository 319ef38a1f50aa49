// A second plan variant on the same axes: "Keep as variant B" keeps the plan shown (its plot specs
// and figures); every later plan is drawn with B's curves overlaid (grey, dashed) on the depth,
// velocity, acceleration and thrust plots, and the note under the cards compares the two (duration,
// thrust impulse and squared, energy in Wh when the API gives it). "Clear B" drops it.
import { trajectoryCharts } from './plots.js';
import { actuatorLimits } from './state.js';
import { fmt } from './format.js';
import { unitsOf, shownAs } from './units.js';
import { $, app } from './page.js';
import { run } from './panels.js';

export const VARIANT_COLOR = '#6b7280';

export function keepVariant() {
  const res = app.results.plan;
  if (!res?.result) return;
  const r = res.result;
  app.variant = {
    specs: trajectoryCharts(r, { actuator: actuatorLimits(res.state) }),
    figures: figuresOf(res),
    legs: r.legs.length,
    request: res.request,
  };
  run('plan', { focus: false });
}

export function clearVariant() {
  app.variant = null;
  run('plan', { focus: false });
}

// B in words, in the display units `u`: "B: 3 legs, 1:25.3 (limit 1.64 ft/s)".
export function variantLabel(v, u) {
  return `B: ${v.legs} leg${v.legs > 1 ? 's' : ''}, ${shownAs('time', u).withUnit(v.figures.duration)}${describeLimits(v.request, u)}`;
}

function describeLimits(req, u) {
  const limits = [req.max_speed_m_s !== undefined ? `limit ${shownAs('speed', u).withUnit(req.max_speed_m_s)}` : '',
    (req.legs ?? []).some((l) => l.max_speed_m_s !== undefined) ? 'per-leg limits' : '',
    req.arrive_by_s !== undefined || (req.legs ?? []).some((l) => l.arrive_by_s !== undefined) ? 'deadlines' : ''].filter(Boolean);
  return limits.length ? ` (${limits.join(', ')})` : ' (no limit)';
}

function figuresOf(res) {
  const r = res.result;
  const top = res.response.plan ?? res.response.schedule;
  return { duration: r.duration, impulse: r.energy.impulse, squared: r.energy.squared, wh: top?.energy_wh };
}

// The plan's specs with B's first series overlaid on the plots both have (merged time axes: each
// curve is null at the other's instants and drawn across them).
export function withVariant(specs) {
  const v = app.variant;
  if (!v) return specs;
  return specs.map((spec) => {
    const other = v.specs.find((o) => o.key === spec.key);
    return other ? overlay(spec, other) : spec;
  });
}

function overlay(spec, other) {
  const n = spec.x.length, m = other.x.length;
  const x = [], a = spec.series.map(() => []), b = [];
  const ov = other.series[0].values;
  for (let i = 0, j = 0; i < n || j < m;) {
    if (j >= m || (i < n && spec.x[i] <= other.x[j])) {
      x.push(spec.x[i]);
      spec.series.forEach((s, k) => a[k].push(s.values[i]));
      b.push(null);
      i += 1;
    } else {
      x.push(other.x[j]);
      a.forEach((col) => col.push(null));
      b.push(ov[j]);
      j += 1;
    }
  }
  const finite = ov.filter(Number.isFinite);
  return {
    ...spec,
    x,
    series: [...spec.series.map((s, k) => ({ ...s, values: a[k], spanGaps: true })),
      { label: 'B', values: b, color: VARIANT_COLOR, dash: [6, 4], width: 1.5, spanGaps: true }],
    include: [...(spec.include ?? []), Math.min(...finite), Math.max(...finite)],
  };
}

// The note under the cards: B against the plan shown.
export function showVariantNote(res) {
  const note = $('variant-note');
  const v = app.variant;
  $('clear-variant').disabled = !v;
  note.hidden = !v;
  if (!v) return;
  const a = figuresOf(res), b = v.figures;
  const u = unitsOf(res.state);
  const inUnit = (unit) => (x) => `${fmt(x)} ${unit}`;
  const d = (x, y, show) => `${show(x)} (B ${show(y)}, ${x - y >= 0 ? '+' : '−'}${show(Math.abs(x - y))})`;
  const parts = [`duration ${d(a.duration, b.duration, shownAs('time', u).withUnit)}`, `∫|u| dt ${d(a.impulse, b.impulse, inUnit('N·s'))}`, `∫u² dt ${d(a.squared, b.squared, inUnit('N²·s'))}`];
  if (Number.isFinite(a.wh) && Number.isFinite(b.wh)) parts.push(`energy ${d(a.wh, b.wh, inUnit('Wh'))}`);
  note.textContent = `Overlaid in grey, dashed: ${variantLabel(v, u)}. This plan: ${parts.join('; ')}.`;
  note.dataset.value = JSON.stringify({ a, b });
}
