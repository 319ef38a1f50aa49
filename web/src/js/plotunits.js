// The plots in the page's display units (units.js). The spec builders (plots.js, envelope.js,
// variant.js) work in the API's SI units; this rescales, once at the end, every length-based y of a
// spec (its series, reference lines, shaded bands, the range it must include and the numbers in its
// line labels) from m, m/s, m/s² and mm to ft, ft/s, ft/s² and in, and marks the time unit (the x
// values stay seconds; the axis and the cursor read them as mm:ss). Forces (N) are not converted.
// In metres and seconds the specs are returned as they are.
import { FOOT_M } from './units.js';
import { fmt } from './format.js';

const INCH_M = 0.0254; // exactly (the international inch)
// SI unit -> the unit shown in feet, and the factor from the SI value to it.
const IN_FEET = {
  m: { unit: 'ft', k: 1 / FOOT_M },
  'm/s': { unit: 'ft/s', k: 1 / FOOT_M },
  'm/s²': { unit: 'ft/s²', k: 1 / FOOT_M },
  mm: { unit: 'in', k: 1e-3 / INCH_M },
};

// "12.5 m", "0.8 m/s", "5 mm" in a label: a number (fmt's text) and one of the units above.
const QUANTITY = /(\d+(?:\.\d+)?(?:e[+-]?\d+)?) (mm|m\/s²|m\/s|m)(?![\w/²])/g;

// A label's quantities in feet ("target 10 m" -> "target 32.81 ft"); the sign before a number stays.
export function labelInFeet(text) {
  if (typeof text !== 'string') return text;
  return text.replace(QUANTITY, (all, num, unit) => `${fmt(Number(num) * IN_FEET[unit].k)} ${IN_FEET[unit].unit}`);
}

// `u`: unitsOf(state) ({ depth: 'm'|'ft', time: 's'|'mmss' }). Each spec gains `timeUnit`, and in feet
// `toSI` (display value x toSI = the SI value; the editor reads the depth plot's pixels with it).
export function inDisplayUnits(specs, u) {
  const feet = u?.depth === 'ft';
  const timeUnit = u?.time === 'mmss' ? 'mmss' : 's';
  if (!feet && timeUnit === 's') return specs;
  return specs.map((spec) => {
    const conv = feet ? IN_FEET[spec.unit] : null;
    if (!conv) return { ...spec, timeUnit };
    const { k } = conv;
    const sc = (v) => (v === null || v === undefined ? v : v * k);
    return {
      ...spec,
      timeUnit,
      unit: conv.unit,
      toSI: 1 / k,
      series: spec.series.map((s) => ({ ...s, values: s.values.map(sc) })),
      hlines: (spec.hlines ?? []).map((h) => ({ ...h, y: sc(h.y), label: labelInFeet(h.label) })),
      hbands: (spec.hbands ?? []).map((b) => ({ ...b, from: sc(b.from), to: sc(b.to), label: labelInFeet(b.label) })),
      include: (spec.include ?? []).map(sc),
    };
  });
}
