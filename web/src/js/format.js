// Number formatting for display. Displays round; the full value stays in data-value / title
// attributes and in the exports.

// `sig` significant digits, plain notation between 1e-3 and 1e6, exponent notation outside.
export function fmt(x, sig = 4) {
  if (x === null || x === undefined || typeof x !== 'number' || Number.isNaN(x)) return '—';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '-∞';
  if (x === 0) return '0';
  const ax = Math.abs(x);
  if (ax >= 1e-3 && ax < 1e6) return String(Number(x.toPrecision(sig)));
  const [m, e] = x.toExponential(sig - 1).split('e');
  return `${Number(m)}e${Number(e)}`;
}

// x among values of magnitude `scale`: below 1e-9 of it, x is round-off (an axis tick at
// -7.105e-15 N on a +-40 N axis) and reads 0.
export function fmtNear(x, scale, sig = 4) {
  return Number.isFinite(x) && Number.isFinite(scale) && Math.abs(x) < 1e-9 * Math.abs(scale) ? '0' : fmt(x, sig);
}

// A value with its unit, e.g. "5.948 s".
export function withUnit(x, unit, sig = 4) {
  const s = fmt(x, sig);
  return s === '—' || !unit ? s : `${s} ${unit}`;
}

// A long duration also in minutes, hours or days ("2 h"), else null.
export function longDuration(x) {
  if (!(x >= 120)) return null;
  if (x < 7200) return `${fmt(x / 60, 3)} min`;
  if (x < 172800) return `${fmt(x / 3600, 3)} h`;
  return `${fmt(x / 86400, 3)} d`;
}

const PLAN_KINDS = {
  at_target: 'at target (hover)',
  accelerate_brake: 'accelerate → brake',
  accelerate_cruise_brake: 'accelerate → cruise → brake',
  accelerate_cruise_coast_brake: 'accelerate → cruise → coast → brake',
};
export const planKind = (k) => PLAN_KINDS[k] ?? String(k);
export const phaseKind = (k) => String(k).replace(/_/g, ' ');
