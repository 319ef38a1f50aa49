// Validates real responses of `heave serve` against api/openapi.json with a JSON Schema 2020-12
// validator (ajv), so that the document cannot drift from the service:
//   - starts the heave binary on an ephemeral port of 127.0.0.1 (its JSON startup line names the port),
//   - sends every request example of the document, the refusals every POST operation shares (400,
//     413, 415, 422, 405 for GET), and a list of cases for the limits and the other endpoints, plus
//     the transport's own refusals (404, 405): documenting a new POST endpoint with an example
//     covers it,
//   - validates each response body against the schema of its operation, status and media type (or
//     the Problem schema for paths and methods the document has no operation for), and each
//     X-Request-Id header against its pattern,
//   - fails if a documented (operation, status) pair was never produced or a produced status is not
//     documented, validates the document's own examples, then stops the server with SIGTERM
//     (checking readiness turns 503 while it drains) and requires exit status 0.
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
const json = (value) => ({ body: JSON.stringify(value), type: 'application/json' });
const limits = doc.info['x-heave-limits'];
const cases = [];
// Every POST operation: its request examples (200) and the refusals every POST route shares, so
// that a new endpoint is covered by documenting it.
for (const [path, item] of Object.entries(doc.paths)) {
  if (!item.post) continue;
  const body = item.post.requestBody?.content?.['application/json'];
  for (const [name, ex] of Object.entries(body?.examples ?? {})) {
    cases.push({ name: `example ${name}`, method: 'POST', path, ...json(ex.value), status: 200, requestSchema: body.schema });
  }
  cases.push(
    { name: 'malformed JSON', method: 'POST', path, body: '{"vehicle":', type: 'application/json', status: 400 },
    { name: 'nested too deep', method: 'POST', path, body: `{"a":${'['.repeat(40)}${']'.repeat(40)}}`, type: 'application/json', status: 400 },
    { name: 'unknown field', method: 'POST', path, ...json({ no_such_field: 1 }), status: 422 },
    { name: 'body over the limit', method: 'POST', path, body: ' '.repeat(limits.max_body_bytes + 1), type: 'application/json', status: 413 },
    { name: 'as text/plain', method: 'POST', path, body: '{}', type: 'text/plain', status: 415 },
    { name: 'without Content-Type', method: 'POST', path, body: '{}', type: null, status: 415 },
    { name: 'compressed', method: 'POST', path, body: '{}', type: 'application/json', headers: { 'Content-Encoding': 'gzip' }, status: 415 },
    { name: 'GET on a POST route', method: 'GET', path, status: 405 },
  );
}
cases.push(
  { name: 'plan at the sample limit', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, samples: limits.max_samples }), status: 200 },
  { name: 'plan without samples', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, samples: 0, max_speed_m_s: 0.3 }), status: 200 },
  { name: 'plan with charset', method: 'POST', path: '/api/v1/plan', body: JSON.stringify(plan), type: 'application/json; charset=utf-8', status: 200 },
  { name: 'plan invalid values', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, thrust: { min_n: 8, max_n: 30 } }), status: 422 },
  { name: 'plan many invalid fields', method: 'POST', path: '/api/v1/plan', ...json({ vehicle: { inertia_kg: -1 }, thrust: 3, samples: 1, extra: true }), status: 422 },
  { name: 'plan over the sample limit', method: 'POST', path: '/api/v1/plan', ...json({ ...plan, samples: limits.max_samples + 1 }), status: 422 },
  { name: 'schedule at the leg limit', method: 'POST', path: '/api/v1/schedule', ...json(schedule(limits.max_legs)), status: 200 },
  { name: 'schedule over the leg limit', method: 'POST', path: '/api/v1/schedule', ...json(schedule(limits.max_legs + 1)), status: 422 },
  { name: 'schedule not an object', method: 'POST', path: '/api/v1/schedule', body: '[1,2]', type: 'application/json', status: 422 },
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

const produced = new Set(); // "post /api/v1/plan 200"
async function run(base, c) {
  const headers = { ...(c.headers ?? {}) };
  if (c.type) headers['Content-Type'] = c.type;
  const init = { method: c.method, headers };
  if (c.body !== undefined) init.body = c.type === null ? Buffer.from(c.body) : c.body;
  const res = await fetch(base + c.path, init);
  const text = await res.text();
  const what = `${c.name} (${c.method} ${c.path} -> ${res.status})`;
  check(res.status === c.status, `${what}: expected status ${c.status}`);

  const id = res.headers.get('x-request-id');
  validate(doc.components.headers['X-Request-Id'].schema, id ?? '', `${what}: X-Request-Id header`);
  if (c.requestId) check(id === c.requestId, `${what}: X-Request-Id not echoed`);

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
    schema = response.content?.[type]?.schema;
    check(schema !== undefined, `${what}: media type ${type} is not documented`);
    if (c.requestSchema && res.status === 200) validate(c.requestSchema, JSON.parse(c.body), `${what}: request body`);
  } else {
    // No operation: a transport refusal, always a problem document.
    check(type === 'application/problem+json', `${what}: content type ${type}, expected application/problem+json`);
    schema = { $ref: '#/components/schemas/Problem' };
  }
  if (!schema) return;
  const body = type.endsWith('json') ? JSON.parse(text) : text;
  validate(schema, body, `${what}: response body`);
  if (type === 'application/problem+json') check(body.status === res.status, `${what}: problem status ${body.status}`);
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
