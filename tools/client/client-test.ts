// A generated client against the live service: the TypeScript types of api/openapi.json made by
// openapi-typescript (scripts/test_client.sh generates generated/heave.ts), called through
// openapi-fetch. Type-checked with tsc --strict first, so this file is also a test of the types:
//   - every operation of the document is called (HEAD and OPTIONS included; checked at the end against
//     the document the server serves), with the README's examples, which must equal the literals here,
//   - answers are used as their types say, narrowed by their tags with no cast and no `!`,
//   - a Monte-Carlo's worst.replay is sent back to /simulate as it is,
//   - the lines after `// @ts-expect-error` must not compile: tsc fails if one of them does.
// Usage: node build/client-test.js http://127.0.0.1:PORT
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import createClient from 'openapi-fetch';
import type { components, paths } from './generated/heave.js';

type Schemas = components['schemas'];
type PlanRequest = Schemas['PlanRequest'];
type ScheduleRequest = Schemas['ScheduleRequest'];
type SimulateRequest = Schemas['SimulateRequest'];
type CompareRequest = Schemas['CompareRequest'];
type MonteCarloRequest = Schemas['MonteCarloRequest'];

const base = process.argv[2];
if (!base) throw new Error('usage: node build/client-test.js http://127.0.0.1:PORT');

// ---- the README's examples, typed ----------------------------------------------------------------
// README.md shows them as `echo '<request>' | build/server/heave <command> -`; main() checks that each
// is there as written, so a README example that no longer compiles against the document fails here.
const examples = {
  plan: { vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 }, target_depth_m: 2, samples: 3 },
  planRefused: { vehicle: { preset: 'remus-like' }, thrust: { min_n: 8, max_n: 30 }, target_depth_m: 2 },
  schedule: {
    vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 },
    legs: [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 2 }], samples: 0,
  },
  simulate: {
    vehicle: { preset: 'remus-like' }, thrust: { min_n: -20, max_n: 20 }, target_depth_m: 2,
    actuator: { min_n: -40, max_n: 40 }, truth: { inertia_kg: 79 }, series_points: 0,
  },
  compare: {
    vehicle: { preset: 'remus-like' }, thrust: { min_n: -20, max_n: 20 }, target_depth_m: 2,
    controller: { kind: 'pid' }, series_points: 0,
  },
  montecarlo: {
    vehicle: { preset: 'remus-like' }, thrust: { min_n: -20, max_n: 20 }, target_depth_m: 2,
    actuator: { min_n: -40, max_n: 40 }, series_points: 0, monte_carlo: { runs: 20, seed: 7, band_points: 0 },
  },
} satisfies {
  plan: PlanRequest; planRefused: PlanRequest; schedule: ScheduleRequest; simulate: SimulateRequest;
  compare: CompareRequest; montecarlo: MonteCarloRequest;
};

// ---- requests the types refuse (each must be a compile error) ----------------------------------------
const vehicle = { preset: 'remus-like' } as const;
const thrust = { min_n: -20, max_n: 20 } as const;
export const refusedAtCompileTime: SimulateRequest[] = [
  // @ts-expect-error neither target_depth_m nor legs
  { vehicle, thrust },
  // @ts-expect-error target_depth_m and legs
  { vehicle, thrust, target_depth_m: 2, legs: [{ target_depth_m: 3 }] },
  // @ts-expect-error a schedule has no arrive_by_s of its own (each leg may have one)
  { vehicle, thrust, legs: [{ target_depth_m: 3 }], arrive_by_s: 60 },
  // @ts-expect-error pid settings for the sliding-mode controller
  { vehicle, thrust, target_depth_m: 2, controller: { kind: 'sliding_mode', pid: { bandwidth_rad_s: 2 } } },
  // @ts-expect-error sliding-mode settings for the PID
  { vehicle, thrust, target_depth_m: 2, controller: { kind: 'pid', sliding_mode: { lambda_per_s: 2 } } },
  // @ts-expect-error a margin belongs to actuator limits, not to designed thrust
  { vehicle, thrust: { min_n: -20, max_n: 20, margin_n: 2 }, target_depth_m: 2 },
  // @ts-expect-error two vehicle forms at once
  { vehicle: { preset: 'remus-like', inertia_kg: 80 }, thrust, target_depth_m: 2 },
  // @ts-expect-error a preset the server does not have
  { vehicle: { preset: 'nautilus' }, thrust, target_depth_m: 2 },
  // @ts-expect-error a baseline reference is one depth change, without legs
  { vehicle, thrust, reference: 'quintic', legs: [{ target_depth_m: 3 }] },
  // @ts-expect-error a baseline reference starts at rest
  { vehicle, thrust, reference: 'step', target_depth_m: 2, start: { velocity_m_s: 0.2 } },
  // @ts-expect-error a PID by bandwidth or by gains, not both
  { vehicle, thrust, target_depth_m: 2, controller: { kind: 'pid', pid: { bandwidth_rad_s: 2, kp_n_per_m: 10 } } },
  // @ts-expect-error a tracking gain needs anti_windup back_calculation
  { vehicle, thrust, target_depth_m: 2, controller: { kind: 'pid', pid: { tracking_gain_per_s: 3 } } },
  // @ts-expect-error sign switching has no boundary layer
  { vehicle, thrust, target_depth_m: 2, controller: { kind: 'sliding_mode', sliding_mode: { switching: 'sign', boundary_layer_m_s: 0.1 } } },
  // @ts-expect-error the true velocity has no bandwidth
  { vehicle, thrust, target_depth_m: 2, estimator: { kind: 'true_velocity', bandwidth_rad_s: 5 } },
  // @ts-expect-error a fixed horizon has no settle time
  { vehicle, thrust, target_depth_m: 2, simulation: { horizon_s: 30, settle_time_s: 5 } },
  // @ts-expect-error a misspelt field (max_speed for max_speed_m_s)
  { vehicle, thrust, target_depth_m: 2, max_speed: 0.5 },
];
// @ts-expect-error compare flies one depth change from rest: no legs
export const compareWithLegs: CompareRequest = { vehicle, thrust, legs: [{ target_depth_m: 2 }] };

// ---- answers used as their types say ---------------------------------------------------------------
// The reference flown, by its kind: each kind's fields without `!` or a cast.
function referenceSummary(ref: Schemas['SimulationReference']): string {
  switch (ref.kind) {
    case 'time_optimal':
      // One depth change has a plan, legs a schedule (never both).
      return ref.plan ? `plan ${ref.plan.kind} ${ref.plan.duration_s} s` : `schedule of ${ref.schedule.legs.length} legs`;
    case 'filtered_step':
      return `filtered step at ${ref.natural_frequency_rad_s} rad/s to ${ref.tolerance_m} m`;
    case 'quintic':
    case 'step':
      return `${ref.kind} ${ref.duration_s} s`;
  }
}
// Reads the types refuse (never called: each line must be a compile error).
export function refusedReads(ref: Schemas['SimulationReference'], run: Schemas['SimulationRun']): unknown[] {
  return [
    // @ts-expect-error the plan is there for kind time_optimal only
    ref.plan.duration_s,
    ref.kind === 'time_optimal' &&
      // @ts-expect-error a time-optimal reference has a plan or a schedule, not a filter
      ref.natural_frequency_rad_s.toFixed(),
    (ref.kind === 'quintic' || ref.kind === 'step') &&
      // @ts-expect-error the quintic and the step have no plan
      ref.plan.duration_s,
    // @ts-expect-error the sliding-mode report is there for a sliding-mode controller only
    run.sliding_mode.bound_held,
  ];
}
function controllerSummary(c: Schemas['ControllerSettings']): string {
  switch (c.kind) {
    case 'sliding_mode':
      return c.sliding_mode.switching === 'boundary_layer'
        ? `sliding mode, layer ${c.sliding_mode.boundary_layer_m_s} m/s`
        : 'sliding mode, sign';
    case 'pid':
      return `pid kp ${c.pid.kp_n_per_m} N/m`;
    case 'feedforward':
      return 'feedforward';
  }
}
const arrival = (m: Schemas['Metrics']): number | undefined => (m.arrived ? m.arrival_time_s : undefined);
// A problem's type and codes are the server's closed lists.
// @ts-expect-error not a problem type the server has
export const teapot: Schemas['Problem']['type'] = 'urn:heave:problem:teapot';
// @ts-expect-error not an error code the server has
export const typo: Schemas['ErrorCode'] = 'hover_imposible';
function isHoverImpossible(p: Schemas['Problem']): boolean {
  return p.type === 'urn:heave:problem:invalid-request' && p.errors.some((e) => e.code === 'hover_impossible');
}

// ---- the calls ----------------------------------------------------------------------------------
const called = new Set<string>();
const client = createClient<paths>({ baseUrl: base });
client.use({
  onRequest({ request }) {
    called.add(`${request.method.toLowerCase()} ${new URL(request.url).pathname}`);
    return request;
  },
});
// @ts-expect-error /api/v1/plan has no GET (the server answers 405)
void (() => client.GET('/api/v1/plan'));

// The import body is a file: sent as it is (openapi-fetch would JSON-encode a string).
const asText = (b: unknown): string => (typeof b === 'string' ? b : JSON.stringify(b));

function readmeExamples(): Map<string, unknown[]> {
  const here = dirname(fileURLToPath(import.meta.url));
  const readme = readFileSync(resolve(here, '../../../README.md'), 'utf8');
  const found = new Map<string, unknown[]>();
  for (const m of readme.matchAll(/echo '([^']*)'\s*(?:\\\s*)?\|\s*build\/server\/heave (\w+) -/g)) {
    const [, body, command] = m;
    if (body === undefined || command === undefined) continue;
    found.set(command, [...(found.get(command) ?? []), JSON.parse(body)]);
  }
  return found;
}

async function main(): Promise<void> {
  // Each typed example is one of README's, as README writes it.
  const readme = readmeExamples();
  const commands = { plan: 'plan', planRefused: 'plan', schedule: 'schedule', simulate: 'simulate', compare: 'compare', montecarlo: 'montecarlo' } as const;
  for (const [name, command] of Object.entries(commands)) {
    const shown = readme.get(command) ?? [];
    const typed = examples[name as keyof typeof examples];
    assert.ok(shown.some((e) => JSON.stringify(e) === JSON.stringify(typed)), `README has no \`heave ${command}\` example ${JSON.stringify(typed)}`);
  }

  const requestId = { params: { header: { 'X-Request-Id': 'client-test:plan-1' } } };
  const plan = await client.POST('/api/v1/plan', { body: examples.plan, ...requestId });
  assert.equal(plan.response.status, 200);
  assert.equal(plan.response.headers.get('X-Request-Id'), 'client-test:plan-1');
  assert.ok(plan.data);
  assert.equal(plan.data.plan.duration_s, 5.948291187992135); // README's answer
  assert.equal(plan.data.plan.kind, 'accelerate_brake');
  assert.equal(plan.data.samples?.count, 3);

  const refused = await client.POST('/api/v1/plan', { body: examples.planRefused });
  assert.equal(refused.response.status, 422);
  assert.ok(refused.error && isHoverImpossible(refused.error), JSON.stringify(refused.error));
  assert.equal(refused.error.errors[0]?.field, '/thrust/min_n');

  const schedule = await client.POST('/api/v1/schedule', { body: examples.schedule });
  assert.ok(schedule.data, JSON.stringify(schedule.error));
  assert.equal(schedule.data.schedule.legs.length, 2);
  assert.equal(schedule.data.samples, undefined); // samples: 0
  assert.ok(schedule.data.schedule.legs[0] && schedule.data.schedule.legs[0].dwell_s === 10);

  const sim = await client.POST('/api/v1/simulate', { body: examples.simulate });
  assert.ok(sim.data, JSON.stringify(sim.error));
  assert.equal(referenceSummary(sim.data.reference).startsWith('plan accelerate'), true, referenceSummary(sim.data.reference));
  assert.equal(controllerSummary(sim.data.settings.controller), 'sliding mode, layer 0.02 m/s');
  assert.equal(arrival(sim.data.metrics), 8.569); // README's answer
  assert.equal(sim.data.sliding_mode?.bound_held, true);
  assert.equal(sim.data.series, undefined); // series_points: 0

  const compare = await client.POST('/api/v1/compare', { body: examples.compare });
  assert.ok(compare.data, JSON.stringify(compare.error));
  assert.match(referenceSummary(compare.data.runs.filtered_step.reference), /^filtered step at /);
  assert.match(referenceSummary(compare.data.runs.quintic.reference), /^quintic /);
  assert.ok(compare.data.durations.time_optimal_s < compare.data.durations.quintic_s);
  assert.equal(controllerSummary(compare.data.settings.controller).startsWith('pid kp '), true);

  const mc = await client.POST('/api/v1/montecarlo', { body: examples.montecarlo });
  assert.ok(mc.data, JSON.stringify(mc.error));
  // Without monte_carlo.shard the answer is the campaign's, not a shard's partial: narrowed by the tag.
  assert.ok(!('partial' in mc.data), 'a whole campaign, not a partial');
  assert.equal(mc.data.runs, 20);
  assert.equal(mc.data.bands, undefined); // band_points: 0
  // The worst run's replay is a /simulate request as it is: no cast.
  const replay = await client.POST('/api/v1/simulate', { body: mc.data.worst.replay });
  assert.ok(replay.data, JSON.stringify(replay.error));
  assert.deepEqual(replay.data.metrics, mc.data.worst.metrics);

  // Missions in and out: README's file as text/plain, and README's export of the schedule example.
  const here = dirname(fileURLToPath(import.meta.url));
  const file = readFileSync(resolve(here, '../../../tests/data/missions/ardusub_sub_mission.txt'), 'utf8');
  const imported = await client.POST('/api/v1/import', {
    body: file, bodySerializer: asText, headers: { 'Content-Type': 'text/plain' },
  });
  assert.ok(imported.data, JSON.stringify(imported.error));
  assert.deepEqual(imported.data.legs.map((l) => l.target_depth_m), [50, 50, 50, 25, 0]); // README's answer
  const notMission = await client.POST('/api/v1/import', {
    body: 'hello', bodySerializer: asText, headers: { 'Content-Type': 'text/plain' },
  });
  assert.equal(notMission.response.status, 422);
  assert.ok(notMission.error, 'a file that is no mission is refused');
  assert.equal(notMission.error.type, 'urn:heave:problem:invalid-mission');
  assert.equal(notMission.error.errors[0]?.code, 'unknown_format');
  const exported = await client.POST('/api/v1/export', {
    params: { query: { format: 'csv', rate_hz: 2 } }, body: examples.schedule, parseAs: 'text',
  });
  assert.equal(exported.response.status, 200, String(exported.error));
  // The export states its datum, sign convention and planned times in '#' lines above the header (f51dc19).
  assert.match(exported.data ?? '', /^(# [^\n]*\n)+time_s,depth_m,velocity_m_s,acceleration_m_s2,thrust_n\n0,0,0,/);
  // @ts-expect-error an export needs its format
  void (() => client.POST('/api/v1/export', { params: { query: {} }, body: examples.schedule }));
  // The set-points as server-sent events (text/event-stream), read whole here (no_wait: no pacing).
  const { samples: _samples, ...move } = examples.plan;  // a stream's set-points follow from rate_hz
  const streamed = await client.POST('/api/v1/stream', { body: { ...move, rate_hz: 1, no_wait: true }, parseAs: 'text' });
  assert.equal(streamed.response.status, 200, String(streamed.error));
  assert.equal(streamed.response.headers.get('content-type'), 'text/event-stream');
  const events = (streamed.data ?? '').split('\n\n').filter((e) => e !== '');
  assert.match(events[0] ?? '', /^event: start\ndata: \{"kind":"plan"/);
  assert.equal(events.filter((e) => e.startsWith('event: setpoint\n')).length + 2, events.length);
  assert.match(events.at(-1) ?? '', /^event: end\ndata: \{"count":\d+,"complete":true,"reason":"done"\}$/);

  const vehicles = await client.GET('/api/v1/vehicles');
  assert.ok(vehicles.data);
  const first = vehicles.data.vehicles[0];
  assert.ok(first);
  // A catalogue id is a preset id: it plans as it is.
  const byId = await client.POST('/api/v1/plan', { body: { ...examples.plan, vehicle: { preset: first.id } } });
  assert.equal(byId.response.status, 200);

  const doc = await client.GET('/api/v1/openapi.json');
  assert.ok(doc.data);
  assert.equal(doc.data.info.title, 'heave');
  assert.equal(doc.data.info['x-heave-limits']['max_legs'], 1000);

  const health = await client.GET('/healthz');
  assert.equal(health.data?.status, 'ok');
  const ready = await client.GET('/readyz');
  assert.equal(ready.data?.status, 'ready');
  const metrics = await client.GET('/metrics', { parseAs: 'text' });
  assert.match(metrics.data ?? '', /^# HELP /m);

  const documented = Object.entries(doc.data.paths).flatMap(([path, item]) => Object.keys(item).map((m) => `${m} ${path}`));
  for (const path of Object.keys(doc.data.paths)) {
    const options = await client.OPTIONS(path as keyof paths);
    assert.equal(options.response.status, 204, `OPTIONS ${path}`);
    assert.equal(options.response.headers.get('Allow'), Object.keys(doc.data.paths[path] ?? {}).map((m) => m.toUpperCase()).join(', '));
  }
  for (const path of ['/api/v1/vehicles', '/api/v1/openapi.json', '/healthz', '/readyz', '/metrics'] as const) {
    const head = await client.HEAD(path);
    assert.equal(head.response.status, 200, `HEAD ${path}`);
  }
  // A cross-origin page's view (scripts/test_client.sh allows https://planner.example).
  const cors = await client.OPTIONS('/api/v1/simulate', {
    headers: { Origin: 'https://planner.example', 'Access-Control-Request-Method': 'POST', 'Access-Control-Request-Headers': 'content-type' },
  });
  assert.equal(cors.response.headers.get('Access-Control-Allow-Origin'), 'https://planner.example');

  const missing = documented.filter((op) => !called.has(op));
  assert.deepEqual(missing, [], 'operations of the document the client test never called');
  console.log(`client test: ${called.size} operations called through the generated client, every one documented`);
}

main().catch((e: unknown) => {
  console.error(e);
  process.exit(1);
});
