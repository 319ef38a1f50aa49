// Display units of the page. The API is SI (metres, seconds, m/s); the page shows and reads depths
// in metres or feet, speeds in m/s or ft/s, and times in seconds or mm:ss, and converts at the
// boundary: the request builder turns what is typed into SI, the result views turn SI into the
// display unit. A foot is exactly 0.3048 m (the international foot). No DOM here.
import { parseNumber } from './fields.js';
import { fmt } from './format.js';

export const FOOT_M = 0.3048;

export const DEPTH_UNITS = Object.freeze({
  m: Object.freeze({ id: 'm', label: 'm', speed: 'm/s', toSI: 1 }),
  ft: Object.freeze({ id: 'ft', label: 'ft', speed: 'ft/s', toSI: FOOT_M }),
});
export const TIME_UNITS = Object.freeze({
  s: Object.freeze({ id: 's', label: 's' }),
  mmss: Object.freeze({ id: 'mmss', label: 'mm:ss' }),
});

export const DEFAULT_UNITS = Object.freeze({ depth: 'm', time: 's', start: '' });

// The units of a state (its `depthUnit`, `timeUnit` and `missionStart` strings), with defaults.
export function unitsOf(s) {
  return {
    depth: DEPTH_UNITS[s?.depthUnit] ? s.depthUnit : 'm',
    time: TIME_UNITS[s?.timeUnit] ? s.timeUnit : 's',
    start: typeof s?.missionStart === 'string' ? s.missionStart : '',
  };
}

// ---- reading what is typed ----------------------------------------------------------------------
// Readers return parseNumber's shape (fields.js): { value } in SI, { empty: true }, or { message, code }
// for the field. Numbers are read as the other inputs are (a decimal comma refused, 1e3 is 1000).

// A typed quantity of kind 'depth' | 'speed' | 'time' in the units `u` (unitsOf) -> SI.
export function readQuantity(text, kind, u = DEFAULT_UNITS) {
  if (kind === 'time') return readTime(text, u.time);
  const r = parseNumber(text);
  return r.value === undefined ? r : { value: r.value * DEPTH_UNITS[u.depth].toSI };
}

// A duration or a time since the mission start: seconds ("75", "75.5") or, in either unit, "1:15",
// "1:15.5" (m:ss) or "1:02:03" (h:mm:ss). After the first part, minutes and seconds are below 60 and
// only the seconds may have decimals.
export function readTime(text, unit = 's') {
  const t = String(text ?? '').trim();
  if (!t.includes(':')) {
    const r = parseNumber(t);
    if (r.code === 'client_type' && unit === 'mmss') return { message: 'is not a time: give mm:ss (e.g. 2:30) or seconds', code: 'client_type' };
    return r;
  }
  const bad = { message: 'is not a time: give mm:ss (e.g. 2:30), h:mm:ss or seconds', code: 'client_type' };
  const parts = t.split(':');
  // (A sign is refused: "-0:05" would otherwise read as 5 s, -0 being no less than 0.)
  if (parts.length > 3) return bad;
  if (t.startsWith('-')) return { message: 'cannot be negative: a time is 0 or more (mm:ss, h:mm:ss or seconds)', code: 'client_range' };
  if (t.includes('-')) return bad;
  const nums = parts.map((p) => parseNumber(p));
  if (nums.some((n) => n.value === undefined || n.value < 0 || /e/i.test(String(n.value)))) return bad;
  const v = nums.map((n) => n.value);
  if (v.slice(1).some((x) => x >= 60)) return { message: 'minutes and seconds after the first part must be below 60', code: 'client_range' };
  if (v.slice(0, -1).some((x) => !Number.isInteger(x))) return { message: 'only the seconds of mm:ss may have decimals', code: 'client_type' };
  return { value: v.reduce((acc, x) => acc * 60 + x, 0) };
}

// ---- the API's messages in the display units ---------------------------------------------------

const NUM = String.raw`[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?`;
const RANGE = new RegExp(String.raw`^must be (.*) (m|m/s) \(got (${NUM})\)$`);
const IN_METRES = new RegExp(String.raw`(${NUM}) (m/s|m)(?![\w/^])`, 'g');

// An API message (SI) as the user reads it in feet: every "<number> m" (m/s) in ft (ft/s), 7
// significant digits; a range refusal at a field of kind 'depth' | 'speed' ("must be between 0 and
// 40000 m (got -0.3048)", whose bounds and value the API writes without a unit but the last) wholly
// in the field's unit. Unchanged in metres, and for any other kind; at a time field in mm:ss, its
// seconds in mm:ss (secondsInClock).
export function messageInUnits(message, kind, u = DEFAULT_UNITS) {
  // (Then on, as every message, to feet: a time field's message may name depths too.)
  if (kind === 'time' && u.time === 'mmss' && typeof message === 'string') message = secondsInClock(message);
  const d = DEPTH_UNITS[u.depth] ?? DEPTH_UNITS.m;
  if (d.toSI === 1 || typeof message !== 'string') return message;
  const conv = (x) => String(Number((Number(x) / d.toSI).toPrecision(7)));
  const range = RANGE.exec(message);
  if (range) {
    // (A field of another kind keeps its SI message whole rather than half converted.)
    if (!((kind === 'depth' && range[2] === 'm') || (kind === 'speed' && range[2] === 'm/s'))) return message;
    const unit = kind === 'speed' ? d.speed : d.label;
    // The bounds rounded inwards (a lower bound up, an upper one down), so that a bound read from the
    // message and typed back is taken: 40000 m is 131233.5958 ft, shown 131233.5 ft, not 131233.6 ft
    // (40000.00128 m, refused again). "between A and B": A lower, B upper; "at least", "greater
    // than", "above": lower; "at most", "less than", "below": upper.
    const words = range[1];
    const lowerFirst = /^(between|at least|greater than|above)/.test(words);
    let index = 0;
    const bounds = words.replace(new RegExp(NUM, 'g'), (x) => {
      const up = index++ === 0 ? lowerFirst : false;
      return inwardInUnit(Number(x), d.toSI, up);
    });
    return `must be ${bounds} ${unit} (got ${conv(range[3])} ${unit})`;
  }
  return message.replace(IN_METRES, (_, x, unit) => `${conv(x)} ${unit === 'm/s' ? d.speed : d.label}`);
}

// An SI bound x in a unit of toSI, at 7 significant digits, rounded towards the inside of the range
// (up: a lower bound) so that the text typed back (times toSI) still satisfies the bound.
function inwardInUnit(x, toSI, up) {
  const v = x / toSI;
  if (v === 0 || !Number.isFinite(v)) return String(v);
  const p = 10 ** (6 - Math.floor(Math.log10(Math.abs(v))));
  for (let k = 0; k < 3; ++k) {
    const r = Number(((up ? Math.ceil(v * p) + k : Math.floor(v * p) - k) / p).toPrecision(7));
    if (up ? r * toSI >= x : r * toSI <= x) return String(r);
  }
  return String(Number(v.toPrecision(7)));
}

const RANGE_S = new RegExp(String.raw`^must be (.*) s \(got (${NUM})\)$`);
const IN_SECONDS = new RegExp(String.raw`(${NUM}) s(?![\w/^])`, 'g');

// An API message at a field typed in mm:ss, in mm:ss: every "<number> s" as m:ss (h:mm:ss from an
// hour), and a range refusal ("must be between 0 and 10000000 s (got -5)") wholly: "must be between
// 0:00 and 2777:46:40 (got -0:05)". Exactly: the seconds after the minutes are the double's own
// digits (a minimum time of 33.21115901956308 s is 0:33.21115901956308, which typed back is that
// time to the last bit), so a bound read from the message is the bound.
function secondsInClock(message) {
  const range = RANGE_S.exec(message);
  if (range) return `must be ${range[1].replace(new RegExp(NUM, 'g'), exactClock)} (got ${exactClock(range[2])})`;
  return message.replace(IN_SECONDS, (_, x) => exactClock(x));
}
function exactClock(text) {
  const x = Number(text);
  if (!Number.isFinite(x)) return text;
  const a = Math.abs(x);
  const h = Math.floor(a / 3600), m = Math.floor((a - h * 3600) / 60);
  // (a - 3600 h - 60 m is exact: both are multiples of the ulp of a below 2^53, the result smaller.)
  const sec = a - h * 3600 - m * 60;
  const ss = String(sec);
  if (/e/i.test(ss) || a >= 2 ** 53) return `${text} s`;
  const pad = sec < 10 ? `0${ss}` : ss;
  return `${x < 0 ? '-' : ''}${h > 0 ? `${h}:${String(m).padStart(2, '0')}` : m}:${pad}`;
}

// ---- showing SI values ----------------------------------------------------------------------------

// The text of an SI value in a display unit, for an input (a unit switch rewrites the typed values
// with it): 10 significant digits; the value moves by at most 5e-10 of itself. Converting back does
// not always give the text it started from (50 m -> 164.0419948 ft -> 50.00000002 m), so the editor's
// unit switch (editor.js changeUnits) restores the text as typed when the field was not edited.
export function depthText(metres, unit = 'm') {
  if (!Number.isFinite(metres)) return '';
  return String(Number((metres / DEPTH_UNITS[unit].toSI).toPrecision(10)));
}
export const speedText = depthText;

export function timeText(seconds, unit = 's') {
  if (!Number.isFinite(seconds)) return '';
  if (unit !== 'mmss') return String(Number(seconds.toPrecision(12)));
  return mmss(seconds, 6);
}

// m:ss(.fff) with `decimals` digits of the seconds, trailing zeros dropped; h:mm:ss beyond an hour.
export function mmss(seconds, decimals = 1) {
  if (!Number.isFinite(seconds)) return '—';
  const sign = seconds < 0 ? '-' : '';
  const scale = 10 ** decimals;
  let total = Math.round(Math.abs(seconds) * scale) / scale;
  const h = Math.floor(total / 3600);
  total -= h * 3600;
  const m = Math.floor(total / 60);
  const sec = total - m * 60;
  let ss = sec.toFixed(decimals);
  if (ss.includes('.')) ss = ss.replace(/\.?0+$/, ''); // (trailing zeros of decimals only: 10 s stays 10)
  if (sec < 10) ss = `0${ss}`;
  return h > 0 ? `${sign}${h}:${String(m).padStart(2, '0')}:${ss}` : `${sign}${m}:${ss}`;
}

// How an SI value of kind 'depth' | 'speed' | 'time' is shown in the units `u` (unitsOf) on the
// result panels: `unit` (the label a table header names), `text(v)` the number alone (fmt's 4
// significant digits; mm:ss to a tenth of a second) and `withUnit(v)` the number with its unit
// ("32.81 ft", "0:25.5": a clock reading needs none). The full SI value stays in data-value.
export function shownAs(kind, u = DEFAULT_UNITS) {
  if (kind === 'time') {
    if (u.time === 'mmss') return { unit: 'mm:ss', text: (v) => mmss(v, 1), withUnit: (v) => mmss(v, 1) };
    return { unit: 's', text: (v) => fmt(v), withUnit: (v) => (Number.isFinite(v) ? `${fmt(v)} s` : fmt(v)) };
  }
  const d = DEPTH_UNITS[u.depth] ?? DEPTH_UNITS.m;
  const unit = kind === 'speed' ? d.speed : d.label;
  const text = (v) => (Number.isFinite(v) ? fmt(v / d.toSI) : fmt(v));
  return { unit, text, withUnit: (v) => (Number.isFinite(v) ? `${text(v)} ${unit}` : text(v)) };
}

// A depth for display with its unit ("32.81 ft"), `digits` significant.
export function showDepth(metres, unit = 'm', digits = 4) {
  if (!Number.isFinite(metres)) return '—';
  return `${round(metres / DEPTH_UNITS[unit].toSI, digits)} ${DEPTH_UNITS[unit].label}`;
}
export function showSpeed(mps, unit = 'm', digits = 3) {
  if (!Number.isFinite(mps)) return '—';
  return `${round(mps / DEPTH_UNITS[unit].toSI, digits)} ${DEPTH_UNITS[unit].speed}`;
}
export function showTime(seconds, unit = 's', digits = 4) {
  if (!Number.isFinite(seconds)) return '—';
  return unit === 'mmss' ? mmss(seconds, 1) : `${round(seconds, digits)} s`;
}

function round(v, digits) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  // Fixed notation for everyday magnitudes, with at least the integer digits.
  if (a >= 1e-3 && a < 1e9) {
    const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(a)));
    return String(Number(v.toFixed(Math.min(decimals, 12))));
  }
  return v.toPrecision(digits);
}

// ---- clock times ------------------------------------------------------------------------------

// The mission start: "HH:MM" or "HH:MM:SS" (a time of day, shown as typed: no time zone is
// assumed), or "" for none. Returns { value: seconds after midnight } or { error }.
export function readClock(text) {
  const t = String(text ?? '').trim();
  if (t === '') return { empty: true };
  const m = /^(\d{1,2}):(\d{2})(?::(\d{2}(?:\.\d+)?))?$/.exec(t);
  const bad = { message: 'is not a time of day: give HH:MM or HH:MM:SS (24 h)', code: 'client_type' };
  if (!m) return bad;
  const [h, min, sec] = [Number(m[1]), Number(m[2]), Number(m[3] ?? 0)];
  if (h > 23 || min > 59 || sec >= 60) return bad;
  return { value: h * 3600 + min * 60 + sec };
}

// The clock time `seconds` after a start of `startOfDay` seconds after midnight: "HH:MM:SS", with
// "+1d" (and so on) once past midnight. Seconds are rounded to the nearest whole second.
export function clockText(startOfDay, seconds) {
  if (!Number.isFinite(startOfDay) || !Number.isFinite(seconds)) return '—';
  const total = Math.round(startOfDay + seconds);
  const days = Math.floor(total / 86400);
  const rest = total - days * 86400;
  const hh = String(Math.floor(rest / 3600)).padStart(2, '0');
  const mm = String(Math.floor((rest % 3600) / 60)).padStart(2, '0');
  const ss = String(rest % 60).padStart(2, '0');
  return `${hh}:${mm}:${ss}${days > 0 ? ` +${days}d` : ''}`;
}

// The units line that exports and the brief carry.
export function unitsNote(u) {
  const d = DEPTH_UNITS[u.depth], t = TIME_UNITS[u.time];
  return `depths in ${d.label}, speeds in ${d.speed}, times in ${t.label}${u.start ? `, clock from ${u.start}` : ''}`;
}
