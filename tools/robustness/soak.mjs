// A bounded soak of a running `heave serve` on 127.0.0.1: mixed valid and invalid requests at a
// fixed concurrency for a fixed time. Fails on any 5xx, any dropped connection, any unexpected
// status, or resident memory that keeps growing.
//   node soak.mjs http://127.0.0.1:PORT SERVER_PID [seconds=60] [concurrency=32]
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import http from 'node:http';

const base = new URL(process.argv[2]);
if (base.hostname !== '127.0.0.1' && base.hostname !== 'localhost') throw new Error('loopback only');
const pid = Number(process.argv[3]);
const seconds = Number(process.argv[4] ?? 60);
const concurrency = Number(process.argv[5] ?? 32);
const artifacts = process.env.HEAVE_ARTIFACTS;

const remus = { vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 } };
const mix = [
  { weight: 30, method: 'POST', path: '/api/v1/plan', body: { ...remus, target_depth_m: 10, samples: 200 }, status: 200 },
  { weight: 10, method: 'POST', path: '/api/v1/plan', body: { ...remus, start: { depth_m: 3, velocity_m_s: -0.4 }, target_depth_m: 1, max_speed_m_s: 0.3 }, status: 200 },
  { weight: 10, method: 'POST', path: '/api/v1/schedule', body: { ...remus, legs: [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 1 }], samples: 500 }, status: 200 },
  { weight: 10, method: 'POST', path: '/api/v1/plan', body: { ...remus, thrust: { min_n: 8, max_n: 30 }, target_depth_m: 2 }, status: 422 },
  { weight: 5, method: 'POST', path: '/api/v1/plan', raw: '{"vehicle": [', status: 400 },
  { weight: 5, method: 'POST', path: '/api/v1/plan', raw: 'x'.repeat(1 << 21), status: 413 },
  { weight: 5, method: 'POST', path: '/api/v1/plan', raw: '{}', type: 'text/plain', status: 415 },
  { weight: 10, method: 'GET', path: '/api/v1/vehicles', status: 200 },
  { weight: 10, method: 'GET', path: '/healthz', status: 200 },
  { weight: 5, method: 'GET', path: '/no/such/thing', status: 404 },
];
const total = mix.reduce((s, m) => s + m.weight, 0);
for (const m of mix) m.payload = m.raw !== undefined ? Buffer.from(m.raw) : (m.body ? Buffer.from(JSON.stringify(m.body)) : null);

const agent = new http.Agent({ keepAlive: true, maxSockets: concurrency });
const stats = { requests: 0, errors: 0, unexpected: 0, server_errors: 0, by_status: {}, latencies_ms: [] };

function pick(i) {
  let x = (i * 2654435761) % total;  // deterministic spread over the mix
  for (const m of mix) { if (x < m.weight) return m; x -= m.weight; }
  return mix[0];
}

function once(m) {
  return new Promise((resolve) => {
    const t0 = process.hrtime.bigint();
    const headers = {};
    if (m.payload) { headers['Content-Type'] = m.type ?? 'application/json'; headers['Content-Length'] = m.payload.length; }
    const req = http.request({ host: base.hostname, port: base.port, method: m.method, path: m.path, headers, agent, timeout: 20000 }, (res) => {
      res.resume();
      res.on('end', () => {
        stats.requests++;
        stats.by_status[res.statusCode] = (stats.by_status[res.statusCode] ?? 0) + 1;
        if (res.statusCode >= 500) stats.server_errors++;
        if (res.statusCode !== m.status) stats.unexpected++;
        stats.latencies_ms.push(Number(process.hrtime.bigint() - t0) / 1e6);
        resolve();
      });
    });
    req.on('timeout', () => req.destroy(new Error('timeout')));
    req.on('error', (e) => {
      // A 413 may be answered before the whole oversized body is sent; the server then closes.
      if (m.status === 413 && (e.code === 'EPIPE' || e.code === 'ECONNRESET')) { stats.requests++; resolve(); return; }
      stats.errors++; stats.last_error = `${m.method} ${m.path}: ${e.message}`; resolve();
    });
    req.end(m.payload ?? undefined);
  });
}

function rssKiB() {
  const s = readFileSync(`/proc/${pid}/status`, 'utf8');
  return Number(s.match(/VmRSS:\s+(\d+)/)[1]);
}

const rss = [];
const sampler = setInterval(() => rss.push(rssKiB()), 1000);
const until = Date.now() + seconds * 1000;
let counter = 0;
async function worker() { while (Date.now() < until) await once(pick(counter++)); }
await Promise.all(Array.from({ length: concurrency }, worker));
clearInterval(sampler);
agent.destroy();

const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
const lat = [...stats.latencies_ms].sort((a, b) => a - b);
const q = (p) => lat[Math.min(lat.length - 1, Math.floor(p * lat.length))];
// Memory: the median of the second tenth of the run (after warm-up) against the median of the last tenth.
const tenth = Math.max(1, Math.floor(rss.length / 10));
const early = median(rss.slice(tenth, 2 * tenth)), late = median(rss.slice(-tenth));
const growthKiB = late - early;
const summary = {
  seconds, concurrency, requests: stats.requests, requests_per_s: Math.round(stats.requests / seconds),
  errors: stats.errors, last_error: stats.last_error, unexpected_status: stats.unexpected, server_errors: stats.server_errors,
  by_status: stats.by_status, latency_ms: { p50: q(0.5), p99: q(0.99), max: lat[lat.length - 1] },
  rss_kib: { first: rss[0], after_warmup: early, last: late, max: Math.max(...rss), growth: growthKiB },
};
console.log(JSON.stringify(summary, null, 1));
if (artifacts) { mkdirSync(artifacts, { recursive: true }); writeFileSync(`${artifacts}/soak.json`, JSON.stringify(summary, null, 1)); }
const limitKiB = 16 * 1024;
const ok = stats.errors === 0 && stats.server_errors === 0 && stats.unexpected === 0 && growthKiB < limitKiB && stats.requests > 0;
if (!ok) console.error(`heave soak: FAILED (errors ${stats.errors}, 5xx ${stats.server_errors}, unexpected ${stats.unexpected}, rss growth ${growthKiB} KiB, limit ${limitKiB})`);
process.exit(ok ? 0 : 1);
