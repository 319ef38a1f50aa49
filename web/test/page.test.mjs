// Browser tests of the mission-planning page against a real `heave serve` (HEAVE_URL), in Debian's
// headless Chromium driven by playwright-core. scripts/test_web.sh builds the page, starts the
// service on a free port, runs these and stops it. Every expected number comes from the API itself,
// asked by the test with a request the test writes: the page must show what the service computed.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  BASE, ARTIFACTS, LAPTOP, TABLET, pageErrors, launch, firstPage, apiPost, plan, open, setInputs, cardValue, cardText, sig4, useBrowser,
} from './lib.mjs';

// The request of the test's standard dive: REMUS-like, designed thrust +-30 N, 0 -> 2 m at rest.
const DIVE = { vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 }, start: { depth_m: 0, velocity_m_s: 0 }, target_depth_m: 2, samples: 250 };
async function enterDive(page) {
  await setInputs(page, { vehicle: 'preset', thrust: 'designed', legs: [[2, 0]], fields: { uMin: -30, uMax: 30, z0: 0, v0: 0, maxSpeed: '', arriveBy: '', samples: 250 } });
  await page.selectOption('#preset', 'remus-like');
  // Choosing a preset applies its suggested actuator limits: back to the designed bounds.
  await setInputs(page, { thrust: 'designed', fields: { uMin: -30, uMax: 30 } });
}

let page;
useBrowser(LAPTOP, (p) => { page = p; });

test('a dive planned on the page shows the duration, kind and switch times the API computes', async () => {
  await enterDive(page);
  assert.equal(await plan(page), 'ok');
  const api = await apiPost('/api/v1/plan', DIVE);
  assert.equal(api.status, 200);
  const p = api.body.plan;
  // The page sent exactly the test's request...
  assert.deepEqual(await page.evaluate(() => window.heave.app.results.plan.request), DIVE);
  assert.equal(await page.textContent('#plan-endpoint'), 'POST /api/v1/plan');
  // ...and shows the service's answer: the full value in data-value, 4 significant digits as text.
  assert.equal(await cardValue(page, 'duration'), p.duration_s);
  assert.equal(await cardText(page, 'duration'), `${sig4(p.duration_s)} s`);
  assert.equal(await cardValue(page, 'kind'), p.kind);
  assert.deepEqual(await cardValue(page, 'switches'), p.switch_times_s);
  assert.equal(await cardValue(page, 'peak'), p.peak_speed_m_s);
  assert.equal(await cardValue(page, 'impulse'), p.energy_thrust_impulse_n_s);
  assert.equal(await cardText(page, 'impulse'), `${sig4(p.energy_thrust_impulse_n_s)} N·s`);
  assert.equal(await cardValue(page, 'squared'), p.energy_thrust_squared_n2_s);
  assert.match(await cardText(page, 'squared'), / N²·s$/);
  // The feasibility report, both directions.
  const f = api.body.feasibility;
  const cell = (row, col) => page.getAttribute(`#feas-table tr[data-row="${row}"] td:nth-of-type(${col})`, 'data-value').then(JSON.parse);
  assert.equal(await cell('terminal', 1), f.descent.terminal_speed_m_s);
  assert.equal(await cell('terminal', 2), f.ascent.terminal_speed_m_s);
  assert.equal(await cell('hover', 1), f.hover_thrust_n);
  assert.equal(await cell('net', 2), f.ascent.net_force_n);
  assert.ok(await page.isHidden('#legs-section'), 'a single plan has no leg table');
  // An edit marks the result stale; undoing it does not.
  assert.ok(await page.isHidden('#stale'));
  await page.fill('#z0', '1');
  assert.ok(await page.isVisible('#stale'), 'edited inputs: the result is marked stale');
  await page.fill('#z0', '0');
  assert.ok(await page.isHidden('#stale'));
});

test('every plot has drawn its curve (canvas pixels of the series colour)', async () => {
  const counts = await page.evaluate(() => {
    const hex = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
    const colour = { depth: '#1b5fb4', velocity: '#1d7f3f', acceleration: '#8a3ab9', thrust: '#c2410c' };
    return Object.fromEntries(Object.entries(colour).map(([key, c]) => {
      const canvas = document.querySelector(`.plot[data-key="${key}"] canvas`);
      if (!canvas) return [key, -1];
      const [r, g, b] = hex(c);
      const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (d[i + 3] > 200 && Math.abs(d[i] - r) + Math.abs(d[i + 1] - g) + Math.abs(d[i + 2] - b) < 40) n++;
      }
      return [key, n];
    }));
  });
  for (const [key, n] of Object.entries(counts)) assert.ok(n > 100, `${key} plot: ${n} pixels of its series colour`);
  // Depth is drawn downwards: the start (0 m) is above the arrival (2 m).
  const y = await page.evaluate(() => {
    const u = window.heave.plots.charts[0];
    return [u.valToPos(0, 'y'), u.valToPos(2, 'y')];
  });
  assert.ok(y[0] < y[1], `depth axis inverted: y(0 m) = ${y[0]} px, y(2 m) = ${y[1]} px`);
});

test('minimum thrust above the net buoyancy: the server message next to the thrust field', async () => {
  await enterDive(page);
  await page.fill('#uMin', '8');
  assert.equal(await plan(page), 'problem');
  const api = await apiPost('/api/v1/plan', { ...DIVE, thrust: { min_n: 8, max_n: 30 } });
  assert.equal(api.status, 422);
  const e = api.body.errors.find((x) => x.field === '/thrust/min_n');
  assert.ok(e, 'the API names /thrust/min_n');
  assert.equal(await page.getAttribute('#uMin', 'aria-invalid'), 'true');
  assert.equal(await page.textContent('#uMin-err'), e.message);
  assert.ok(await page.isVisible('#uMin-err'));
  assert.match(await page.getAttribute('#uMin', 'aria-describedby'), /\buMin-err\b/);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'uMin', 'focus moves to the field');
  assert.ok(await page.isHidden('#banner'), 'a field error needs no banner');
  // The last good plan stays on screen, dimmed and marked stale (test/truth.test.mjs checks it further).
  assert.ok(await page.$eval('#panel-plan', (e) => e.classList.contains('failed')), 'the earlier result is dimmed');
  assert.match(await page.textContent('#stale'), /inputs were refused, by the page or the API/);
  assert.match(await page.textContent('#empty'), /Designed min u₁ N/, 'the results area lists the invalid input');
  // Fixed, the error goes.
  await page.fill('#uMin', '-30');
  assert.equal(await plan(page), 'ok');
  assert.equal(await page.locator('[aria-invalid="true"]').count(), 0);
});

test('errors of other fields land next to them: inertia, start velocity, leg dwell, arrive-by, target, actuator', async () => {
  const cases = [
    {
      name: 'inertia', input: 'a', field: '/vehicle/inertia_kg', endpoint: '/api/v1/plan',
      set: { vehicle: 'coefficients', thrust: 'designed', legs: [[2, 0]], fields: { a: 0.5, b: 131, n: 7, uMin: -30, uMax: 30 } },
      body: { ...DIVE, vehicle: { inertia_kg: 0.5, drag_kg_per_m: 131, net_buoyancy_n: 7 } },
    },
    {
      name: 'start velocity', input: 'v0', field: '/start/velocity_m_s', endpoint: '/api/v1/plan',
      set: { vehicle: 'coefficients', fields: { a: 65.979, v0: 99 } },
      body: { ...DIVE, vehicle: { inertia_kg: 65.979, drag_kg_per_m: 131, net_buoyancy_n: 7 }, start: { depth_m: 0, velocity_m_s: 99 } },
    },
    {
      name: 'dwell of leg 3', input: 'leg-2-dwell', field: '/legs/2/dwell_s', endpoint: '/api/v1/schedule',
      set: { fields: { v0: 0 }, legs: [[5, 10], [2, 0], [8, 2e7]] },
      body: { vehicle: { inertia_kg: 65.979, drag_kg_per_m: 131, net_buoyancy_n: 7 }, thrust: DIVE.thrust, start: DIVE.start,
        legs: [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 2, dwell_s: 0 }, { target_depth_m: 8, dwell_s: 2e7 }], samples: 250 },
    },
    {
      name: 'arrive-by shorter than the minimum time', input: 'arriveBy', field: '/arrive_by_s', endpoint: '/api/v1/plan',
      set: { legs: [[2, 0]], fields: { arriveBy: 1 } },
      body: { ...DIVE, vehicle: { inertia_kg: 65.979, drag_kg_per_m: 131, net_buoyancy_n: 7 }, arrive_by_s: 1 },
    },
    {
      name: 'target depth of the single leg (the request has /target_depth_m)', input: 'leg-0-depth', field: '/target_depth_m', endpoint: '/api/v1/plan',
      set: { legs: [[30000, 0]], fields: { arriveBy: '' } },
      body: { ...DIVE, vehicle: { inertia_kg: 65.979, drag_kg_per_m: 131, net_buoyancy_n: 7 }, target_depth_m: 30000 },
    },
    {
      name: 'actuator minimum above the net buoyancy', input: 'actMin', field: '/thrust/actuator_min_n', endpoint: '/api/v1/plan',
      set: { vehicle: 'preset', thrust: 'actuator', legs: [[2, 0]], fields: { actMin: 8, actMax: 40, margin: 0 } },
      body: { ...DIVE, thrust: { actuator_min_n: 8, actuator_max_n: 40, margin_n: 0 } },
    },
  ];
  for (const c of cases) {
    await setInputs(page, c.set);
    assert.equal(await plan(page), 'problem', c.name);
    const api = await apiPost(c.endpoint, c.body);
    const e = api.body.errors?.find((x) => x.field === c.field);
    assert.ok(e, `${c.name}: the API names ${c.field} (got ${JSON.stringify(api.body)})`);
    assert.equal(await page.getAttribute(`#${c.input}`, 'aria-invalid'), 'true', c.name);
    assert.equal(await page.textContent(`#${c.input}-err`), e.message, c.name);
    assert.equal(await page.locator('[aria-invalid="true"]').count(), 1, `${c.name}: only that field is marked`);
  }
});

test('a problem without a field, or with one the form has not, shows in the banner', async () => {
  await enterDive(page);
  const problem = { type: 'urn:heave:problem:internal-error', title: 'Internal error', status: 500, detail: 'the server failed on this request', errors: [] };
  await page.route('**/api/v1/plan', (route) => route.fulfill({ status: 500, contentType: 'application/problem+json', body: JSON.stringify(problem) }));
  try {
    assert.equal(await plan(page), 'problem');
    assert.ok(await page.isVisible('#banner'));
    const text = await page.textContent('#banner');
    assert.ok(text.includes('Internal error') && text.includes('the server failed on this request'), text);
    assert.equal(await page.locator('[aria-invalid="true"]').count(), 0);
    await page.unroute('**/api/v1/plan');
    await page.route('**/api/v1/plan', (route) => route.fulfill({ status: 422, contentType: 'application/problem+json',
      body: JSON.stringify({ ...problem, status: 422, title: 'The request has invalid values', errors: [{ field: '/colour', message: 'is not a known field', code: 'unknown_field' }] }) }));
    assert.equal(await plan(page), 'problem');
    assert.match(await page.textContent('#banner'), /\/colour: is not a known field/);
  } finally {
    await page.unroute('**/api/v1/plan');
  }
  assert.equal(await plan(page), 'ok');
  assert.ok(await page.isHidden('#banner'), 'the banner goes with the next good answer');
});

test('CSV export: a header with units and one row per sample, equal to the API samples; JSON export is the response', async () => {
  await enterDive(page);
  assert.equal(await plan(page), 'ok');
  const api = (await apiPost('/api/v1/plan', DIVE)).body;
  const [csvDownload] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  assert.match(csvDownload.suggestedFilename(), /\.csv$/);
  const lines = readFileSync(await csvDownload.path(), 'utf8').trimEnd().split('\n');
  assert.equal(lines[0], 'time [s],depth [m],velocity [m/s],acceleration [m/s^2],thrust [N]');
  assert.equal(lines.length - 1, DIVE.samples);
  assert.equal(api.samples.count, DIVE.samples);
  const cols = ['time_s', 'depth_m', 'velocity_m_s', 'acceleration_m_s2', 'thrust_n'];
  lines.slice(1).forEach((line, i) => {
    const cells = line.split(',').map(Number);
    assert.equal(cells.length, cols.length, `row ${i + 1}`);
    cols.forEach((c, j) => assert.equal(cells[j], api.samples[c][i], `row ${i + 1} ${c}`));
  });
  const [jsonDownload] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  assert.deepEqual(JSON.parse(readFileSync(await jsonDownload.path(), 'utf8')), api);
});

const KEPT = {
  vehicle: 'coefficients', thrust: 'designed', legs: [[25, 0]],
  fields: { a: 150, b: 120, n: 10, uMin: -70, uMax: 110, z0: 3, v0: 0.2, maxSpeed: 0.5, arriveBy: '', samples: 321 },
};
async function assertKept(p, label) {
  for (const [id, v] of Object.entries(KEPT.fields)) assert.equal(await p.inputValue(`#${id}`), String(v), `${label}: #${id}`);
  assert.ok(await p.isChecked('#vm-coef'), `${label}: vehicle given as coefficients`);
  assert.ok(await p.isChecked('#tm-des'), `${label}: designed thrust bounds`);
  assert.equal(await p.inputValue('#leg-0-depth'), '25', `${label}: leg target`);
}

let shared = null; // { url, duration }
test('inputs are kept across a reload and a visit without the link (localStorage)', async () => {
  await setInputs(page, KEPT);
  assert.equal(await plan(page), 'ok');
  const duration = await cardValue(page, 'duration');
  shared = { url: page.url(), duration };
  await page.reload();
  await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
  await assertKept(page, 'after reload');
  await open(page, BASE); // no hash: only localStorage can have kept them
  assert.equal(await page.evaluate(() => window.heave.restoredFrom), 'storage');
  await assertKept(page, 'from localStorage');
  assert.equal(await cardValue(page, 'duration'), duration, 'and planned again on load');
});

test('the shareable URL restores the inputs in a fresh browser profile', async () => {
  assert.ok(shared, 'needs the previous test');
  assert.match(shared.url, /#.*legs=/);
  const other = await launch();
  try {
    const p = await firstPage(other);
    await open(p, shared.url);
    assert.equal(await p.evaluate(() => window.heave.restoredFrom), 'link');
    await assertKept(p, 'from the link');
    assert.equal(await cardValue(p, 'duration'), shared.duration);
  } finally {
    await other.close();
  }
});

// Regression: a link pasted into an open tab showing a preset replaced the link's coefficients with the
// preset's numbers (65.979, 131, 7) and planned those.
test('a shared link pasted into an open tab plans the vehicle of the link', async () => {
  assert.ok(shared, 'needs the test before the previous one');
  await enterDive(page);
  assert.equal(await plan(page), 'ok');
  const hash = new URL(shared.url).hash;
  assert.equal(await plan(page, () => page.evaluate((h) => { location.hash = h; }, hash)), 'ok');
  await assertKept(page, 'after the hash changed');
  assert.equal(await cardValue(page, 'duration'), shared.duration);
});

test('a multi-leg schedule goes to /schedule and shows the per-leg table the API computes', async () => {
  await enterDive(page);
  await setInputs(page, { legs: [[12, 20], [4, 5], [9, 0]], fields: { maxSpeed: 0.35 } });
  assert.ok(await page.isDisabled('#arriveBy'), 'arrive-by is for a single leg');
  assert.equal(await plan(page), 'ok');
  assert.equal(await page.textContent('#plan-endpoint'), 'POST /api/v1/schedule');
  const body = { vehicle: DIVE.vehicle, thrust: DIVE.thrust, start: DIVE.start, max_speed_m_s: 0.35, samples: 250,
    legs: [{ target_depth_m: 12, dwell_s: 20 }, { target_depth_m: 4, dwell_s: 5 }, { target_depth_m: 9, dwell_s: 0 }] };
  assert.deepEqual(await page.evaluate(() => window.heave.app.results.plan.request), body);
  const api = (await apiPost('/api/v1/schedule', body)).body;
  assert.ok(await page.isVisible('#legs-section'));
  const rows = page.locator('#legs-table tbody tr');
  assert.equal(await rows.count(), 3);
  for (let i = 0; i < 3; i++) {
    const arrival = JSON.parse(await rows.nth(i).locator('td[data-col="arrival"]').getAttribute('data-value'));
    assert.equal(arrival, api.schedule.legs[i].arrival_s, `leg ${i + 1} arrival`);
    const leg = api.schedule.legs[i];
    assert.equal(JSON.parse(await rows.nth(i).locator('td[data-col="kind"]').getAttribute('data-value')), leg.plan.kind);
    assert.deepEqual(JSON.parse(await rows.nth(i).locator('td[data-col="switches"]').getAttribute('data-value')),
      leg.plan.switch_times_s.map((t) => leg.start_s + t), `leg ${i + 1} switch times, from the schedule start`);
    assert.equal(await rows.nth(i).locator('td[data-col="kind"]').textContent(), {
      accelerate_brake: 'accelerate → brake', accelerate_cruise_brake: 'accelerate → cruise → brake', at_target: 'at target (hover)',
    }[api.schedule.legs[i].plan.kind]);
  }
  assert.equal(await cardValue(page, 'duration'), api.schedule.duration_s);
  assert.equal(await cardValue(page, 'impulse'), api.schedule.energy_thrust_impulse_n_s);
});

test('plots are linked: zooming one zooms all, the cursor moves in all, double-click resets', async () => {
  const scales = () => page.evaluate(() => window.heave.plots.charts.map((u) => [u.scales.x.min, u.scales.x.max]));
  const full = await scales();
  assert.equal(full.length, 4);
  const box = await page.locator('.plot[data-key="depth"] .u-over').boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * 0.2, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.45, y, { steps: 5 });
  await page.mouse.up();
  const zoomed = await scales();
  for (const s of zoomed) assert.deepEqual(s, zoomed[0], 'all plots show the same time range');
  assert.ok(zoomed[0][0] > full[0][0] && zoomed[0][1] < full[0][1], `zoomed in: ${zoomed[0]} within ${full[0]}`);
  // The cursor over the thrust plot shows the same sample in every plot.
  const tb = await page.locator('.plot[data-key="thrust"] .u-over').boundingBox();
  await page.mouse.move(tb.x + tb.width * 0.5, tb.y + tb.height / 2);
  const idx = await page.evaluate(() => window.heave.plots.charts.map((u) => u.cursor.idx));
  assert.ok(idx[3] !== null && idx.every((i) => i === idx[3]), `cursor indices ${idx}`);
  await page.dblclick('.plot[data-key="velocity"] .u-over');
  assert.deepEqual(await scales(), full, 'double-click resets every plot');
});

test('keyboard and labels: every input is labelled, groups have legends, Enter plans', async () => {
  const unlabelled = await page.evaluate(() => [...document.querySelectorAll('#mission input, #mission select')]
    .filter((e) => ![...(e.labels ?? [])].some((l) => l.textContent.trim() !== '')).map((e) => e.id || e.name));
  assert.deepEqual(unlabelled, []);
  const groups = await page.evaluate(() => [...document.querySelectorAll('#mission fieldset')].map((f) => f.querySelector(':scope > legend')?.textContent.trim() ?? ''));
  assert.ok(groups.length >= 7 && groups.every((t) => t !== ''), JSON.stringify(groups));
  await enterDive(page);
  await page.focus('#leg-0-depth');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('3.5');
  assert.equal(await plan(page, () => page.keyboard.press('Enter')), 'ok');
  assert.equal(await page.evaluate(() => window.heave.app.results.plan.request.target_depth_m), 3.5);
  // The Plan button is reachable with Tab from the last form field (the simulation groups' last).
  await page.evaluate(() => {
    const last = [...document.querySelectorAll('#mission input:not(:disabled), #mission select:not(:disabled)')].pop();
    last.closest('details').open = true;
    last.focus();
  });
  let reached = false;
  for (let i = 0; i < 3 && !reached; i++) {
    await page.keyboard.press('Tab');
    reached = await page.evaluate(() => document.activeElement.id === 'plan');
  }
  assert.ok(reached, 'Tab reaches the Plan button');
});

test('screenshots (laptop, tablet) and the load time, navigation to first plot drawn', async (t) => {
  const shots = join(ARTIFACTS, 'screenshots');
  mkdirSync(shots, { recursive: true });
  const url = `${BASE}#veh=preset&preset=remus-like&thr=actuator&amin=-40&amax=40&margin=10&z0=0&v0=0&vmax=0.35&by=&samples=600&legs=20:30,5:20,12:0`;
  const loads = [];
  for (let i = 0; i < 5; i++) {
    const c = await launch(LAPTOP);
    try {
      const p = await firstPage(c);
      await open(p, url);
      await p.waitForSelector('.plot[data-key="thrust"][data-drawn]');
      loads.push(await p.evaluate(() => {
        const nav = performance.getEntriesByType('navigation')[0];
        return {
          firstPlotMs: performance.getEntriesByName('heave:first-plot')[0].startTime,
          domContentLoadedMs: nav.domContentLoadedEventEnd,
          loadMs: nav.loadEventEnd,
          resources: performance.getEntriesByType('resource').length,
        };
      }));
      if (i === 0) {
        await p.waitForTimeout(200);
        await p.screenshot({ path: join(shots, 'main-1366x768.png') });
        await p.screenshot({ path: join(shots, 'main-1366x768-full.png'), fullPage: true });
      }
    } finally {
      await c.close();
    }
  }
  const tablet = await launch(TABLET);
  try {
    const p = await firstPage(tablet);
    await open(p, url);
    await p.waitForSelector('.plot[data-key="thrust"][data-drawn]');
    await p.waitForTimeout(200);
    await p.screenshot({ path: join(shots, 'tablet-768x1024.png'), fullPage: true });
    // Readable on a tablet: nothing wider than the screen.
    assert.ok(await p.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth), 'no horizontal scrolling at 768 px');
  } finally {
    await tablet.close();
  }
  const sorted = loads.map((l) => l.firstPlotMs).sort((a, b) => a - b);
  const summary = { url, runs: loads, medianFirstPlotMs: sorted[Math.floor(sorted.length / 2)], minFirstPlotMs: sorted[0], maxFirstPlotMs: sorted[sorted.length - 1] };
  writeFileSync(join(ARTIFACTS, 'web-timing.json'), `${JSON.stringify(summary, null, 2)}\n`);
  t.diagnostic(`navigation -> first plot drawn, cold profile, 5 loads: median ${summary.medianFirstPlotMs.toFixed(0)} ms (min ${summary.minFirstPlotMs.toFixed(0)}, max ${summary.maxFirstPlotMs.toFixed(0)})`);
  console.log(`heave web: first plot drawn ${sorted.map((x) => x.toFixed(0)).join(', ')} ms after navigation (cold profiles); screenshots in ${shots}`);
});

test('no uncaught errors in any page', () => {
  assert.deepEqual(pageErrors, []);
});
