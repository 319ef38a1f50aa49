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
import { dragUrl, dragLeg51, calibrate } from '../test/drag.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--rounds');
const rounds = at >= 0 ? Number(args.splice(at, 2)[1]) : 3;
if (args.length === 0 || !(rounds >= 1)) {
  console.error('usage: node scripts/bench-editor.mjs [--rounds N] URL [URL...]');
  process.exit(2);
}
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
async function drag(url) {
  const dir = mkdtempSync(join(tmpdir(), 'heave-bench-'));
  const ctx = await chromium.launchPersistentContext(dir, {
    executablePath: process.env.HEAVE_CHROMIUM || '/usr/bin/chromium', headless: true, args: ARGS, viewport: { width: 1366, height: 900 },
  });
  try {
    const page = ctx.pages()[0] ?? await ctx.newPage();
    await page.goto(dragUrl(url));
    await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
    await page.waitForTimeout(500);
    const { longTasks, latencies } = await dragLeg51(page);
    const calibration = await calibrate(page);
    const sorted = [...latencies].sort((a, b) => a - b);
    return { plans: sorted.length, median: sorted[sorted.length >> 1], max: sorted.at(-1), longTasks: longTasks.map(Math.round), calibration };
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
