// The mission inputs. State is a flat object of strings, exactly what the user typed (so that a
// reload or a shared link restores "-40", not -40.0), plus the legs. This module has no DOM: it
// defines the defaults, (de)serialises the state for localStorage and the URL hash, and builds the
// API request the inputs stand for.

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
  estKind: { hash: 'est', def: 'observer', choices: ['observer', 'difference_filter', 'true_velocity'] },
  estBw: { hash: 'ebw', def: '10' },
  simRate: { hash: 'hz', def: '100' }, simStep: { hash: 'h', def: '0.001' },
  simHorizon: { hash: 'hor', def: '' }, simSettle: { hash: 'set', def: '' },
  simSync: { hash: 'sync', def: '0', choices: ['1', '0'] },
  seriesPts: { hash: 'pts', def: '1000' }, arrTol: { hash: 'tol', def: '' },
  mcRuns: { hash: 'runs', def: '100' }, mcSeed: { hash: 'seed', def: '1' },
  mcSampling: { hash: 'smp', def: 'uniform', choices: ['uniform', 'corners'] },
  mcSpreadA: { hash: 'spa', def: '30' }, mcSpreadB: { hash: 'spb', def: '30' }, mcSpreadN: { hash: 'spn', def: '' },
  mcBand: { hash: 'band', def: '200' },
  mcWorst: { hash: 'worst', def: 'max_error_m', choices: ['max_error_m', 'rms_error_m', 'arrival_time_s', 'overshoot_m', 'abs_steady_state_error_m', 'time_saturated_s', 'thrust_squared_n2_s'] },
  mcVaryDist: { hash: 'vd', def: '1', choices: ['1', '0'] },
  mcVaryNoise: { hash: 'vn', def: '1', choices: ['1', '0'] },
});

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
  ...Object.fromEntries(Object.entries(SIM_FIELDS).map(([k, f]) => [k, f.def])),
});

const ENUMS = {
  vehicleMode: ['preset', 'coefficients', 'physical'], thrustMode: ['actuator', 'designed'],
  ...Object.fromEntries(Object.entries(SIM_FIELDS).filter(([, f]) => f.choices).map(([k, f]) => [k, f.choices])),
};
export const MAX_LEGS = 1000;

// URL hash keys; only the fields that the active vehicle and thrust forms use are written.
const HASH_KEYS = {
  vehicleMode: 'veh', preset: 'preset', a: 'a', b: 'b', n: 'n',
  mass: 'm', addedMass: 'ma', dragPhys: 'bp', weight: 'w', buoyancy: 'buoy',
  thrustMode: 'thr', actMin: 'amin', actMax: 'amax', margin: 'margin', uMin: 'u1', uMax: 'u2',
  z0: 'z0', v0: 'v0', maxSpeed: 'vmax', arriveBy: 'by', samples: 'samples',
  ...Object.fromEntries(Object.entries(SIM_FIELDS).map(([k, f]) => [k, f.hash])),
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

// ---- simulation requests ----------------------------------------------------------------------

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
  const t = String(text).trim();
  return t === '' ? 0 : Number(t);
}

// Drops empty objects, so that an untouched group falls to the API's defaults.
function prune(obj) {
  for (const [k, v] of Object.entries(obj)) {
    if (v && typeof v === 'object' && !Array.isArray(v)) {
      prune(v);
      if (Object.keys(v).length === 0) delete obj[k];
    }
  }
  return obj;
}

const on = (v) => v === '1';

// The simulation fields every simulation request shares; `kind`: 'simulate' | 'compare' | 'montecarlo'.
function simulationParts(s, put, body, kind) {
  const ctl = { kind: s.ctrl };
  if (s.ctrl === 'sliding_mode') {
    const sm = {};
    put(sm, 'lambda_per_s', 'smLambda', '/controller/sliding_mode/lambda_per_s');
    sm.switching = s.smSwitching;
    if (s.smSwitching === 'boundary_layer') put(sm, 'boundary_layer_m_s', 'smPhi', '/controller/sliding_mode/boundary_layer_m_s');
    sm.surface = s.smSurface;
    put(sm, 'gain_n', 'smGain', '/controller/sliding_mode/gain_n');
    const u = {};
    const up = '/controller/sliding_mode/uncertainty/';
    put(u, 'inertia_kg', 'unA', `${up}inertia_kg`);
    put(u, 'drag_kg_per_m', 'unB', `${up}drag_kg_per_m`);
    put(u, 'net_buoyancy_n', 'unN', `${up}net_buoyancy_n`);
    put(u, 'disturbance_n', 'unD', `${up}disturbance_n`);
    put(u, 'inertia_max_kg', 'unAmax', `${up}inertia_max_kg`);
    put(u, 'eta_m_s2', 'unEta', `${up}eta_m_s2`);
    sm.uncertainty = u;
    ctl.sliding_mode = sm;
  } else if (s.ctrl === 'pid') {
    const p = {};
    put(p, 'bandwidth_rad_s', 'pidBw', '/controller/pid/bandwidth_rad_s');
    put(p, 'kp_n_per_m', 'pidKp', '/controller/pid/kp_n_per_m');
    put(p, 'ki_n_per_m_s', 'pidKi', '/controller/pid/ki_n_per_m_s');
    put(p, 'kd_n_s_per_m', 'pidKd', '/controller/pid/kd_n_s_per_m');
    p.anti_windup = s.pidAw;
    if (s.pidAw === 'back_calculation') put(p, 'tracking_gain_per_s', 'pidKt', '/controller/pid/tracking_gain_per_s');
    p.hover_feedforward = on(s.pidHover);
    p.trajectory_feedforward = on(s.pidTraj);
    ctl.pid = p;
  }
  body.controller = ctl;

  const act = {};
  put(act, 'min_n', 'simActMin', '/actuator/min_n');
  put(act, 'max_n', 'simActMax', '/actuator/max_n');
  put(act, 'time_constant_s', 'actLag', '/actuator/time_constant_s');
  put(act, 'rate_limit_n_per_s', 'actRate', '/actuator/rate_limit_n_per_s');
  body.actuator = act;

  const d = {};
  put(d, 'constant_n', 'dConst', '/disturbance/constant_n');
  put(d, 'buoyancy_loss_n', 'dLoss', '/disturbance/buoyancy_loss_n');
  put(d, 'ramp_start_s', 'dRampStart', '/disturbance/ramp_start_s');
  put(d, 'ramp_end_s', 'dRampEnd', '/disturbance/ramp_end_s');
  d.sine = {};
  put(d.sine, 'amplitude_n', 'sineAmp', '/disturbance/sine/amplitude_n');
  put(d.sine, 'frequency_hz', 'sineFreq', '/disturbance/sine/frequency_hz');
  put(d.sine, 'phase_rad', 'sinePhase', '/disturbance/sine/phase_rad');
  d.random = {};
  put(d.random, 'rms_n', 'rndRms', '/disturbance/random/rms_n');
  put(d.random, 'frequency_min_hz', 'rndFmin', '/disturbance/random/frequency_min_hz');
  put(d.random, 'frequency_max_hz', 'rndFmax', '/disturbance/random/frequency_max_hz');
  put(d.random, 'components', 'rndComp', '/disturbance/random/components');
  body.disturbance = d;

  const sensor = {};
  put(sensor, 'rate_hz', 'senRate', '/sensor/rate_hz');
  put(sensor, 'noise_m', 'senNoise', '/sensor/noise_m');
  put(sensor, 'bias_m', 'senBias', '/sensor/bias_m');
  body.sensor = sensor;
  body.estimator = { kind: s.estKind };
  if (s.estKind !== 'true_velocity') put(body.estimator, 'bandwidth_rad_s', 'estBw', '/estimator/bandwidth_rad_s');

  const sim = {};
  put(sim, 'controller_rate_hz', 'simRate', '/simulation/controller_rate_hz');
  put(sim, 'plant_step_s', 'simStep', '/simulation/plant_step_s');
  put(sim, 'horizon_s', 'simHorizon', '/simulation/horizon_s');
  put(sim, 'settle_time_s', 'simSettle', '/simulation/settle_time_s');
  if (on(s.simSync)) sim.sync_to_reference = true;
  body.simulation = sim;
  body.metrics = {};
  put(body.metrics, 'arrival_tolerance_m', 'arrTol', '/metrics/arrival_tolerance_m');
  if (kind !== 'montecarlo') put(body, 'series_points', 'seriesPts', '/series_points');
}

// Simulate: the mission (one leg: target_depth_m; several: legs, a schedule reference) through the
// closed loop. Compare: one depth change, the three references. Monte-Carlo: drawn truths.
// `ctx.vehicles`: the presets (for the nominal model the truth's % errors apply to).
export function buildSimulationRequest(kind, s, bad = new Set(), ctx = {}) {
  const errors = [];
  const put = fieldWriter(s, bad, errors);
  const schedule = isSchedule(s);
  const body = missionParts(s, put);
  if (kind === 'simulate' && schedule) {
    body.legs = s.legs.map((_, i) => {
      const leg = {};
      put(leg, 'target_depth_m', `legs.${i}.depth`, `/legs/${i}/target_depth_m`);
      put(leg, 'dwell_s', `legs.${i}.dwell`, `/legs/${i}/dwell_s`);
      return leg;
    });
  } else if (kind === 'compare' && schedule) {
    errors.push({ field: '/legs', message: 'Compare takes one depth change: keep a single leg', code: 'client_not_applicable' });
  } else {
    put(body, 'target_depth_m', 'legs.0.depth', '/target_depth_m');
    if (kind !== 'compare') put(body, 'arrive_by_s', 'arriveBy', '/arrive_by_s');
  }
  // A speed limit is the time-optimal reference's: Compare sends it, for the API to refuse with its reason.
  put(body, 'max_speed_m_s', 'maxSpeed', '/max_speed_m_s');
  if (kind === 'simulate' && s.simRef !== 'time_optimal') body.reference = s.simRef;

  if (kind !== 'montecarlo') {
    const bad3 = ['truthA', 'truthB', 'truthN'].filter((k) => bad.has(k) || !Number.isFinite(num0(s[k])));
    for (const k of bad3) errors.push({ field: { truthA: '/truth/inertia_kg', truthB: '/truth/drag_kg_per_m', truthN: '/truth/net_buoyancy_n' }[k], message: 'is not a number', code: 'client_type' });
    const truth = bad3.length === 0 ? truthFromErrors(s, nominalVehicle(s, ctx.vehicles)) : null;
    if (truth === undefined) {
      errors.push({ field: '', message: 'the nominal vehicle is not known yet (presets not loaded, or a coefficient missing): the true vehicle cannot be derived from the % errors', code: 'client_nominal' });
    } else if (truth) {
      body.truth = truth;
    }
  }
  simulationParts(s, put, body, kind);
  if (kind === 'montecarlo') {
    const mc = {};
    put(mc, 'runs', 'mcRuns', '/monte_carlo/runs');
    put(mc, 'seed', 'mcSeed', '/monte_carlo/seed');
    mc.sampling = s.mcSampling;
    mc.spread = {};
    putScaled(s, bad, errors, mc.spread, 'inertia_fraction', 'mcSpreadA', '/monte_carlo/spread/inertia_fraction');
    putScaled(s, bad, errors, mc.spread, 'drag_fraction', 'mcSpreadB', '/monte_carlo/spread/drag_fraction');
    put(mc.spread, 'net_buoyancy_n', 'mcSpreadN', '/monte_carlo/spread/net_buoyancy_n');
    mc.vary_disturbance = on(s.mcVaryDist);
    mc.vary_noise = on(s.mcVaryNoise);
    mc.worst_by = s.mcWorst;
    put(mc, 'band_points', 'mcBand', '/monte_carlo/band_points');
    body.monte_carlo = mc;
  }
  prune(body);
  const toInput = (pointer) => (!schedule && pointer === '/target_depth_m' ? '/legs/0/target_depth_m' : pointer);
  return { endpoint: `/api/v1/${kind}`, body, errors, toInput };
}

// A percentage input sent as a fraction (30 -> 0.3).
function putScaled(s, bad, errors, obj, key, stateKey, pointer) {
  const text = String(s[stateKey]).trim();
  const v = Number(text);
  if (bad.has(stateKey) || (text !== '' && !Number.isFinite(v))) errors.push({ field: pointer, message: 'is not a number', code: 'client_type' });
  else if (text !== '') obj[key] = v / 100;
}
