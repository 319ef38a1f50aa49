// The mission inputs. State is a flat object of strings, exactly what the user typed (so that a
// reload or a shared link restores "-40", not -40.0), plus the legs. This module has no DOM: it
// defines the defaults, (de)serialises the state for localStorage and the URL hash, and builds the
// API request the inputs stand for.

export const STORAGE_KEY = 'heave.mission.v1';

export const DEFAULTS = Object.freeze({
  vehicleMode: 'preset', // preset | coefficients | physical
  preset: 'remus-like',
  a: '65.979', b: '131', n: '7',
  mass: '30.479', addedMass: '35.5', dragPhys: '131', weight: '299', buoyancy: '306',
  thrustMode: 'actuator', // actuator | designed
  actMin: '-40', actMax: '40', margin: '10',
  uMin: '-30', uMax: '30',
  z0: '0', v0: '0',
  legs: Object.freeze([Object.freeze({ depth: '10', dwell: '0' })]),
  maxSpeed: '', arriveBy: '',
  samples: '400',
});

const ENUMS = { vehicleMode: ['preset', 'coefficients', 'physical'], thrustMode: ['actuator', 'designed'] };
export const MAX_LEGS = 1000;

// URL hash keys; only the fields that the active vehicle and thrust forms use are written.
const HASH_KEYS = {
  vehicleMode: 'veh', preset: 'preset', a: 'a', b: 'b', n: 'n',
  mass: 'm', addedMass: 'ma', dragPhys: 'bp', weight: 'w', buoyancy: 'buoy',
  thrustMode: 'thr', actMin: 'amin', actMax: 'amax', margin: 'margin', uMin: 'u1', uMax: 'u2',
  z0: 'z0', v0: 'v0', maxSpeed: 'vmax', arriveBy: 'by', samples: 'samples',
};
const VEHICLE_FIELDS = {
  preset: ['preset'],
  coefficients: ['a', 'b', 'n'],
  physical: ['mass', 'addedMass', 'dragPhys', 'weight', 'buoyancy'],
};
const THRUST_FIELDS = { actuator: ['actMin', 'actMax', 'margin'], designed: ['uMin', 'uMax'] };
const COMMON_FIELDS = ['z0', 'v0', 'maxSpeed', 'arriveBy', 'samples'];

export function cloneState(s) {
  return { ...s, legs: s.legs.map((l) => ({ ...l })) };
}

export function defaultState() {
  return cloneState(DEFAULTS);
}

// Copies the known, well-typed fields of `raw` over the defaults; anything else is dropped.
export function sanitize(raw) {
  const s = defaultState();
  if (!raw || typeof raw !== 'object') return s;
  for (const k of Object.keys(HASH_KEYS)) {
    if (typeof raw[k] !== 'string') continue;
    if (ENUMS[k] && !ENUMS[k].includes(raw[k])) continue;
    s[k] = raw[k].slice(0, 64);
  }
  if (Array.isArray(raw.legs) && raw.legs.length > 0) {
    s.legs = raw.legs.slice(0, MAX_LEGS).map((l) => ({
      depth: typeof l?.depth === 'string' ? l.depth.slice(0, 64) : '',
      dwell: typeof l?.dwell === 'string' ? l.dwell.slice(0, 64) : '',
    }));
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
  parts.push(`legs=${s.legs.map((l) => `${enc(l.depth)}:${enc(l.dwell)}`).join(',')}`);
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
  if (params.has('legs')) {
    raw.legs = params.get('legs').split(',').map((pair) => {
      const [depth = '', dwell = ''] = pair.split(':');
      return { depth, dwell };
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

function num(text) {
  const t = String(text).trim();
  return t === '' ? NaN : Number(t);
}

// Request building. `bad` is the set of state keys (or "legs.<i>.depth") whose input holds text that
// is not a number: those give client-side errors, as the browser reports such an input as empty.
// An empty field is left out, so that the server says "is required" next to it when it is.
// Every builder returns { endpoint, body, errors: [{field, message, code}], toInput(pointer) }.

// A writer of numeric fields: put(obj, apiKey, stateKey, pointer).
function fieldWriter(s, bad, errors) {
  return (obj, key, stateKey, pointer) => {
    const text = String(stateKey.startsWith('legs.') ? legValue(s, stateKey) : s[stateKey]).trim();
    const v = Number(text);
    if (bad.has(stateKey) || (text !== '' && !Number.isFinite(v))) {
      errors.push({ field: pointer, message: 'is not a number', code: 'client_type' });
    } else if (text !== '') {
      obj[key] = v; // as typed: the server refuses 3.5 samples with its own message
    }
  };
}

// The parts every request shares (vehicle, thrust, start): later builders (simulate, compare,
// Monte-Carlo) start from these too.
export function missionParts(s, put) {
  const vehicle = {};
  if (s.vehicleMode === 'preset') {
    vehicle.preset = s.preset;
  } else if (s.vehicleMode === 'coefficients') {
    put(vehicle, 'inertia_kg', 'a', '/vehicle/inertia_kg');
    put(vehicle, 'drag_kg_per_m', 'b', '/vehicle/drag_kg_per_m');
    put(vehicle, 'net_buoyancy_n', 'n', '/vehicle/net_buoyancy_n');
  } else {
    put(vehicle, 'mass_kg', 'mass', '/vehicle/mass_kg');
    put(vehicle, 'added_mass_kg', 'addedMass', '/vehicle/added_mass_kg');
    put(vehicle, 'drag_kg_per_m', 'dragPhys', '/vehicle/drag_kg_per_m');
    put(vehicle, 'weight_n', 'weight', '/vehicle/weight_n');
    put(vehicle, 'buoyancy_n', 'buoyancy', '/vehicle/buoyancy_n');
  }
  const thrust = {};
  if (s.thrustMode === 'actuator') {
    put(thrust, 'actuator_min_n', 'actMin', '/thrust/actuator_min_n');
    put(thrust, 'actuator_max_n', 'actMax', '/thrust/actuator_max_n');
    put(thrust, 'margin_n', 'margin', '/thrust/margin_n');
  } else {
    put(thrust, 'min_n', 'uMin', '/thrust/min_n');
    put(thrust, 'max_n', 'uMax', '/thrust/max_n');
  }
  const start = {};
  put(start, 'depth_m', 'z0', '/start/depth_m');
  put(start, 'velocity_m_s', 'v0', '/start/velocity_m_s');
  return { vehicle, thrust, start };
}

// Plan: one leg -> POST /api/v1/plan, several -> POST /api/v1/schedule.
export function buildPlanRequest(s, bad = new Set()) {
  const errors = [];
  const put = fieldWriter(s, bad, errors);
  const schedule = isSchedule(s);
  const body = missionParts(s, put);
  if (schedule) {
    body.legs = s.legs.map((_, i) => {
      const leg = {};
      put(leg, 'target_depth_m', `legs.${i}.depth`, `/legs/${i}/target_depth_m`);
      put(leg, 'dwell_s', `legs.${i}.dwell`, `/legs/${i}/dwell_s`);
      return leg;
    });
  } else {
    put(body, 'target_depth_m', 'legs.0.depth', '/target_depth_m');
    put(body, 'arrive_by_s', 'arriveBy', '/arrive_by_s');
  }
  put(body, 'max_speed_m_s', 'maxSpeed', '/max_speed_m_s');
  put(body, 'samples', 'samples', '/samples');

  // The JSON pointer of the request -> the pointer of the input (data-pointer) that holds it.
  const toInput = (pointer) => (!schedule && pointer === '/target_depth_m' ? '/legs/0/target_depth_m' : pointer);
  return { endpoint: schedule ? '/api/v1/schedule' : '/api/v1/plan', body, errors, toInput };
}

function legValue(s, key) {
  const [, i, field] = key.split('.');
  return s.legs[Number(i)]?.[field] ?? '';
}
