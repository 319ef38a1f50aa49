// The mission inputs. State is a flat object of strings, exactly what the user typed (so that a
// reload or a shared link restores "-40", not -40.0), plus the legs. This module has no DOM: it
// defines the defaults and (de)serialises the state for localStorage and the URL hash; request.js
// builds the API request the inputs stand for (from the table in fields.js).

import { parseNumber } from './fields.js';

export const STORAGE_KEY = 'heave.mission.v1';

// The simulation inputs (Simulate, Compare, Monte-Carlo): state key -> URL hash key, default (as
// typed; '' = left out of the request, so the API's default applies) and, for choices, the values.
// Checkboxes hold '1' or '0'. Their hash carries only the fields that differ from these defaults.
export const SIM_FIELDS = Object.freeze({
  simRef: { hash: 'ref', def: 'time_optimal', choices: ['time_optimal', 'quintic', 'filtered_step', 'step'] },
  ctrl: { hash: 'ctrl', def: 'sliding_mode', choices: ['sliding_mode', 'pid', 'feedforward'] },
  smLambda: { hash: 'lam', def: '2' },
  smSwitching: { hash: 'sw', def: 'boundary_layer', choices: ['boundary_layer', 'sign'] },
  smPhi: { hash: 'phi', def: '0.01' },
  smSurface: { hash: 'surf', def: 'proportional', choices: ['proportional', 'integral'] },
  smGain: { hash: 'k', def: '' },
  unA: { hash: 'da', def: '' }, unB: { hash: 'db', def: '' }, unN: { hash: 'dn', def: '' },
  unD: { hash: 'dd', def: '' }, unAmax: { hash: 'amx', def: '' }, unEta: { hash: 'eta', def: '' },
  pidBw: { hash: 'pbw', def: '' }, pidKp: { hash: 'kp', def: '' }, pidKi: { hash: 'ki', def: '' }, pidKd: { hash: 'kd', def: '' },
  pidAw: { hash: 'aw', def: 'clamping', choices: ['none', 'clamping', 'back_calculation'] },
  pidKt: { hash: 'kt', def: '' },
  pidHover: { hash: 'phov', def: '1', choices: ['1', '0'] },
  pidTraj: { hash: 'ptraj', def: '0', choices: ['1', '0'] },
  truthA: { hash: 'ta', def: '20' }, truthB: { hash: 'tb', def: '0' }, truthN: { hash: 'tn', def: '1' },
  simActMin: { hash: 'samin', def: '' }, simActMax: { hash: 'samax', def: '' },
  actLag: { hash: 'tau', def: '0' }, actRate: { hash: 'rl', def: '0' },
  dConst: { hash: 'dc', def: '0' }, dLoss: { hash: 'dl', def: '0' }, dRampStart: { hash: 'dr0', def: '' }, dRampEnd: { hash: 'dr1', def: '' },
  sineAmp: { hash: 'sa', def: '2' }, sineFreq: { hash: 'sf', def: '0.1' }, sinePhase: { hash: 'sp', def: '0' },
  rndRms: { hash: 'rr', def: '0' }, rndFmin: { hash: 'rf0', def: '' }, rndFmax: { hash: 'rf1', def: '' }, rndComp: { hash: 'rc', def: '' },
  senNoise: { hash: 'sn', def: '0' }, senBias: { hash: 'sb', def: '0' }, senRate: { hash: 'sr', def: '' },
  estKind: { hash: 'est', def: 'true_velocity', choices: ['observer', 'difference_filter', 'true_velocity'] },
  estBw: { hash: 'ebw', def: '10' },
  simRate: { hash: 'hz', def: '100' }, simStep: { hash: 'h', def: '0.001' },
  simHorizon: { hash: 'hor', def: '' }, simSettle: { hash: 'set', def: '' },
  simSync: { hash: 'sync', def: '1', choices: ['1', '0'] },
  seriesPts: { hash: 'pts', def: '1000' }, arrTol: { hash: 'tol', def: '' },
  mcRuns: { hash: 'runs', def: '100' }, mcSeed: { hash: 'seed', def: '1' },
  mcSampling: { hash: 'smp', def: 'uniform', choices: ['uniform', 'corners'] },
  mcSpreadA: { hash: 'spa', def: '30' }, mcSpreadB: { hash: 'spb', def: '30' }, mcSpreadN: { hash: 'spn', def: '' },
  mcBand: { hash: 'band', def: '200' },
  mcWorst: { hash: 'worst', def: 'max_error_m', choices: ['max_error_m', 'rms_error_m', 'arrival_time_s', 'overshoot_m', 'abs_steady_state_error_m', 'time_saturated_s', 'thrust_squared_n2_s'] },
  mcVaryDist: { hash: 'vd', def: '1', choices: ['1', '0'] },
  mcVaryNoise: { hash: 'vn', def: '1', choices: ['1', '0'] },
  envMin: { hash: 'emin', def: '' }, envMax: { hash: 'emax', def: '' }, envSeabed: { hash: 'ebed', def: '' },
  envAltitude: { hash: 'ealt', def: '' }, envRisk: { hash: 'erisk', def: '' },
  hotel: { hash: 'pw', def: '' }, powerTable: { hash: 'ptab', def: '' }, diskArea: { hash: 'pda', def: '' },
  efficiency: { hash: 'peff', def: '' }, waterDensity: { hash: 'prho', def: '' },
  battery: { hash: 'bat', def: '' }, batteryReserve: { hash: 'bres', def: '' },
  objective: { hash: 'obj', def: 'time', choices: ['time', 'energy'] },
});

export const DEFAULTS = Object.freeze({
  vehicleMode: 'preset', // preset | coefficients | physical
  preset: 'remus-like',
  a: '65.979', b: '131', n: '7',
  mass: '30.479', addedMass: '35.5', dragPhys: '131', weight: '299', buoyancy: '306',
  thrustMode: 'actuator', // actuator | designed
  actMin: '-40', actMax: '40', margin: '23', // covers the default simulation's K (22.2 N)
  uMin: '-30', uMax: '30',
  z0: '0', v0: '0',
  legs: Object.freeze([Object.freeze({ depth: '10', dwell: '0', vmax: '', by: '' })]),
  maxSpeed: '', arriveBy: '',
  samples: '400',
  // Page settings, not request fields: the display units and the mission's start time (units.js).
  depthUnit: 'm', timeUnit: 's', missionStart: '',
  ...Object.fromEntries(Object.entries(SIM_FIELDS).map(([k, f]) => [k, f.def])),
});

// The state keys that are page settings (no request field holds them).
export const PAGE_SETTINGS = Object.freeze(['depthUnit', 'timeUnit', 'missionStart']);

const ENUMS = {
  vehicleMode: ['preset', 'coefficients', 'physical'], thrustMode: ['actuator', 'designed'],
  depthUnit: ['m', 'ft'], timeUnit: ['s', 'mmss'],
  ...Object.fromEntries(Object.entries(SIM_FIELDS).filter(([, f]) => f.choices).map(([k, f]) => [k, f.choices])),
};
export const MAX_LEGS = 1000;

// URL hash keys; only the fields that the active vehicle and thrust forms use are written.
const HASH_KEYS = {
  vehicleMode: 'veh', preset: 'preset', a: 'a', b: 'b', n: 'n',
  mass: 'm', addedMass: 'ma', dragPhys: 'bp', weight: 'w', buoyancy: 'buoy',
  thrustMode: 'thr', actMin: 'amin', actMax: 'amax', margin: 'margin', uMin: 'u1', uMax: 'u2',
  z0: 'z0', v0: 'v0', maxSpeed: 'vmax', arriveBy: 'by', samples: 'samples',
  depthUnit: 'du', timeUnit: 'tu', missionStart: 't0',
  ...Object.fromEntries(Object.entries(SIM_FIELDS).map(([k, f]) => [k, f.hash])),
};
const VEHICLE_FIELDS = {
  preset: ['preset'],
  coefficients: ['a', 'b', 'n'],
  physical: ['mass', 'addedMass', 'dragPhys', 'weight', 'buoyancy'],
};
const THRUST_FIELDS = { actuator: ['actMin', 'actMax', 'margin'], designed: ['uMin', 'uMax'] };
const COMMON_FIELDS = ['z0', 'v0', 'maxSpeed', 'arriveBy', 'samples'];
// A leg's fields, in the order of the link's "depth:dwell:vmax:by" (trailing empty ones left out).
export const LEG_KEYS = Object.freeze(['depth', 'dwell', 'vmax', 'by']);
const legOf = (l) => Object.fromEntries(LEG_KEYS.map((k) => [k, typeof l?.[k] === 'string' ? l[k].slice(0, 64) : '']));

export function cloneState(s) {
  return { ...s, legs: s.legs.map((l) => ({ ...l })) };
}

export function defaultState() {
  return cloneState(DEFAULTS);
}

// The longest text a field keeps (64 characters but the power table's up to 1000 thrust:power pairs).
const MAX_TEXT = { powerTable: 24000 };

// Copies the known, well-typed fields of `raw` over the defaults; anything else is dropped.
export function sanitize(raw) {
  const s = defaultState();
  if (!raw || typeof raw !== 'object') return s;
  for (const k of Object.keys(HASH_KEYS)) {
    if (typeof raw[k] !== 'string') continue;
    if (ENUMS[k] && !ENUMS[k].includes(raw[k])) continue;
    s[k] = raw[k].slice(0, MAX_TEXT[k] ?? 64);
  }
  if (Array.isArray(raw.legs) && raw.legs.length > 0) {
    s.legs = raw.legs.slice(0, MAX_LEGS).map(legOf);
  }
  return s;
}

// "#veh=preset&preset=remus-like&...&legs=10:0,5:30". ':' and ',' need no escaping in a fragment.
export function stateToHash(s) {
  const keys = [
    'vehicleMode', ...VEHICLE_FIELDS[s.vehicleMode],
    'thrustMode', ...THRUST_FIELDS[s.thrustMode],
    ...COMMON_FIELDS,
  ];
  const enc = (v) => encodeURIComponent(v).replace(/%3A/gi, ':').replace(/%2C/gi, ',');
  const parts = keys.map((k) => `${HASH_KEYS[k]}=${enc(s[k])}`);
  // A leg's fields are fully escaped (a time typed as mm:ss holds a ':'), the separators are not.
  const leg = (l) => {
    const f = LEG_KEYS.map((k) => encodeURIComponent(l[k] ?? ''));
    while (f.length > 2 && f[f.length - 1] === '') f.pop();
    return f.join(':');
  };
  parts.push(`legs=${s.legs.map(leg).join(',')}`);
  for (const k of PAGE_SETTINGS) if (s[k] !== DEFAULTS[k]) parts.push(`${HASH_KEYS[k]}=${enc(s[k])}`);
  for (const [k, f] of Object.entries(SIM_FIELDS)) if (s[k] !== f.def) parts.push(`${f.hash}=${enc(s[k])}`);
  return `#${parts.join('&')}`;
}

// The state a hash stands for, or null when the hash holds no mission.
export function hashToState(hash) {
  const text = String(hash || '').replace(/^#/, '');
  if (!text) return null;
  const params = new URLSearchParams(text);
  if (!params.has('veh') && !params.has('legs')) return null;
  const raw = {};
  for (const [k, short] of Object.entries(HASH_KEYS)) {
    if (params.has(short)) raw[k] = params.get(short);
  }
  // The legs from the raw text: their separators are the unescaped ',' and ':'.
  const legsText = text.split('&').find((p) => p.startsWith('legs='));
  if (legsText !== undefined) {
    const dec = (t) => {
      try {
        return decodeURIComponent(t.replace(/\+/g, ' '));
      } catch {
        return '';
      }
    };
    raw.legs = legsText.slice(5).split(',').map((pair) => {
      const f = pair.split(':');
      return Object.fromEntries(LEG_KEYS.map((k, i) => [k, dec(f[i] ?? '')]));
    });
  }
  return sanitize(raw);
}

// Restores from the URL first (a shared link), then from localStorage, else the defaults.
export function restoreState(location, storage) {
  const fromHash = hashToState(location.hash);
  if (fromHash) return { state: fromHash, source: 'link' };
  try {
    const saved = storage?.getItem(STORAGE_KEY);
    if (saved) return { state: sanitize(JSON.parse(saved)), source: 'storage' };
  } catch {
    // unreadable or blocked storage: fall through to the defaults
  }
  return { state: defaultState(), source: 'defaults' };
}

export function saveState(s, storage) {
  try {
    storage?.setItem(STORAGE_KEY, JSON.stringify(s));
  } catch {
    // storage full or blocked: the URL still carries the state
  }
}

// The designed thrust bounds the inputs imply (before the server says so), or null.
export function designedThrust(s) {
  if (s.thrustMode === 'designed') return { min: num(s.uMin), max: num(s.uMax) };
  const lo = num(s.actMin), hi = num(s.actMax), m = s.margin.trim() === '' ? 0 : num(s.margin);
  return { min: lo + m, max: hi - m };
}

export function actuatorLimits(s) {
  return s.thrustMode === 'actuator' ? { min: num(s.actMin), max: num(s.actMax) } : null;
}

export const isSchedule = (s) => s.legs.length > 1;

// A number input's value, NaN when empty or not a number (read as the requests read it).
function num(text) {
  return parseNumber(text).value ?? NaN;
}

// ---- the nominal and true vehicles (the simulation requests: request.js) ----------------------

// The nominal coefficients {a, b, n} the inputs stand for (a preset's from the loaded list), or null.
export function nominalVehicle(s, vehicles = []) {
  if (s.vehicleMode === 'preset') {
    const v = vehicles.find((p) => p.id === s.preset)?.vehicle;
    return v ? { a: v.inertia_kg, b: v.drag_kg_per_m, n: v.net_buoyancy_n } : null;
  }
  const v = s.vehicleMode === 'coefficients'
    ? { a: num(s.a), b: num(s.b), n: num(s.n) }
    : { a: num(s.mass) + num(s.addedMass), b: num(s.dragPhys), n: num(s.buoyancy) - num(s.weight) };
  return Object.values(v).every(Number.isFinite) ? v : null;
}

// The true plant of the "True vehicle" inputs: a and b as % errors on the nominal, N as an added
// force. Null when there is no error (the truth is the nominal vehicle: nothing to send) or no
// nominal; NaN parts where an input is not a number.
export function truthFromErrors(s, nominal) {
  const pa = num0(s.truthA), pb = num0(s.truthB), dn = num0(s.truthN);
  if (pa === 0 && pb === 0 && dn === 0) return null;
  if (!nominal) return undefined;
  return { inertia_kg: nominal.a * (1 + pa / 100), drag_kg_per_m: nominal.b * (1 + pb / 100), net_buoyancy_n: nominal.n + dn };
}

function num0(text) {
  const r = parseNumber(text);
  return r.empty ? 0 : r.value ?? NaN;
}
