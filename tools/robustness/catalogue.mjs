// Replays catalogue.json against a running `heave serve` and checks each answer's status (and, for
// problem documents, their shape and the field named). Only 127.0.0.1; every case bounded in time.
//   node catalogue.mjs http://127.0.0.1:PORT
import { readFileSync } from 'node:fs';
import http from 'node:http';
import net from 'node:net';

const base = new URL(process.argv[2] ?? 'http://127.0.0.1:8080');
if (base.hostname !== '127.0.0.1' && base.hostname !== 'localhost') throw new Error('loopback only');
const catalogue = JSON.parse(readFileSync(new URL('./catalogue.json', import.meta.url)));

function mergePatch(target, patch) {
  if (patch === null || typeof patch !== 'object' || Array.isArray(patch)) return patch;
  const out = (target && typeof target === 'object' && !Array.isArray(target)) ? { ...target } : {};
  for (const [k, v] of Object.entries(patch)) {
    if (v === null) delete out[k]; else out[k] = mergePatch(out[k], v);
  }
  return out;
}

function bodyOf(c) {
  if (c.body_hex !== undefined) return Buffer.from(c.body_hex, 'hex');
  if (c.body_text !== undefined) return Buffer.from(c.body_text);
  if (c.body !== undefined) return Buffer.from(c.body);
  if (c.body_repeat) return Buffer.from(c.body_repeat.prefix + c.body_repeat.unit.repeat(c.body_repeat.count) + c.body_repeat.suffix);
  if (c.json_patch) return Buffer.from(JSON.stringify(mergePatch(catalogue.valid_plan, c.json_patch)));
  return c.method === 'POST' ? Buffer.from(JSON.stringify(catalogue.valid_plan)) : Buffer.alloc(0);
}

function request(c) {
  return new Promise((resolve) => {
    const body = bodyOf(c);
    const headers = { 'Content-Length': body.length };
    if (c.method === 'POST') headers['Content-Type'] = c.content_type ?? 'application/json';
    const req = http.request({ host: base.hostname, port: base.port, method: c.method, path: c.path, headers,
                               agent: false, timeout: 30000 }, (res) => {
      const chunks = [];
      res.on('data', (d) => chunks.push(d));
      res.on('end', () => resolve({ status: res.statusCode, type: res.headers['content-type'] ?? '',
                                    body: Buffer.concat(chunks).toString() }));
    });
    req.on('timeout', () => { req.destroy(); resolve({ status: 'timeout' }); });
    req.on('error', (e) => resolve({ status: 'closed', error: e.code }));
    req.end(body);
  });
}

// Sends bytes on a raw socket (optionally a chunk at a time) and reads the status line, if any.
function raw(c) {
  return new Promise((resolve) => {
    const text = c.raw ?? c.slow ?? (c.raw_repeat.prefix + c.raw_repeat.unit.repeat(c.raw_repeat.count) + c.raw_repeat.suffix);
    const data = Buffer.from(text);
    const sock = net.connect({ host: base.hostname, port: Number(base.port) });
    let received = '';
    let done = false;
    const finish = (status) => { if (!done) { done = true; sock.destroy(); clearTimeout(limit); resolve({ status, body: received }); } };
    const limit = setTimeout(() => finish('timeout'), (c.wait_ms ?? 0) + (c.then_stall_ms ?? 0) + 20000);
    sock.on('data', (d) => {
      received += d.toString();
      const m = received.match(/^HTTP\/1\.[01] (\d{3})/);
      if (m && received.includes('\r\n\r\n')) finish(Number(m[1]));
    });
    sock.on('error', () => finish('closed'));
    sock.on('close', () => finish(received.match(/^HTTP\/1\.[01] (\d{3})/) ? Number(RegExp.$1) : 'closed'));
    sock.on('connect', async () => {
      if (c.slow === undefined) { sock.write(data); return; }
      for (let i = 0; i < data.length && !done; i += c.chunk) {
        sock.write(data.subarray(i, i + c.chunk));
        await new Promise((r) => setTimeout(r, c.pause_ms));
      }
    });
  });
}

async function healthy() {
  const r = await request({ method: 'GET', path: '/healthz' });
  return r.status === 200;
}

let failures = 0;
const rows = [];
// The slow cases run alongside the rest: the server must keep serving while they hold a connection.
const slowOnes = catalogue.cases.filter((c) => c.slow !== undefined || c.wait_ms);
const quick = catalogue.cases.filter((c) => !slowOnes.includes(c));
const slowResults = slowOnes.map((c) => raw(c).then((r) => ({ c, r })));
let servedDuringSlow = true;
for (const c of quick) {
  const r = (c.raw !== undefined || c.raw_repeat) ? await raw(c) : await request(c);
  rows.push({ c, r });
  if (!(await healthy())) servedDuringSlow = false;
}
for (const x of await Promise.all(slowResults)) rows.push(x);

for (const { c, r } of rows) {
  const allowed = Array.isArray(c.status) ? c.status : [c.status];
  const problems = [];
  if (!allowed.includes(r.status)) problems.push(`status ${r.status}, expected ${allowed.join(' or ')}`);
  if (typeof r.status === 'number' && r.status >= 500) problems.push('a 5xx');
  if (typeof r.status === 'number' && r.status >= 400 && r.type !== undefined && c.raw === undefined && !c.raw_repeat && c.slow === undefined) {
    if (!r.type.startsWith('application/problem+json')) problems.push(`content type ${r.type}`);
    else {
      const p = JSON.parse(r.body);
      if (p.status !== r.status) problems.push('problem status differs');
      if (!p.detail) problems.push('problem without detail');
      if (c.field && !(p.errors ?? []).some((e) => e.field === c.field)) problems.push(`no error for ${c.field}: ${r.body.slice(0, 300)}`);
    }
  }
  if (r.status === 200 && r.body && r.type?.startsWith('application/json') && /NaN|Infinity|null/.test(r.body)) problems.push('non-finite or null in a response');
  if (problems.length) failures++;
  console.log(`${problems.length ? 'FAIL' : 'ok  '} ${String(r.status).padEnd(7)} ${c.name}${problems.length ? ' -- ' + problems.join('; ') : ''}`);
}
if (!servedDuringSlow) { failures++; console.log('FAIL the server stopped answering /healthz while slow clients held connections'); }
if (!(await healthy())) { failures++; console.log('FAIL the server does not answer after the catalogue'); }
console.log(`${rows.length} cases, ${failures} failures`);
process.exit(failures ? 1 : 0);
