// Plots the cost of a request against its size from Google Benchmark's JSON output, as an SVG of three
// log-log panels (plan samples, simulated horizon, Monte-Carlo runs). No dependencies.
//   node tools/plot/cost_scaling.mjs cost.json docs/cost-scaling.svg
import { readFileSync, writeFileSync } from 'node:fs';

const [input, output] = process.argv.slice(2);
const data = JSON.parse(readFileSync(input, 'utf8'));
const toMs = { ns: 1e-6, us: 1e-3, ms: 1, s: 1e3 };
const series = {};
for (const b of data.benchmarks) {
  if (b.run_type === 'aggregate' || b.error_occurred) continue;
  const [name, arg] = b.name.split('/');
  const t = (b.real_time ?? b.cpu_time) * toMs[b.time_unit];
  (series[name] ??= []).push({ x: Number(arg), y: t, bytes: b.response_bytes });
}
const panels = [
  { key: 'BM_PlanSamples', title: 'POST /plan: samples', xlabel: 'samples', zeroAs: 1 },
  { key: 'BM_SimulateHorizon', title: 'POST /simulate: horizon', xlabel: 'simulated horizon [s]' },
  { key: 'BM_MonteCarloRuns', title: 'POST /montecarlo: runs (2 cores)', xlabel: 'runs' },
];
const W = 300, H = 240, M = { l: 58, r: 12, t: 28, b: 44 };
const fmt = (v) => (v >= 1000 || v < 0.01 ? v.toExponential(0) : String(+v.toPrecision(2))).replace('e+', 'e');
let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W * panels.length}" height="${H + 20}" font-family="DejaVu Sans, sans-serif" font-size="11">\n`;
svg += `<rect width="100%" height="100%" fill="white"/>\n`;
panels.forEach((p, i) => {
  const pts = (series[p.key] ?? []).map((d) => ({ ...d, x: d.x === 0 ? (p.zeroAs ?? 1) : d.x })).sort((a, b) => a.x - b.x);
  if (!pts.length) return;
  const lx = pts.map((d) => Math.log10(d.x)), ly = pts.map((d) => Math.log10(d.y));
  const x0 = Math.floor(Math.min(...lx)), x1 = Math.ceil(Math.max(...lx));
  const y0 = Math.floor(Math.min(...ly)), y1 = Math.ceil(Math.max(...ly));
  const ox = i * W;
  const X = (v) => ox + M.l + ((Math.log10(v) - x0) / (x1 - x0 || 1)) * (W - M.l - M.r);
  const Y = (v) => M.t + (1 - (Math.log10(v) - y0) / (y1 - y0 || 1)) * (H - M.t - M.b);
  svg += `<text x="${ox + W / 2}" y="16" text-anchor="middle" font-weight="bold">${p.title}</text>\n`;
  for (let e = x0; e <= x1; e++) {
    svg += `<line x1="${X(10 ** e)}" y1="${M.t}" x2="${X(10 ** e)}" y2="${H - M.b}" stroke="#ddd"/>`;
    svg += `<text x="${X(10 ** e)}" y="${H - M.b + 14}" text-anchor="middle">${fmt(10 ** e)}</text>\n`;
  }
  for (let e = y0; e <= y1; e++) {
    svg += `<line x1="${ox + M.l}" y1="${Y(10 ** e)}" x2="${ox + W - M.r}" y2="${Y(10 ** e)}" stroke="#ddd"/>`;
    svg += `<text x="${ox + M.l - 4}" y="${Y(10 ** e) + 4}" text-anchor="end">${fmt(10 ** e)}</text>\n`;
  }
  svg += `<text x="${ox + W / 2}" y="${H - 8}" text-anchor="middle">${p.xlabel}</text>\n`;
  svg += `<text transform="translate(${ox + 14},${(M.t + H - M.b) / 2}) rotate(-90)" text-anchor="middle">time per request [ms]</text>\n`;
  // A slope-1 guide through the largest point: linear growth.
  const last = pts[pts.length - 1];
  const g0 = { x: pts[0].x, y: last.y * pts[0].x / last.x };
  svg += `<line x1="${X(g0.x)}" y1="${Y(Math.max(g0.y, 10 ** y0))}" x2="${X(last.x)}" y2="${Y(last.y)}" stroke="#999" stroke-dasharray="4 3"/>\n`;
  svg += `<polyline fill="none" stroke="#1f5fa8" stroke-width="2" points="${pts.map((d) => `${X(d.x)},${Y(d.y)}`).join(' ')}"/>\n`;
  for (const d of pts) svg += `<circle cx="${X(d.x)}" cy="${Y(d.y)}" r="3" fill="#1f5fa8"><title>${d.x}: ${d.y.toPrecision(3)} ms</title></circle>\n`;
});
svg += `<text x="6" y="${H + 14}" fill="#555">dashed: linear growth through the largest size; 0 samples is drawn at 1. Through the api handlers: parse, validate, compute, write the response.</text>\n`;
svg += '</svg>\n';
writeFileSync(output, svg);
console.log(`wrote ${output}`);
