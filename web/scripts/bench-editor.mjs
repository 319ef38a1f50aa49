// The editor's 100-leg drag (web/test/editor.test.mjs's, outside the test) against one or more
// running pages, interleaved round by round so that the machine's load falls on each alike:
//   node scripts/bench-editor.mjs [--rounds N] URL [URL...]
// e.g. a build of an older commit served beside this one (docs/web.md, "Measured"). For each page and
// round: plans drawn during 30 pointer moves 25 ms apart, the edit-to-replot median and maximum
// (editor.latencies), the long tasks (PerformanceObserver 'longtask'), and the test's calibration
// (the page sorting 200 000 doubles: about 20 ms on an unloaded core).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const args = process.argv.slice(2);
const at = args.indexOf('--rounds');
const rounds = at >= 0 ? Number(args.splice(at, 2)[1]) : 3;
if (args.length === 0 || !(rounds >= 1)) {
  console.error('usage: node scripts/bench-editor.mjs [--rounds N] URL [URL...]');
  process.exit(2);
}
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const LEGS = Array.from({ length: 100 }, (_, i) => `${5 + (i % 2) * 20 + (i % 7)}:${i % 3}`).join(',');

async function drag(url) {
  const dir = mkdtempSync(join(tmpdir(), 'heave-bench-'));
  const ctx = await chromium.launchPersistentContext(dir, {
    executablePath: process.env.HEAVE_CHROMIUM || '/usr/bin/chromium', headless: true, args: ARGS, viewport: { width: 1366, height: 900 },
  });
  try {
    const page = ctx.pages()[0] ?? await ctx.newPage();
    await page.goto(`${url}#veh=preset&preset=remus-like&thr=actuator&amin=-40&amax=40&margin=10&z0=0&v0=0&vmax=&by=&legs=${LEGS}`);
    await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
    await page.waitForTimeout(500);
    await page.evaluate(() => {
      window.longTasks = [];
      new PerformanceObserver((list) => window.longTasks.push(...list.getEntries().map((e) => Math.round(e.duration)))).observe({ type: 'longtask' });
      window.heave.editor.latencies.length = 0;
    });
    const p = await page.evaluate(() => {
      const r = document.querySelectorAll('#plots .edit-layer .handle-depth')[50].getBoundingClientRect();
      return { x: r.x + r.width / 2, y: r.y + r.height / 2 };
    });
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let k = 1; k <= 30; k += 1) {
      await page.mouse.move(p.x, p.y + (k % 10) * 4);
      await page.waitForTimeout(25);
    }
    await page.mouse.up();
    await page.waitForFunction(() => !window.heave.editor.planning);
    await page.waitForTimeout(300);
    const { longTasks, latencies } = await page.evaluate(() => ({ longTasks: window.longTasks, latencies: window.heave.editor.latencies }));
    const calibration = await page.evaluate(() => {
      const times = [];
      for (let k = 0; k < 3; k += 1) {
        const a = Float64Array.from({ length: 200000 }, (_, i) => Math.sin(i * 12.9898) * 43758.5453 % 1);
        const t0 = performance.now();
        a.sort();
        times.push(performance.now() - t0);
      }
      return Math.min(...times);
    });
    const sorted = [...latencies].sort((a, b) => a - b);
    return { plans: sorted.length, median: sorted[sorted.length >> 1], max: sorted.at(-1), longTasks, calibration };
  } finally {
    await ctx.close();
    rmSync(dir, { recursive: true, force: true });
  }
}

for (let k = 1; k <= rounds; k += 1) {
  for (const url of args) {
    const r = await drag(url);
    console.log(JSON.stringify({ url, round: k, calibration_ms: Math.round(r.calibration * 10) / 10, plans_drawn: r.plans,
      edit_to_replot_ms: { median: Math.round(r.median), max: Math.round(r.max) }, long_tasks_ms: r.longTasks }));
  }
}
