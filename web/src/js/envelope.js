// The mission's safety envelope on the page (issue 15): the envelope an answer echoes (plan, schedule,
// simulation or Monte-Carlo) drawn on its depth plot as lines at the bounds, with the depths outside
// them shaded, and a one-line report of the extremes and the breach for the result cards.
import { fmt } from './format.js';
import { DEFAULT_UNITS, shownAs } from './units.js';
import { setText, setHidden } from './page.js';

export const ENVELOPE_COLORS = { bound: '#b91c1c', outside: 'rgba(185, 28, 28, 0.08)' };

// The bounds of an answer's envelope: [{ y, label }] (min_depth_m, max_depth_m, the seabed and the
// seabed less the altitude when they differ).
export function envelopeBounds(env) {
  if (!env) return [];
  const out = [];
  if (Number.isFinite(env.min_depth_m)) out.push({ y: env.min_depth_m, label: `min depth ${fmt(env.min_depth_m)} m`, shallow: true });
  if (Number.isFinite(env.max_depth_m)) out.push({ y: env.max_depth_m, label: `max depth ${fmt(env.max_depth_m)} m` });
  if (Number.isFinite(env.seabed_depth_m)) {
    out.push({ y: env.seabed_depth_m, label: `seabed ${fmt(env.seabed_depth_m)} m` });
    if (env.min_altitude_m > 0) {
      const y = env.seabed_depth_m - env.min_altitude_m;
      out.push({ y, label: `seabed − altitude ${fmt(y)} m` });
    }
  }
  return out;
}

// The depth spec (key 'depth') of `specs` with the envelope's lines, the outside shaded and the bounds
// inside the plotted range; the other specs unchanged.
export function withEnvelope(specs, env) {
  const bounds = envelopeBounds(env);
  if (bounds.length === 0) return specs;
  return specs.map((spec) => {
    if (spec.key !== 'depth') return spec;
    const ys = bounds.map((b) => b.y);
    const lo = Math.min(...ys, ...(spec.include ?? [])), hi = Math.max(...ys, ...(spec.include ?? []));
    const pad = Math.max(hi - lo, 1) * 0.05;
    const hbands = [...(spec.hbands ?? [])];
    if (Number.isFinite(env.min_depth_m)) hbands.push({ from: lo - pad, to: env.min_depth_m, color: ENVELOPE_COLORS.outside });
    if (Number.isFinite(env.deepest_allowed_m)) hbands.push({ from: env.deepest_allowed_m, to: hi + pad, color: ENVELOPE_COLORS.outside });
    return {
      ...spec,
      hlines: [...(spec.hlines ?? []), ...bounds.map((b) => ({ y: b.y, color: ENVELOPE_COLORS.bound, dash: [6, 3], label: b.label, labelBelow: !b.shallow, align: 'left' }))],
      hbands,
      include: [...(spec.include ?? []), ...ys],
    };
  });
}

// One line for a result card: the extremes against the envelope, the breach, the Monte-Carlo's count,
// depths in the display units `u`.
export function envelopeText(env, u = DEFAULT_UNITS) {
  if (!env) return '';
  const d = shownAs('depth', u).withUnit;
  const parts = [];
  if (Number.isFinite(env.shallowest_m)) parts.push(`depth ${d(env.shallowest_m)} to ${d(env.deepest_m)}`);
  if (env.deepest_m && typeof env.deepest_m === 'object') {
    parts.push(`deepest P50 ${d(env.deepest_m.p50)}, P95 ${d(env.deepest_m.p95)}, max ${d(env.deepest_m.max)}`);
  }
  if (typeof env.breached === 'boolean') parts.push(env.breached ? `breached (${env.breach.side}, ${d(env.breach.depth_m)} past ${d(env.breach.limit_m)})` : 'inside the envelope');
  if (Number.isInteger(env.breached_runs)) {
    const p = env.breach_probability;
    parts.push(`${env.breached_runs} of ${env.runs} runs breached; P(breach) ${fmt(p.estimate)} [${fmt(p.lower)}, ${fmt(p.upper)}] (Wilson 95 %)`);
    if (env.below_max) parts.push(`below ${fmt(env.max_breach_probability)}? ${env.below_max.replaceAll('_', ' ')}`);
  }
  return parts.join(' · ');
}

// The envelope's line under a panel's summary cards: a note after `container`, hidden without one.
export function renderEnvelopeNote(container, env, u = DEFAULT_UNITS) {
  if (!container) return;
  let note = container.nextElementSibling;
  if (!note || !note.classList.contains('envelope-note')) {
    note = document.createElement('p');
    note.className = 'note envelope-note';
    container.after(note);
  }
  const text = envelopeText(env, u);
  setHidden(note, !text);
  setText(note, text ? `Envelope: ${text}` : '');
  note.classList.toggle('breach', Boolean(env && (env.breached === true || env.breached_runs > 0)));
}
