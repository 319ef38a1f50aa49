// The request fields of the page: one row per field of a request that an input holds. The row says
// where the value goes (the JSON pointer of the request), which state key (input name) holds it, how
// it is read (a number, a choice, a checkbox), its scale (a % input sent as a fraction) and when it
// applies: which actions send it, for one leg or several, and under which choices of the form. Every
// request the page makes is built from this table (request.js), and web/test/fields.test.mjs checks it
// against index.html (an input of that name with that data-pointer, shown under the same choices) and
// against api/openapi.json (the pointer is a field of the action's request schema).
//
// Row: { key, pointer, type, actions, legs?, when?, scale?, input?, unsent? }
//   key      state key (= the input's name); 'legs.*.depth' for a field of every leg
//   pointer  where it goes in the request; '/legs/*/...' for a field of every leg
//   type     'number' (typed text, parsed by parseNumber; empty = left out, the API's default applies),
//            'choice' (a select's value, sent as the string), 'bool' (a checkbox, sent as true/false),
//            'flag' (a checkbox sent only when on), 'derived' (built from several inputs: request.js),
//            'pairs' (typed "a:b, c:d" pairs, sent as an array of [a, b]: energy.js parsePowerTable)
//   actions  the actions that send it: 'plan' (POST /plan or /schedule), 'simulate', 'compare', 'montecarlo'
//   legs     'one': only in a request of a single leg; 'many': only in a schedule (several legs)
//   when     the choices under which it applies, ['ctrl=pid', 'pidAw=back_calculation']; index.html
//            shows the input only under them (data-mode, data-show, data-enable), so that what is
//            disabled is never sent
//   scale    the factor from the input to the request (a percentage: 0.01)
//   range    { lo?, hi?, loOpen?, hiOpen?, unit? }: the API's bounds in the input's own units (a %
//            input: 0 to 100 %), checked at the field before sending and for every action, also one
//            that does not send the field (rangeError): a value the API would refuse in other units
//            (a fraction), or refuse only when another action sends it, is refused where it is typed
//   omit     a choice's value that is left out of the request (the API's default)
//   input    the data-pointer of the input, when it differs from the request's pointer
//   unsent   action -> why that action does not send the field although the form shows it; the
//            panel says so (e.g. Compare flies every reference at its fastest: no arrive-by)
//   truth    (a derived row of the true vehicle) { of, typed, name, lo, hi, unit }: the API's bounds
//            [lo, hi] (in `unit`) on the truth made from the nominal coefficient `of` and the error
//            typed (`typed`: '%' of it, or 'N' added), refused at the field in `typed` (truthRangeError)
//   unit     'depth' | 'speed' | 'time': typed in the page's display unit (metres or feet, m/s or
//            ft/s, seconds or mm:ss; units.js) and sent in SI

export const ACTIONS = Object.freeze(['plan', 'simulate', 'compare', 'montecarlo']);
const ALL = ACTIONS;
const SIM = ['simulate', 'compare', 'montecarlo'];
const MISSION_FLIGHTS = ['plan', 'simulate', 'montecarlo'];

const n = (key, pointer, actions, extra = {}) => ({ key, pointer, type: 'number', actions, ...extra });
const c = (key, pointer, actions, extra = {}) => ({ key, pointer, type: 'choice', actions, ...extra });

const SM = ['ctrl=sliding_mode'];
const PID = ['ctrl=pid'];
const U = '/controller/sliding_mode/uncertainty';
// A fraction in [0, 1) typed as a percentage.
const PERCENT_BELOW_100 = Object.freeze({ lo: 0, hi: 100, hiOpen: true, unit: '%' });

export const REQUEST_FIELDS = Object.freeze([
  // The mission: every action.
  c('preset', '/vehicle/preset', ALL, { when: ['vehicleMode=preset'] }),
  n('a', '/vehicle/inertia_kg', ALL, { when: ['vehicleMode=coefficients'] }),
  n('b', '/vehicle/drag_kg_per_m', ALL, { when: ['vehicleMode=coefficients'] }),
  n('n', '/vehicle/net_buoyancy_n', ALL, { when: ['vehicleMode=coefficients'] }),
  n('mass', '/vehicle/mass_kg', ALL, { when: ['vehicleMode=physical'] }),
  n('addedMass', '/vehicle/added_mass_kg', ALL, { when: ['vehicleMode=physical'] }),
  n('dragPhys', '/vehicle/drag_kg_per_m', ALL, { when: ['vehicleMode=physical'] }),
  n('weight', '/vehicle/weight_n', ALL, { when: ['vehicleMode=physical'] }),
  n('buoyancy', '/vehicle/buoyancy_n', ALL, { when: ['vehicleMode=physical'] }),
  n('actMin', '/thrust/actuator_min_n', ALL, { when: ['thrustMode=actuator'] }),
  n('actMax', '/thrust/actuator_max_n', ALL, { when: ['thrustMode=actuator'] }),
  n('margin', '/thrust/margin_n', ALL, { when: ['thrustMode=actuator'] }),
  n('uMin', '/thrust/min_n', ALL, { when: ['thrustMode=designed'] }),
  n('uMax', '/thrust/max_n', ALL, { when: ['thrustMode=designed'] }),
  n('z0', '/start/depth_m', ALL, { unit: 'depth' }),
  n('v0', '/start/velocity_m_s', ALL, { unit: 'speed' }),
  // One leg: its target at the top level; several: the legs (Compare takes one depth change only).
  n('legs.0.depth', '/target_depth_m', ALL, { legs: 'one', input: '/legs/0/target_depth_m', unit: 'depth' }),
  n('legs.*.depth', '/legs/*/target_depth_m', MISSION_FLIGHTS, { legs: 'many', unit: 'depth' }),
  n('legs.*.dwell', '/legs/*/dwell_s', MISSION_FLIGHTS, { legs: 'many', unit: 'time' }),
  // A leg's own speed limit and arrive-by time (since the start of the schedule): schedules only;
  // one leg has the request's speed limit and arrive-by below.
  n('legs.*.vmax', '/legs/*/max_speed_m_s', MISSION_FLIGHTS, { legs: 'many', unit: 'speed' }),
  n('legs.*.by', '/legs/*/arrive_by_s', MISSION_FLIGHTS, { legs: 'many', unit: 'time' }),
  n('maxSpeed', '/max_speed_m_s', MISSION_FLIGHTS, {
    unit: 'speed',
    unsent: { compare: 'Compare flies each reference at its fastest: the speed limit is not applied' },
  }),
  n('arriveBy', '/arrive_by_s', MISSION_FLIGHTS, {
    legs: 'one',
    unit: 'time',
    unsent: { compare: 'Compare flies each reference at its fastest: the arrive-by deadline is not applied' },
  }),
  n('samples', '/samples', ['plan']),
  // The safety envelope: every action; the risk question is the Monte-Carlo's.
  n('envMin', '/envelope/min_depth_m', ALL, { unit: 'depth' }),
  n('envMax', '/envelope/max_depth_m', ALL, { unit: 'depth' }),
  n('envSeabed', '/envelope/seabed_depth_m', ALL, { unit: 'depth' }),
  n('envAltitude', '/envelope/min_altitude_m', ALL, { unit: 'depth' }),
  // (0, 1]: the API's bounds; checked whatever is run, although only a Monte-Carlo sends it.
  n('envRisk', '/envelope/max_breach_probability', ['montecarlo'], { range: { lo: 0, loOpen: true, hi: 1 } }),
  // Energy (issue 15): the power model, sent as typed (the API refuses a hotel load or a battery without
  // thrusters at their fields); the table is typed as thrust:power pairs (energy.js). The battery is the
  // plan's and the schedule's; the energy objective that of one depth change (/plan, the time_optimal
  // reference of a simulation).
  n('hotel', '/power/hotel_w', ALL),
  { key: 'powerTable', pointer: '/power/thrusters/table', type: 'pairs', actions: ALL },
  n('diskArea', '/power/thrusters/disk_area_m2', ALL),
  n('efficiency', '/power/thrusters/efficiency', ALL),
  n('waterDensity', '/power/thrusters/water_density_kg_m3', ALL),
  n('battery', '/battery_wh', ['plan'], { range: { lo: 0, loOpen: true, hi: 1e9, unit: 'Wh' } }),
  // Typed in %, sent as a fraction in [0, 1): refused at the field in %.
  n('batteryReserve', '/battery_reserve_fraction', ['plan'], { scale: 0.01, range: { lo: 0, hi: 100, hiOpen: true, unit: '%' } }),
  c('objective', '/objective', MISSION_FLIGHTS, {
    legs: 'one',
    omit: 'time',
    unsent: { compare: 'Compare flies each reference at its fastest: the energy objective is not applied' },
  }),

  // The closed loop: Simulate, Compare, Monte-Carlo.
  c('simRef', '/reference', ['simulate'], { omit: 'time_optimal' }),
  c('ctrl', '/controller/kind', SIM),
  n('smLambda', '/controller/sliding_mode/lambda_per_s', SIM, { when: SM }),
  c('smSwitching', '/controller/sliding_mode/switching', SIM, { when: SM }),
  n('smPhi', '/controller/sliding_mode/boundary_layer_m_s', SIM, { when: [...SM, 'smSwitching=boundary_layer'] }),
  c('smSurface', '/controller/sliding_mode/surface', SIM, { when: SM }),
  n('smGain', '/controller/sliding_mode/gain_n', SIM, { when: SM }),
  n('unA', `${U}/inertia_kg`, SIM, { when: SM }),
  n('unB', `${U}/drag_kg_per_m`, SIM, { when: SM }),
  n('unN', `${U}/net_buoyancy_n`, SIM, { when: SM }),
  n('unD', `${U}/disturbance_n`, SIM, { when: SM }),
  n('unAmax', `${U}/inertia_max_kg`, SIM, { when: SM }),
  n('unEta', `${U}/eta_m_s2`, SIM, { when: SM }),
  n('pidBw', '/controller/pid/bandwidth_rad_s', SIM, { when: PID }),
  n('pidKp', '/controller/pid/kp_n_per_m', SIM, { when: PID }),
  n('pidKi', '/controller/pid/ki_n_per_m_s', SIM, { when: PID }),
  n('pidKd', '/controller/pid/kd_n_s_per_m', SIM, { when: PID }),
  c('pidAw', '/controller/pid/anti_windup', SIM, { when: PID }),
  n('pidKt', '/controller/pid/tracking_gain_per_s', SIM, { when: [...PID, 'pidAw=back_calculation'] }),
  { key: 'pidHover', pointer: '/controller/pid/hover_feedforward', type: 'bool', actions: SIM, when: PID },
  { key: 'pidTraj', pointer: '/controller/pid/trajectory_feedforward', type: 'bool', actions: SIM, when: PID },
  // The true plant: the inputs are % errors on the nominal vehicle (request.js derives it; Monte-Carlo
  // draws its truths from the spread instead).
  // truth: the API's bounds on the truth it derives (in the request's unit), turned into bounds on
  // what is typed by truthRangeError: a truth the API would refuse in kg is refused at the field in %.
  { key: 'truthA', pointer: '/truth/inertia_kg', type: 'derived', actions: ['simulate', 'compare'],
    truth: { of: 'a', typed: '%', name: 'inertia', lo: 1, hi: 1e5, unit: 'kg' } },
  { key: 'truthB', pointer: '/truth/drag_kg_per_m', type: 'derived', actions: ['simulate', 'compare'],
    truth: { of: 'b', typed: '%', name: 'drag', lo: 0.01, hi: 1e5, unit: 'kg/m' } },
  { key: 'truthN', pointer: '/truth/net_buoyancy_n', type: 'derived', actions: ['simulate', 'compare'],
    truth: { of: 'n', typed: 'N', name: 'net buoyancy', lo: -1e6, hi: 1e6, unit: 'N' } },
  n('simActMin', '/actuator/min_n', SIM),
  n('simActMax', '/actuator/max_n', SIM),
  n('actLag', '/actuator/time_constant_s', SIM),
  n('actRate', '/actuator/rate_limit_n_per_s', SIM),
  n('dConst', '/disturbance/constant_n', SIM),
  n('dLoss', '/disturbance/buoyancy_loss_n', SIM),
  n('dRampStart', '/disturbance/ramp_start_s', SIM),
  n('dRampEnd', '/disturbance/ramp_end_s', SIM),
  n('sineAmp', '/disturbance/sine/amplitude_n', SIM),
  n('sineFreq', '/disturbance/sine/frequency_hz', SIM),
  n('sinePhase', '/disturbance/sine/phase_rad', SIM),
  n('rndRms', '/disturbance/random/rms_n', SIM),
  n('rndFmin', '/disturbance/random/frequency_min_hz', SIM),
  n('rndFmax', '/disturbance/random/frequency_max_hz', SIM),
  n('rndComp', '/disturbance/random/components', SIM),
  n('senRate', '/sensor/rate_hz', SIM),
  n('senNoise', '/sensor/noise_m', SIM),
  n('senBias', '/sensor/bias_m', SIM),
  c('estKind', '/estimator/kind', SIM),
  n('estBw', '/estimator/bandwidth_rad_s', SIM, { when: ['estKind!=true_velocity'] }),
  n('simRate', '/simulation/controller_rate_hz', SIM),
  n('simStep', '/simulation/plant_step_s', SIM),
  n('simHorizon', '/simulation/horizon_s', SIM),
  n('simSettle', '/simulation/settle_time_s', SIM),
  { key: 'simSync', pointer: '/simulation/sync_to_reference', type: 'flag', actions: SIM },
  n('arrTol', '/metrics/arrival_tolerance_m', SIM),
  n('seriesPts', '/series_points', ['simulate', 'compare']),

  // Monte-Carlo.
  n('mcRuns', '/monte_carlo/runs', ['montecarlo']),
  n('mcSeed', '/monte_carlo/seed', ['montecarlo']),
  c('mcSampling', '/monte_carlo/sampling', ['montecarlo']),
  n('mcSpreadA', '/monte_carlo/spread/inertia_fraction', ['montecarlo'], { scale: 0.01, range: PERCENT_BELOW_100 }),
  n('mcSpreadB', '/monte_carlo/spread/drag_fraction', ['montecarlo'], { scale: 0.01, range: PERCENT_BELOW_100 }),
  n('mcSpreadN', '/monte_carlo/spread/net_buoyancy_n', ['montecarlo']),
  { key: 'mcVaryDist', pointer: '/monte_carlo/vary_disturbance', type: 'bool', actions: ['montecarlo'] },
  { key: 'mcVaryNoise', pointer: '/monte_carlo/vary_noise', type: 'bool', actions: ['montecarlo'] },
  c('mcWorst', '/monte_carlo/worst_by', ['montecarlo']),
  n('mcBand', '/monte_carlo/band_points', ['montecarlo']),
].map((row) => Object.freeze(row)));

// Whether a choice condition ("ctrl=pid", "estKind!=true_velocity") holds for the state.
export function holds(s, cond) {
  const [, key, not, value] = /^(\w+)(!?)=(.*)$/.exec(cond);
  return (s[key] === value) !== (not === '!');
}

// Whether a row applies to a request of `action` for the state `s` (its choices and its number of legs).
export function applies(row, s, action) {
  if (!row.actions.includes(action)) return false;
  const many = s.legs.length > 1;
  if (row.legs === 'one' && many) return false;
  if (row.legs === 'many' && !many) return false;
  return (row.when ?? []).every((cond) => holds(s, cond));
}

// Typed text -> { value } | { empty: true } | { message, code }. The page's inputs are text, so that
// what is typed is what is read: a number in JSON's grammar (with an optional sign, a leading or
// trailing point, surrounding spaces), "1e3" is 1000; anything else is refused at the field, never
// reinterpreted. A comma is refused with its own message: "2,5" is neither 2.5 nor 25 without a word.
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
export function parseNumber(text) {
  const t = String(text ?? '').trim();
  if (t === '') return { empty: true };
  if (NUMBER.test(t)) {
    const value = Number(t);
    if (Number.isFinite(value)) return { value };
    return { message: `is too large: ${t} is beyond any number the service takes`, code: 'client_range' };
  }
  if (/^[+-]?\d*,\d*$/.test(t) && /\d/.test(t)) {
    return { message: `uses a comma: write the decimal point, ${t.replace(',', '.')} (not ${t})`, code: 'client_decimal_comma' };
  }
  return { message: 'is not a number', code: 'client_type' };
}

// A number typed in a row with a `range` -> null when inside, else { message, code: 'client_range' }
// in the input's units, worded as the API words its bounds ("must be at least 0 % and less than
// 100 % (got 100 %)").
export function rangeError(row, value) {
  const r = row.range;
  if (!r) return null;
  const u = r.unit ? ` ${r.unit}` : '';
  const hasLo = Number.isFinite(r.lo), hasHi = Number.isFinite(r.hi);
  const inside = (!hasLo || (r.loOpen ? value > r.lo : value >= r.lo)) && (!hasHi || (r.hiOpen ? value < r.hi : value <= r.hi));
  if (inside) return null;
  let text;
  if (hasLo && hasHi && !r.loOpen && !r.hiOpen) text = `between ${r.lo}${u} and ${r.hi}${u}`;
  else {
    const lo = hasLo ? `${r.loOpen ? 'greater than' : 'at least'} ${r.lo}${u}` : '';
    const hi = hasHi ? `${r.hiOpen ? 'less than' : 'at most'} ${r.hi}${u}` : '';
    text = [lo, hi].filter(Boolean).join(' and ');
  }
  return { message: `must be ${text} (got ${value}${u})`, code: 'client_range' };
}

// A true-vehicle error typed in a derived row (`truth`: a % of the nominal coefficient, or N added to
// it) -> null when the truth it makes is inside the API's bounds [lo, hi], else { message, code:
// 'client_range' } in the unit typed: the bounds on the typed value (rounded inwards to 7 digits, so
// that a bound as written is accepted), then the truth and the API's range it leaves ("must be between
// -98.48436 % and 151463.3 % (got -100 %): the true inertia would be 0 kg, outside the API's 1 to 100000
// kg"). Null as well without a usable nominal coefficient: not a number, or outside the vehicle's
// bounds (the same as the truth's), which the API refuses at the vehicle's field.
export function truthRangeError(row, value, nominal) {
  const t = row.truth;
  const nom = nominal?.[t.of];
  // (A nominal outside the same bounds, the vehicle's, is refused at its own field by the API.)
  if (!t || !Number.isFinite(nom) || !Number.isFinite(value) || !(nom >= t.lo && nom <= t.hi)) return null;
  const derive = (x) => (t.typed === '%' ? nom * (1 + x / 100) : nom + x);
  const truth = derive(value);
  if (truth >= t.lo && truth <= t.hi) return null;
  const typedOf = (v) => (t.typed === '%' ? 100 * (v / nom - 1) : v - nom);
  const inward = (x, up) => {
    if (x === 0) return 0;
    const p = 10 ** (6 - Math.floor(Math.log10(Math.abs(x))));
    const r = Number(((up ? Math.ceil(x * p) : Math.floor(x * p)) / p).toPrecision(7));
    return derive(r) >= t.lo && derive(r) <= t.hi ? r : Number(((up ? Math.ceil(x * p) + 1 : Math.floor(x * p) - 1) / p).toPrecision(7));
  };
  const lo = inward(typedOf(t.lo), true), hi = inward(typedOf(t.hi), false);
  const u = ` ${t.typed}`;
  // (more digits where 7 would round the truth back inside the range: 100000.06 kg, not 100000 kg)
  const shown = [7, 12, 17].map((d) => Number(truth.toPrecision(d))).find((x) => x < t.lo || x > t.hi) ?? truth;
  return {
    message: `must be between ${lo}${u} and ${hi}${u} (got ${value}${u}): the true ${t.name} would be ${shown} ${t.unit}, outside the API's ${t.lo} to ${t.hi} ${t.unit}`,
    code: 'client_range',
  };
}

// Whether a row's input is shown for the state: its choices and its number of legs hold (whichever
// action is run).
export function shown(row, s) {
  return row.actions.some((action) => applies(row, s, action));
}

// The text of a row's input in the state: 'legs.3.depth' reads leg 3's depth.
export function stateText(s, key) {
  if (key.startsWith('legs.')) {
    const [, i, field] = key.split('.');
    return s.legs[Number(i)]?.[field] ?? '';
  }
  return s[key] ?? '';
}

// The rows of every leg: 'legs.*.depth' -> 'legs.0.depth', '/legs/0/target_depth_m', ...
export function expandLegs(row, count) {
  if (!row.key.includes('*')) return [row];
  return Array.from({ length: count }, (_, i) => ({
    ...row, key: row.key.replace('*', String(i)), pointer: row.pointer.replace('*', String(i)),
  }));
}
