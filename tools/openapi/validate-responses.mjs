// Validates real responses of `heave serve` against api/openapi.json with a JSON Schema 2020-12
// validator (ajv), so that the document cannot drift from the service:
//   - starts the heave binary on an ephemeral port of 127.0.0.1 (its JSON startup line names the port),
//   - sends every request example of the document, the refusals every POST operation shares (400,
//     413, 415, 422, 405 for GET), and a list of cases for the limits and the other endpoints, plus
//     the transport's own refusals (404, 405) and, on every path, OPTIONS (204 with the documented
//     methods in Allow), HEAD (GET's headers, no body), a method it does not answer (405, Allow) and
//     a request line over 8 KiB (414): documenting a new POST endpoint with an example covers it,
//   - validates each response body against the schema of its operation, status and media type (or
//     the Problem schema for paths and methods the document has no operation for), and each
//     X-Request-Id header against its pattern,
//   - checks each request body against its operation's request schema: a body the server answers 200
//     must be valid, and the cases marked schemaRejects (not_applicable fields, out-of-range values the
//     schema states) must be invalid, so that the schema is neither stricter nor looser than the server,
//   - requires the documented examples to be real outputs: a 200 example named like a request example
//     and every error example with an x-heave-request are compared with the live answer to that request
//     (numbers to 1e-9 relative; the Monte-Carlo's thread count excepted),
//   - replays what a simulation answer says replays it: the Monte-Carlo's worst.replay and a simulate
//     request's settings merged into its mission fields, POSTed to /api/v1/simulate, give the same
//     metrics bit for bit,
//   - fails if a documented (operation, status) pair was never produced (but 500, which no request
//     should cause, and default, the statuses a healthy server is not provoked into) or a produced
//     status is not documented explicitly, validates the document's own examples, then stops the server with SIGTERM
//     (checking readiness turns 503 while it drains) and requires exit status 0.
// tools/openapi/refresh-examples.py rewrites the examples from the binary when the answers change.
// Usage: node validate-responses.mjs [path/to/heave]   (default: ../../build/server/heave)
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import readline from 'node:readline';
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';

const here = dirname(fileURLToPath(import.meta.url));
const heaveBinary = resolve(process.argv[2] ?? process.env.HEAVE_BINARY ?? resolve(here, '../../build/server/heave'));
const doc = JSON.parse(readFileSync(resolve(here, '../../api/openapi.json'), 'utf8'));

const ajv = new Ajv2020({ allErrors: true, strict: true });
addFormats(ajv);
ajv.addKeyword('components'); // the document's root holds the schemas under components/schemas
// An annotation for generated clients: the oneOf beside it does the validating. (Its tag may be absent
// in a request where the tag has a default, which ajv's own discriminator mode would refuse.)
ajv.addKeyword('discriminator');
const DOC_ID = 'heave:openapi';
ajv.addSchema({ $id: DOC_ID, components: { schemas: doc.components.schemas } });
const compiled = new Map();
function validatorFor(schema) {
  // Schemas in the document are {$ref: '#/components/...'} or inline; resolve both against the document.
  const key = JSON.stringify(schema);
  if (!compiled.has(key)) {
    const rebased = JSON.parse(key.replaceAll('"#/components/', `"${DOC_ID}#/components/`));
    compiled.set(key, ajv.compile(rebased));
  }
  return compiled.get(key);
}

let passed = 0;
const failures = [];
function check(ok, what) {
  if (ok) passed++;
  else failures.push(what);
}
function validate(schema, value, what) {
  const v = validatorFor(schema);
  const ok = v(value);
  check(ok, `${what}: ${ok ? '' : ajv.errorsText(v.errors, { separator: '; ' })}`);
}
const conforms = (schema, value) => validatorFor(schema)(value);

// The first difference between two JSON values ('' when none): numbers to 1e-9 relative (an example
// written on another machine may differ in the last bits of libm), everything else exactly; `skip`
// names top-level keys that are not compared.
function difference(expected, actual, path = '', skip = new Set()) {
  if (typeof expected === 'number' && typeof actual === 'number') {
    const close = expected === actual || Math.abs(expected - actual) <= 1e-9 * Math.max(Math.abs(expected), Math.abs(actual)) + 1e-12;
    return close ? '' : `${path || '/'}: ${expected} != ${actual}`;
  }
  if (Array.isArray(expected) || Array.isArray(actual)) {
    if (!Array.isArray(expected) || !Array.isArray(actual) || expected.length !== actual.length) return `${path || '/'}: array lengths differ`;
    for (let i = 0; i < expected.length; i++) {
      const d = difference(expected[i], actual[i], `${path}/${i}`);
      if (d) return d;
    }
    return '';
  }
  if (expected && actual && typeof expected === 'object' && typeof actual === 'object') {
    const keys = [...new Set([...Object.keys(expected), ...Object.keys(actual)])].filter((k) => !skip.has(k));
    for (const k of keys) {
      if (!(k in expected) || !(k in actual)) return `${path}/${k}: only in the ${k in expected ? 'example' : 'answer'}`;
      const d = difference(expected[k], actual[k], `${path}/${k}`);
      if (d) return d;
    }
    return '';
  }
  return expected === actual ? '' : `${path || '/'}: ${JSON.stringify(expected)} != ${JSON.stringify(actual)}`;
}

const resolveRef = (obj) => (obj && obj.$ref ? obj.$ref.replace('#/', '').split('/').reduce((o, k) => o[k], doc) : obj);
const mediaType = (contentType) => (contentType ?? '').split(';')[0].trim().toLowerCase();

// --- the server -------------------------------------------------------------------------------
function startServer() {
  const child = spawn(heaveBinary, ['serve', '--host', '127.0.0.1', '--port', '0', '--threads', '8',
    '--log-format', 'json', '--log-level', 'info', '--drain-delay', '1'], { stdio: ['ignore', 'ignore', 'pipe'] });
  const exited = new Promise((resolveExit) => child.on('exit', (code, signal) => resolveExit({ code, signal })));
  const port = new Promise((resolvePort, reject) => {
    const timer = setTimeout(() => reject(new Error('heave serve printed no startup line within 10 s')), 10000);
    readline.createInterface({ input: child.stderr }).on('line', (line) => {
      try {
        const entry = JSON.parse(line);
        if (entry.event === 'listening') {
          clearTimeout(timer);
          resolvePort(entry.port);
        }
      } catch {
        // not a JSON line: ignore
      }
    });
    child.on('error', reject);
    exited.then(() => reject(new Error('heave serve exited before listening')));
  });
  return { child, port, exited };
}

// --- the cases --------------------------------------------------------------------------------
const plan = { vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 }, target_depth_m: 10 };
const schedule = (legs) => ({
  vehicle: { inertia_kg: 150, drag_kg_per_m: 120, net_buoyancy_n: 10 }, thrust: { min_n: -70, max_n: 110 },
  legs: Array.from({ length: legs }, (_, i) => ({ target_depth_m: 2 + (i % 5), dwell_s: 1 })), samples: 10,
});
// A small simulation mission: 2 m at +-20 N on the REMUS-like vehicle, no series.
const dive = { vehicle: { preset: 'remus-like' }, thrust: { min_n: -20, max_n: 20 }, target_depth_m: 2, series_points: 0 };
const json = (value) => ({ body: JSON.stringify(value), type: 'application/json' });
const limits = doc.info['x-heave-limits'];
const cases = [];
// Every POST operation: its request examples (200), its error examples (with the request that produced
// them) and the refusals every POST route shares, so that a new endpoint is covered by documenting it.
for (const [path, item] of Object.entries(doc.paths)) {
  if (!item.post) continue;
  const body = item.post.requestBody?.content?.['application/json'];
  const answers = item.post.responses['200']?.content?.['application/json']?.examples ?? {};
  for (const [name, ex] of Object.entries(body?.examples ?? {})) {
    cases.push({ name: `example ${name}`, method: 'POST', path, ...json(ex.value), status: 200, expected: answers[name]?.value });
  }
  for (const [status, r] of Object.entries(item.post.responses)) {
    for (const media of Object.values(resolveRef(r).content ?? {})) {
      for (const [name, ex] of Object.entries(media.examples ?? {})) {
        if (ex['x-heave-request'] === undefined) continue;
        cases.push({ name: `${status} example ${name}`, method: 'POST', path, ...json(ex['x-heave-request']), status: Number(status), expected: ex.value });
      }
    }
  }
  cases.push(
    { name: 'malformed JSON', method: 'POST', path, body: '{"vehicle":', type: 'application/json', status: 400 },
    { name: 'nested too deep', method: 'POST', path, body: `{"a":${'['.repeat(40)}${']'.repeat(40)}}`, type: 'application/json', status: 400 },
    { name: 'unknown field', method: 'POST', path, ...json({ no_such_field: 1 }), status: 422, schemaRejects: true },
    { name: 'body over the limit', method: 'POST', path, body: ' '.repeat(limits.max_body_bytes + 1), type: 'application/json', status: 413 },
    // A mission import takes a file as text too (the operation documents text/plain).
    ...(item.post.requestBody?.content?.['text/plain'] ? [] : [
      { name: 'as text/plain', method: 'POST', path, body: '{}', type: 'text/plain', status: 415 },
      { name: 'without Content-Type', method: 'POST', path, body: '{}', type: null, status: 415 },
    ]),
    { name: 'compressed', method: 'POST', path, body: '{}', type: 'application/json', headers: { 'Content-Encoding': 'gzip' }, status: 415 },
    { name: 'GET on a POST route', method: 'GET', path, status: 405 },
  );
}
// Mission files: the documented WPL example imported (as text, as a picked file, forced), a real MOOS
// file refused when forced as a .plan, and exports of each format with their query.
const wpl = doc.paths['/api/v1/import'].post.requestBody.content['text/plain'].example;
const mission = { vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 }, legs: [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 2 }] };
cases.push(
  { name: 'import a WPL list', method: 'POST', path: '/api/v1/import', body: wpl, type: 'text/plain', status: 200,
    expected: doc.paths['/api/v1/import'].post.responses['200'].content['application/json'].example },
  { name: 'import a picked file', method: 'POST', path: '/api/v1/import', body: wpl, type: 'application/octet-stream', status: 200 },
  { name: 'import without Content-Type', method: 'POST', path: '/api/v1/import', body: wpl, type: null, status: 200 },
  { name: 'import forced as moos', method: 'POST', path: '/api/v1/import', query: '?format=moos', body: wpl, type: 'text/plain', status: 422, error: { field: '', code: 'no_depth_change' } },
  { name: 'import a binary file', method: 'POST', path: '/api/v1/import', body: '\u0000\u0001ELF', type: 'application/octet-stream', status: 422, error: { field: '', code: 'not_text' } },
  { name: 'import a bad line', method: 'POST', path: '/api/v1/import', body: 'QGC WPL 110\n0\t1\n', type: 'text/plain', status: 422, error: { field: 'line 2', code: 'syntax' } },
  { name: 'import a binary content type', method: 'POST', path: '/api/v1/import', body: wpl, type: 'image/png', status: 415 },
  { name: 'export qgc-wpl', method: 'POST', path: '/api/v1/export', query: '?format=qgc-wpl', ...json(mission), status: 200,
    expected: doc.paths['/api/v1/export'].post.responses['200'].content['text/plain'].example },
  { name: 'export qgc-plan', method: 'POST', path: '/api/v1/export', query: '?format=qgc-plan', ...json(mission), status: 200,
    expected: doc.paths['/api/v1/export'].post.responses['200'].content['application/json'].example },
  { name: 'export csv', method: 'POST', path: '/api/v1/export', query: '?format=csv&rate_hz=0.2', ...json(mission), status: 200,
    expected: doc.paths['/api/v1/export'].post.responses['200'].content['text/csv'].example },
  { name: 'export moos', method: 'POST', path: '/api/v1/export', query: '?format=moos&moos_part=bhv', ...json(mission), status: 200 },
  { name: 'export without format', method: 'POST', path: '/api/v1/export', ...json(mission), status: 422, error: { field: 'format', code: 'required' } },
  { name: 'export with an unknown parameter', method: 'POST', path: '/api/v1/export', query: '?format=csv&rate_hz=1000&x=1', ...json(mission), status: 422, error: { field: 'x', code: 'unknown_field' } },
);
// A simulation refusal: 422 with this field and code among the errors.
const refused = (name, path, request, field, code, schemaRejects) =>
  ({ name, method: 'POST', path, ...json(request), status: 422, error: { field, code }, schemaRejects });
const SIM = '/api/v1/simulate', CMP = '/api/v1/compare', MC = '/api/v1/montecarlo';
cases.push(
  { name: 'plan at the sample limit', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, samples: limits.max_samples }), status: 200 },
  { name: 'plan without samples', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, samples: 0, max_speed_m_s: 0.3 }), status: 200 },
  { name: 'plan with charset', method: 'POST', path: '/api/v1/plan', body: JSON.stringify(plan), type: 'application/json; charset=utf-8', status: 200 },
  { name: 'plan invalid values', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, thrust: { min_n: 8, max_n: 30 } }), status: 422 },
  { name: 'plan many invalid fields', method: 'POST', path: '/api/v1/plan', ...json({ vehicle: { inertia_kg: -1 }, thrust: 3, samples: 1, extra: true }), status: 422, schemaRejects: true },
  { name: 'plan over the sample limit', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, samples: limits.max_samples + 1 }), status: 422, schemaRejects: true },
  { name: 'schedule at the leg limit', method: 'POST', path: '/api/v1/schedule', ...json(schedule(limits.max_legs)), status: 200 },
  { name: 'schedule over the leg limit', method: 'POST', path: '/api/v1/schedule', ...json(schedule(limits.max_legs + 1)), status: 422, schemaRejects: true },
  { name: 'schedule not an object', method: 'POST', path: '/api/v1/schedule', body: '[1,2]', type: 'application/json', status: 422, schemaRejects: true },
  { name: 'schedule with every leg a speed limit and a deadline', method: 'POST', path: '/api/v1/schedule', status: 200,
    ...json({ ...schedule(20), legs: schedule(20).legs.map((l, i) => ({ ...l, max_speed_m_s: 0.2 + 0.01 * i, arrive_by_s: 40 * (i + 1) })) }),
    check: (b) => b.schedule.legs.every((l, i) => l.arrive_by_s === 40 * (i + 1) && l.arrival_s <= l.arrive_by_s) },

  // simulate: the other branches of the schemas, the series limit, refusals.
  { name: 'simulate at the series limit', method: 'POST', path: SIM, status: 200,
    ...json({ ...dive, simulation: { controller_rate_hz: 1000, horizon_s: 20 }, series_points: limits.max_series_points }),
    check: (b) => b.series?.count === limits.max_series_points },
  { name: 'simulate a quintic, integral surface, sign switching, fixed gain', method: 'POST', path: SIM, status: 200,
    ...json({ ...dive, reference: 'quintic', controller: { sliding_mode: { surface: 'integral', switching: 'sign', gain_n: 5 } } }) },
  { name: 'simulate a filtered step, difference filter, explicit PID gains', method: 'POST', path: SIM, status: 200,
    ...json({ ...dive, reference: 'filtered_step', estimator: { kind: 'difference_filter', bandwidth_rad_s: 20 },
      controller: { kind: 'pid', pid: { kp_n_per_m: 200, ki_n_per_m_s: 20, kd_n_s_per_m: 150, anti_windup: 'none', hover_feedforward: false } } }) },
  { name: 'simulate a speed-limited plan arriving by a deadline from a moving start', method: 'POST', path: SIM, status: 200,
    ...json({ ...dive, target_depth_m: 5, start: { velocity_m_s: 0.1 }, arrive_by_s: 40, initial: { velocity_m_s: 0 }, series_points: 2 }) },
  { name: 'simulate a speed-limited schedule with a fixed horizon', method: 'POST', path: SIM, status: 200,
    ...json({ ...dive, target_depth_m: undefined, legs: [{ target_depth_m: 3, dwell_s: 1 }, { target_depth_m: 0 }], max_speed_m_s: 0.2,
      simulation: { horizon_s: 60, plant_step_s: 0.005 } }) },
  refused('simulate a series of one point', SIM, { ...dive, series_points: 1 }, '/series_points', 'range', true),
  refused('simulate over the series limit', SIM, { ...dive, series_points: limits.max_series_points + 1 }, '/series_points', 'range', true),
  refused('simulate over the plant-step bound', SIM, { ...dive, simulation: { horizon_s: 30000 } }, '/simulation/horizon_s', 'too_many_plant_steps', false),
  refused('simulate over the plant-step bound, automatic horizon', SIM, { ...dive, simulation: { plant_step_s: 1e-5, controller_rate_hz: 1e5, settle_time_s: 300 } },
    '/simulation/plant_step_s', 'too_many_plant_steps', false),
  { name: 'simulate a schedule with per-leg speed limits and deadlines', method: 'POST', path: SIM, status: 200,
    ...json({ ...dive, target_depth_m: undefined, legs: [{ target_depth_m: 3, dwell_s: 1, max_speed_m_s: 0.15 }, { target_depth_m: 0, arrive_by_s: 60 }] }),
    check: (b) => Math.abs(b.reference.schedule.legs[1].arrival_s - 60) < 1e-6 },
  refused('schedule a deadline before the leg can arrive', '/api/v1/schedule', { ...schedule(2), legs: [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 1, arrive_by_s: 12 }] },
    '/legs/1/arrive_by_s', 'deadline_too_short', false),
  refused('schedule a leg speed limit of zero', '/api/v1/schedule', { ...schedule(2), legs: [{ target_depth_m: 5, max_speed_m_s: 0 }] },
    '/legs/0/max_speed_m_s', 'range', true),
  refused('simulate target_depth_m and legs', SIM, { ...dive, legs: [{ target_depth_m: 3 }] }, '/target_depth_m', 'not_applicable', true),
  refused('simulate neither target_depth_m nor legs', SIM, { ...dive, target_depth_m: undefined }, '/target_depth_m', 'required', true),
  refused('simulate arrive_by_s with legs', SIM, { ...dive, target_depth_m: undefined, legs: [{ target_depth_m: 3 }], arrive_by_s: 60 }, '/arrive_by_s', 'not_applicable', true),
  refused('simulate a quintic with a speed limit', SIM, { ...dive, reference: 'quintic', max_speed_m_s: 0.3 }, '/max_speed_m_s', 'not_applicable', true),
  refused('simulate a step from a moving start', SIM, { ...dive, reference: 'step', start: { velocity_m_s: 0.1 } }, '/start/velocity_m_s', 'range', true),
  refused('simulate the PID settings for sliding mode', SIM, { ...dive, controller: { pid: {} } }, '/controller/pid', 'not_applicable', true),
  refused('simulate sliding-mode settings for feedforward', SIM, { ...dive, controller: { kind: 'feedforward', sliding_mode: {} } }, '/controller/sliding_mode', 'not_applicable', true),
  refused('simulate a boundary layer with sign switching', SIM, { ...dive, controller: { sliding_mode: { switching: 'sign', boundary_layer_m_s: 0.01 } } },
    '/controller/sliding_mode/boundary_layer_m_s', 'not_applicable', true),
  refused('simulate a PID bandwidth and gains', SIM, { ...dive, controller: { kind: 'pid', pid: { bandwidth_rad_s: 1, kp_n_per_m: 5 } } },
    '/controller/pid/bandwidth_rad_s', 'not_applicable', true),
  refused('simulate a tracking gain without back-calculation', SIM, { ...dive, controller: { kind: 'pid', pid: { tracking_gain_per_s: 2 } } },
    '/controller/pid/tracking_gain_per_s', 'not_applicable', true),
  refused('simulate a bandwidth for the true velocity', SIM, { ...dive, estimator: { kind: 'true_velocity', bandwidth_rad_s: 5 } },
    '/estimator/bandwidth_rad_s', 'not_applicable', true),
  refused('simulate a horizon and a settle time', SIM, { ...dive, simulation: { horizon_s: 10, settle_time_s: 2 } }, '/simulation/settle_time_s', 'not_applicable', true),
  refused('simulate a seed of 2^53', SIM, { ...dive, sensor: { seed: 2 ** 53 } }, '/sensor/seed', 'range', true),
  refused('simulate a sine too fast for the plant step', SIM, { ...dive, disturbance: { sine: { amplitude_n: 1, frequency_hz: 150 } } },
    '/disturbance/sine/frequency_hz', 'disturbance_too_fast', false),
  refused('simulate a monte_carlo object', SIM, { ...dive, monte_carlo: {} }, '/monte_carlo', 'unknown_field', true),

  // compare
  { name: 'compare without a depth change', method: 'POST', path: CMP, ...json({ ...dive, target_depth_m: 0 }), status: 200,
    check: (b) => b.durations.quintic_longer_percent === undefined },
  { name: 'compare with feedforward, a lagged actuator and a series', method: 'POST', path: CMP, status: 200,
    ...json({ ...dive, actuator: { time_constant_s: 0.1 }, controller: { kind: 'feedforward' }, series_points: 4 }) },
  refused('compare over the plant-step bound', CMP, { ...dive, simulation: { horizon_s: 30000 } }, '/simulation/horizon_s', 'too_many_plant_steps', false),
  refused('compare a reference', CMP, { ...dive, reference: 'quintic' }, '/reference', 'not_applicable', true),
  refused('compare a speed limit', CMP, { ...dive, max_speed_m_s: 0.3 }, '/max_speed_m_s', 'not_applicable', true),
  refused('compare an arrive-by time', CMP, { ...dive, arrive_by_s: 60 }, '/arrive_by_s', 'not_applicable', true),
  refused('compare a moving start', CMP, { ...dive, start: { velocity_m_s: 0.2 } }, '/start/velocity_m_s', 'range', true),
  refused('compare without a target depth', CMP, { ...dive, target_depth_m: undefined }, '/target_depth_m', 'required', true),
  refused('compare a series over the limit', CMP, { ...dive, series_points: limits.max_series_points + 1 }, '/series_points', 'range', true),

  // montecarlo: at and over its limits, the other branches.
  { name: 'montecarlo at the run and band-sample limits', method: 'POST', path: MC, status: 200,
    ...json({ ...dive, target_depth_m: 0.01, simulation: { horizon_s: 2, plant_step_s: 0.01 },
      monte_carlo: { runs: limits.max_monte_carlo_runs, band_points: limits.max_band_samples / limits.max_monte_carlo_runs } }),
    check: (b) => b.runs === limits.max_monte_carlo_runs && b.bands.count === limits.max_band_samples / limits.max_monte_carlo_runs },
  { name: 'montecarlo at the band-point limit', method: 'POST', path: MC, status: 200,
    ...json({ ...dive, simulation: { controller_rate_hz: 1000 }, monte_carlo: { runs: 2, band_points: limits.max_band_points } }),
    check: (b) => b.bands.count === limits.max_band_points },
  { name: 'montecarlo of a schedule with feedforward, fixed seeds', method: 'POST', path: MC, status: 200,
    ...json({ ...dive, target_depth_m: undefined, legs: [{ target_depth_m: 1, dwell_s: 1 }, { target_depth_m: 2 }], controller: { kind: 'feedforward' },
      disturbance: { sine: { amplitude_n: 1, frequency_hz: 0.2, phase_rad: 0.5 } }, sensor: { noise_m: 0.001 },
      monte_carlo: { runs: 3, seed: 2 ** 53 - 1, vary_disturbance: false, vary_noise: false, worst_by: 'arrival_time_s', band_points: 2 } }) },
  { name: 'montecarlo of a step for the PID', method: 'POST', path: MC, status: 200,
    ...json({ ...dive, reference: 'step', controller: { kind: 'pid' }, monte_carlo: { runs: 3, sampling: 'corners', band_points: 0 } }) },
  refused('montecarlo over the run limit', MC, { ...dive, monte_carlo: { runs: limits.max_monte_carlo_runs + 1 } }, '/monte_carlo/runs', 'range', true),
  refused('montecarlo over the plant-step bound', MC, { ...dive, simulation: { horizon_s: 60 }, monte_carlo: { runs: 10000, band_points: 0 } }, '/monte_carlo/runs', 'monte_carlo_too_expensive', false),
  refused('montecarlo over the band-sample bound', MC, { ...dive, monte_carlo: { runs: 1001, band_points: 2000 } }, '/monte_carlo/band_points', 'too_expensive', false),
  refused('montecarlo over the band-point limit', MC, { ...dive, monte_carlo: { runs: 2, band_points: limits.max_band_points + 1 } }, '/monte_carlo/band_points', 'range', true),
  refused('montecarlo one band point', MC, { ...dive, monte_carlo: { band_points: 1 } }, '/monte_carlo/band_points', 'range', true),
  refused('montecarlo a truth', MC, { ...dive, truth: { inertia_kg: 80 } }, '/truth', 'not_applicable', true),
  refused('montecarlo a spread of 1', MC, { ...dive, monte_carlo: { spread: { drag_fraction: 1 } } }, '/monte_carlo/spread/drag_fraction', 'range', true),
  refused('montecarlo an unknown worst_by', MC, { ...dive, monte_carlo: { worst_by: 'max_error' } }, '/monte_carlo/worst_by', 'choice', true),
  // The envelope (issue 15): inside, refused, invalid, and the reports of a simulation and a Monte-Carlo.
  { name: 'plan inside an envelope', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, envelope: { min_depth_m: -1, max_depth_m: 100, seabed_depth_m: 80, min_altitude_m: 5 } }), status: 200 },
  { name: 'schedule inside an envelope', method: 'POST', path: '/api/v1/schedule', ...json({ ...plan, target_depth_m: undefined, legs: [{ target_depth_m: 2 }, { target_depth_m: 1, dwell_s: 2 }], envelope: { min_depth_m: -0.5 } }), status: 200 },
  refused('plan beyond the depth rating', '/api/v1/plan', { ...plan, envelope: { max_depth_m: 1 } }, '/target_depth_m', 'envelope_violated', false),
  refused('schedule leg beyond the seabed', '/api/v1/schedule', { ...plan, target_depth_m: undefined, legs: [{ target_depth_m: 1 }, { target_depth_m: 9 }], envelope: { seabed_depth_m: 10, min_altitude_m: 2 } }, '/legs/1/target_depth_m', 'envelope_violated', false),
  refused('plan an inverted envelope', '/api/v1/plan', { ...plan, envelope: { min_depth_m: 5, max_depth_m: 4 } }, '/envelope/max_depth_m', 'envelope_invalid', false),
  refused('plan an empty envelope', '/api/v1/plan', { ...plan, envelope: {} }, '/envelope', 'required', true),
  refused('plan a breach probability', '/api/v1/plan', { ...plan, envelope: { max_depth_m: 10, max_breach_probability: 0.1 } }, '/envelope/max_breach_probability', 'not_applicable', true),
  { name: 'simulate against an envelope', method: 'POST', path: SIM, ...json({ ...dive, envelope: { max_depth_m: 2.0001 } }), status: 200 },
  { name: 'compare against an envelope', method: 'POST', path: CMP, ...json({ ...dive, envelope: { min_depth_m: -1 } }), status: 200 },
  { name: 'montecarlo against an envelope', method: 'POST', path: MC, status: 200,
    ...json({ ...dive, monte_carlo: { runs: 20, band_points: 10 }, envelope: { max_depth_m: 2.0001, max_breach_probability: 0.001 } }) },

  // Energy (issue 15): power models, the battery report, the energy objective, and their refusals.
  ...(() => {
    const table = { hotel_w: 30, thrusters: { table: [[-40, 420], [-20, 160], [0, 0], [20, 110], [40, 300]] } };
    const disk = { thrusters: { disk_area_m2: 0.01, efficiency: 0.5, water_density_kg_m3: 1000 } };
    const legs = [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 1 }];
    const sched = { ...plan, target_depth_m: undefined, legs };
    const sim = { ...dive, thrust: { min_n: -40, max_n: 40 } };
    return [
      { name: 'plan with a power table', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, thrust: { min_n: -40, max_n: 40 }, power: table }), status: 200 },
      { name: 'plan least energy by a deadline', method: 'POST', path: '/api/v1/plan', status: 200,
        ...json({ ...plan, power: disk, objective: 'energy', arrive_by_s: 60, battery_wh: 1, battery_reserve_fraction: 0.5 }) },
      { name: 'plan least energy under a speed limit', method: 'POST', path: '/api/v1/plan', status: 200, ...json({ ...plan, power: disk, objective: 'energy', max_speed_m_s: 0.2 }) },
      { name: 'schedule with a battery', method: 'POST', path: '/api/v1/schedule', ...json({ ...sched, power: disk, battery_wh: 0.01 }), status: 200 },
      { name: 'simulate with a power table', method: 'POST', path: SIM, ...json({ ...sim, power: table }), status: 200 },
      { name: 'simulate the least-energy reference', method: 'POST', path: SIM, ...json({ ...dive, power: disk, objective: 'energy' }), status: 200 },
      { name: 'compare with a power model', method: 'POST', path: CMP, ...json({ ...dive, power: disk }), status: 200 },
      { name: 'montecarlo with a power model', method: 'POST', path: MC, status: 200, ...json({ ...sim, power: table, monte_carlo: { runs: 10, band_points: 0 } }) },
      refused('plan a table too narrow', '/api/v1/plan', { ...plan, power: { thrusters: { table: [[-20, 1], [30, 2]] } } }, '/power/thrusters/table', 'power_table_too_narrow', false),
      refused('plan a table not increasing', '/api/v1/plan', { ...plan, power: { thrusters: { table: [[-30, 1], [-40, 2], [30, 3]] } } }, '/power/thrusters/table/1/0', 'power_model_invalid', false),
      refused('plan a negative table power', '/api/v1/plan', { ...plan, power: { thrusters: { table: [[-30, 1], [30, -2]] } } }, '/power/thrusters/table/1/1', 'range', true),
      refused('plan a one-point table', '/api/v1/plan', { ...plan, power: { thrusters: { table: [[-30, 1]] } } }, '/power/thrusters/table', 'size', true),
      refused('plan a negative hotel load', '/api/v1/plan', { ...plan, power: { ...disk, hotel_w: -1 } }, '/power/hotel_w', 'range', true),
      refused('plan an efficiency above 1', '/api/v1/plan', { ...plan, power: { thrusters: { disk_area_m2: 0.01, efficiency: 1.5 } } }, '/power/thrusters/efficiency', 'range', true),
      refused('plan a table and a disk', '/api/v1/plan', { ...plan, power: { thrusters: { table: [[-30, 1], [30, 2]], disk_area_m2: 0.01 } } }, '/power/thrusters/disk_area_m2', 'not_applicable', true),
      refused('plan energy without a power model', '/api/v1/plan', { ...plan, objective: 'energy' }, '/objective', 'required', false),
      refused('plan a battery without a power model', '/api/v1/plan', { ...plan, battery_wh: 10 }, '/battery_wh', 'required', false),
      refused('plan a reserve without a battery', '/api/v1/plan', { ...plan, power: disk, battery_reserve_fraction: 0.1 }, '/battery_reserve_fraction', 'not_applicable', false),
      refused('plan a reserve of 1', '/api/v1/plan', { ...plan, power: disk, battery_wh: 10, battery_reserve_fraction: 1 }, '/battery_reserve_fraction', 'range', true),
      refused('plan an unknown objective', '/api/v1/plan', { ...plan, power: disk, objective: 'fuel' }, '/objective', 'choice', true),
      refused('schedule the energy objective', '/api/v1/schedule', { ...sched, power: disk, objective: 'energy' }, '/objective', 'not_applicable', true),
      refused('simulate a battery', SIM, { ...dive, power: disk, battery_wh: 10 }, '/battery_wh', 'not_applicable', true),
      refused('simulate energy with a baseline', SIM, { ...dive, power: disk, objective: 'energy', reference: 'quintic' }, '/objective', 'not_applicable', true),
      refused('simulate an actuator beyond the table', SIM, { ...sim, power: table, actuator: { min_n: -50, max_n: 40 } }, '/power/thrusters/table', 'power_table_too_narrow', false),
      refused('compare the energy objective', CMP, { ...dive, power: disk, objective: 'energy' }, '/objective', 'not_applicable', true),
    ];
  })(),

  { name: 'vehicles', method: 'GET', path: '/api/v1/vehicles', status: 200 },
  { name: 'openapi', method: 'GET', path: '/api/v1/openapi.json', status: 200 },
  { name: 'healthz', method: 'GET', path: '/healthz', status: 200 },
  { name: 'readyz', method: 'GET', path: '/readyz', status: 200 },
  { name: 'metrics', method: 'GET', path: '/metrics', status: 200 },
  { name: 'unknown path', method: 'GET', path: '/api/v1/nothing', status: 404 },
  { name: 'unknown POST path', method: 'POST', path: '/api/v2/plan', ...json(plan), status: 404 },
  { name: 'DELETE on a POST route', method: 'DELETE', path: '/api/v1/schedule', status: 405 },
  { name: 'POST on a GET route', method: 'POST', path: '/api/v1/vehicles', ...json({}), status: 405 },
  { name: 'client request id', method: 'GET', path: '/healthz', headers: { 'X-Request-Id': 'planner-7:run.3' }, status: 200, requestId: 'planner-7:run.3' },
);
// Every path: OPTIONS (204, Allow: the documented methods), HEAD on the GET paths (the headers of GET,
// no body), a method it does not answer (405, Allow), and a request line over 8 KiB (414), on every
// documented method.
const allowOf = (item) => Object.keys(item).map((m) => m.toUpperCase()).join(', ');
for (const [path, item] of Object.entries(doc.paths)) {
  cases.push({ name: 'OPTIONS', method: 'OPTIONS', path, status: 204, allow: allowOf(item) });
  if (item.get) cases.push({ name: 'HEAD', method: 'HEAD', path, status: 200 });
  cases.push({ name: 'PATCH (not answered)', method: 'PATCH', path, ...json({}), status: 405, allow: allowOf(item) });
  for (const method of Object.keys(item)) {
    const body = method === 'post' ? json(plan) : {};
    cases.push({ name: 'URI over 8 KiB', method: method.toUpperCase(), path, query: `?q=${'a'.repeat(9000)}`, ...body, status: 414 });
  }
}

// What a simulation answer says reproduces it: POSTed to /api/v1/simulate, the same metrics.
const MISSION_FIELDS = ['vehicle', 'thrust', 'start', 'target_depth_m', 'legs', 'max_speed_m_s', 'arrive_by_s', 'reference', 'power', 'objective'];
async function replays(base, request, metrics, sliding, what) {
  validate({ $ref: '#/components/schemas/SimulateRequest' }, request, `${what}: a valid simulate request`);
  const res = await fetch(`${base}${SIM}`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(request) });
  const text = await res.text();
  check(res.status === 200, `${what}: /simulate answered ${res.status}: ${text.slice(0, 300)}`);
  if (res.status !== 200) return;
  const again = JSON.parse(text);
  // Bit for bit: no tolerance.
  check(JSON.stringify(again.metrics) === JSON.stringify(metrics), `${what}: other metrics ${difference(metrics, again.metrics)}`);
  // The report without its advice: the advice names the fields of the request as written (a replay
  // spells out defaults the original left out), and a Monte-Carlo worst run's report has none.
  const report = ({ advice, ...rest } = {}) => rest;
  if (sliding) check(JSON.stringify(report(again.sliding_mode)) === JSON.stringify(report(sliding)), `${what}: another sliding-mode report`);
}

const produced = new Set(); // "post /api/v1/plan 200"
async function run(base, c) {
  const headers = { ...(c.headers ?? {}) };
  if (c.type) headers['Content-Type'] = c.type;
  const init = { method: c.method, headers };
  if (c.body !== undefined) init.body = c.type === null ? Buffer.from(c.body) : c.body;
  const res = await fetch(base + c.path + (c.query ?? ''), init);
  const text = await res.text();
  const what = `${c.name} (${c.method} ${c.path} -> ${res.status})`;
  check(res.status === c.status, `${what}: expected status ${c.status}${res.status === 422 ? `: ${text.slice(0, 300)}` : ''}`);

  const id = res.headers.get('x-request-id');
  validate(doc.components.headers['X-Request-Id'].schema, id ?? '', `${what}: X-Request-Id header`);
  if (c.requestId) check(id === c.requestId, `${what}: X-Request-Id not echoed`);
  if (c.allow) check(res.headers.get('allow') === c.allow, `${what}: Allow ${res.headers.get('allow')}, the document says ${c.allow}`);

  const method = c.method.toLowerCase();
  const operation = doc.paths[c.path]?.[method];
  const type = mediaType(res.headers.get('content-type'));
  let schema;
  if (operation) {
    const response = resolveRef(operation.responses[String(res.status)]);
    if (!response) {
      check(false, `${what}: status ${res.status} is not documented for ${method} ${c.path}`);
      return;
    }
    produced.add(`${method} ${c.path} ${res.status}`);
    if (!response.content || c.method === 'HEAD') { // HEAD: the headers of GET, never a body
      check(text === '', `${what}: a body although the document gives this answer none`);
      return;
    }
    schema = response.content?.[type]?.schema;
    check(schema !== undefined, `${what}: media type ${type} is not documented`);
    // The request schema against the server: what it answers is valid, what the case says the schema
    // states is invalid.
    const requestSchema = operation.requestBody?.content?.['application/json']?.schema;
    if (requestSchema && c.type === 'application/json') {
      let request;
      try {
        request = JSON.parse(c.body);
      } catch {
        request = undefined; // malformed on purpose
      }
      if (request !== undefined && res.status === 200) validate(requestSchema, request, `${what}: request body`);
      if (request !== undefined && c.schemaRejects) check(!conforms(requestSchema, request), `${what}: the request schema accepts the refused body`);
      if (request !== undefined && c.schemaRejects === false) check(conforms(requestSchema, request), `${what}: the request schema refuses the body (only the server can tell)`);
    }
  } else {
    // No operation: a transport refusal, always a problem document.
    check(type === 'application/problem+json', `${what}: content type ${type}, expected application/problem+json`);
    schema = { $ref: '#/components/schemas/Problem' };
  }
  if (!schema) return;
  let body;
  try {
    body = type.endsWith("json") ? JSON.parse(text) : text;
  } catch {
    check(false, `${what}: the body is not JSON: ${text.slice(0, 100)}`);
    return;
  }
  validate(schema, body, `${what}: response body`);
  if (type === 'application/problem+json') check(body.status === res.status, `${what}: problem status ${body.status}`);
  if (c.error) {
    check(body.errors?.some((e) => e.field === c.error.field && e.code === c.error.code),
      `${what}: no error ${c.error.code} at ${c.error.field} in ${JSON.stringify(body.errors)}`);
  }
  if (c.check) check(c.check(body), `${what}: ${c.check.toString()}`);
  if (c.expected !== undefined) {
    const d = difference(c.expected, body, '', new Set(['threads']));
    check(d === '', `${what}: the documented example is not the answer (${d}); run tools/openapi/refresh-examples.py`);
  }
  if (res.status === 200 && c.path === MC) {
    await replays(base, body.worst.replay, body.worst.metrics, body.worst.sliding_mode, `${what}: worst.replay`);
  }
  if (res.status === 200 && c.path === SIM) {
    const request = JSON.parse(c.body);
    const mission = Object.fromEntries(MISSION_FIELDS.filter((k) => k in request).map((k) => [k, request[k]]));
    await replays(base, { ...mission, ...body.settings }, body.metrics, body.sliding_mode, `${what}: mission + settings`);
  }
}

function validateExamples() {
  const visit = (content, where) => {
    for (const [type, media] of Object.entries(content ?? {})) {
      if (media.example !== undefined) validate(media.schema, media.example, `example at ${where} ${type}`);
      for (const [name, ex] of Object.entries(media.examples ?? {})) validate(media.schema, ex.value, `example ${name} at ${where}`);
    }
  };
  for (const [path, item] of Object.entries(doc.paths)) {
    for (const [method, op] of Object.entries(item)) {
      visit(op.requestBody?.content, `${method} ${path} request`);
      for (const [status, r] of Object.entries(op.responses)) visit(resolveRef(r).content, `${method} ${path} ${status}`);
    }
  }
  for (const [name, schema] of Object.entries(doc.components.schemas)) {
    const walk = (s, where) => {
      if (!s || typeof s !== 'object') return;
      for (const ex of s.examples ?? []) validate(s, ex, `schema example at ${where}`);
      for (const [k, p] of Object.entries(s.properties ?? {})) walk(p, `${where}.${k}`);
    };
    walk(schema, name);
  }
}

async function main() {
  validateExamples();
  const server = startServer();
  try {
    const port = await server.port;
    const base = `http://127.0.0.1:${port}`;
    for (const c of cases) await run(base, c);

    for (const [path, item] of Object.entries(doc.paths)) {
      for (const [method, op] of Object.entries(item)) {
        for (const status of Object.keys(op.responses)) {
          if (status === '503') continue; // checked below, while draining
          // default: what no case can provoke from a healthy server (431, 503 when saturated, ...);
          // 500: the answer to a handler's exception, which no request should ever cause.
          if (status === 'default' || status === '500') continue;
          check(produced.has(`${method} ${path} ${status}`), `no case produced ${status} for ${method} ${path}`);
        }
      }
    }

    // Draining: /readyz turns 503 during --drain-delay, then the process exits 0.
    server.child.kill('SIGTERM');
    let draining;
    for (let i = 0; i < 200 && !draining; i++) {
      const res = await fetch(`${base}/readyz`).catch(() => null);
      if (res?.status === 503) draining = await res.json();
      else await new Promise((r) => setTimeout(r, 5));
    }
    check(draining !== undefined, 'GET /readyz never answered 503 while draining');
    if (draining) validate(resolveRef(doc.paths['/readyz'].get.responses['503']).content['application/json'].schema, draining, 'readyz 503 body');
  } finally {
    const timeout = setTimeout(() => server.child.kill('SIGKILL'), 15000);
    const { code, signal } = await server.exited;
    clearTimeout(timeout);
    check(code === 0, `heave serve exited with ${code ?? signal} after SIGTERM, expected 0`);
  }
  for (const f of failures) console.error(`FAIL ${f}`);
  console.log(`openapi: ${passed} passed, ${failures.length} failed`);
  process.exit(failures.length === 0 ? 0 : 1);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
