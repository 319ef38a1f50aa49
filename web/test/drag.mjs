// The 100-leg drag of the editor's timing (test/editor.test.mjs and scripts/bench-editor.mjs): a
// REMUS-like schedule of 100 legs at the default samples, leg 51's depth handle dragged through 30
// pointer moves 25 ms apart, with the page's long tasks observed; and the machine's calibration.
// No test runner and no server here: both callers bring their page.

// The schedule, as the link's legs: depths 5..31 m, dwells 0..2 s.
export const LEGS_100 = Array.from({ length: 100 }, (_, i) => `${5 + (i % 2) * 20 + (i % 7)}:${i % 3}`).join(',');
export const dragUrl = (base) => `${base}#veh=preset&preset=remus-like&thr=actuator&amin=-40&amax=40&margin=10&z0=0&v0=0&vmax=&by=&legs=${LEGS_100}`;

// Drags leg 51 on `page` (opened at dragUrl and planned): { longTasks, latencies, replans }, the long
// tasks' durations and the edit-to-replot times in ms, and the plans the edits asked for.
export async function dragLeg51(page) {
  await page.evaluate(() => {
    window.longTasks = [];
    new PerformanceObserver((list) => window.longTasks.push(...list.getEntries().map((e) => e.duration))).observe({ type: 'longtask' });
    window.heave.editor.latencies.length = 0;
  });
  const b = await page.locator('.handle-depth[data-leg="50"]').boundingBox();
  const p = { x: b.x + b.width / 2, y: b.y + b.height / 2 };
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let k = 1; k <= 30; k += 1) {
    await page.mouse.move(p.x, p.y + (k % 10) * 4);
    await page.waitForTimeout(25);
  }
  await page.mouse.up();
  await page.waitForFunction(() => !window.heave.editor.planning && document.documentElement.dataset.outcome !== undefined);
  await page.waitForTimeout(200);
  return page.evaluate(() => ({
    longTasks: window.longTasks, latencies: window.heave.editor.latencies, replans: window.heave.editor.replans,
  }));
}

// The machine's speed, recorded beside the long tasks: a fixed piece of work (sorting 200 000 doubles,
// about 20 ms estimated on an unloaded core, 80 ms measured on the shared build machine at load 21)
// timed in the page, the best of three.
export function calibrate(page) {
  return page.evaluate(() => {
    const times = [];
    for (let k = 0; k < 3; k += 1) {
      const a = Float64Array.from({ length: 200000 }, (_, i) => Math.sin(i * 12.9898) * 43758.5453 % 1);
      const t0 = performance.now();
      a.sort();
      times.push(performance.now() - t0);
    }
    return Math.min(...times);
  });
}
