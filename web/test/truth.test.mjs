// Browser tests that the page shows the mission on screen and nothing else: every action sends
// exactly the inputs the form shows enabled and filled in (read from the page's DOM, not from the
// page's own table of fields), typed numbers are read as typed or refused at the field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pageErrors, launch, firstPage, plan, open, setInputs, sig4, useBrowser, LAPTOP, setSimInputs, ARTIFACTS } from './lib.mjs';
import { REQUEST_FIELDS } from '../src/js/fields.js';

let page;
useBrowser(LAPTOP, (p) => { page = p; });

const act = (id) => plan(page, () => page.click(`#${id}`));

// A simulation input by id, its collapsed group opened first.
const setSimField = (id, v) => setSimInputs(page, { [id]: v });

// Which inputs an action reads, by the group they are in: Plan the mission and its output; the
// simulations also the closed-loop groups (Compare and Simulate not the Monte-Carlo group, Compare
// not the speed limit and arrive-by, which it says it does not apply, Monte-Carlo not the true
// vehicle, which it draws).
const READS = {
  plan: (p) => !/^\/(controller|reference|truth|actuator|disturbance|sensor|estimator|simulation|metrics|series_points|monte_carlo)\b/.test(p),
  simulate: (p) => !/^\/(samples|monte_carlo)\b/.test(p),
  compare: (p) => !/^\/(samples|monte_carlo|max_speed_m_s|arrive_by_s|reference)\b/.test(p),
  montecarlo: (p) => !/^\/(samples|truth|series_points)\b/.test(p),
};

// The enabled, visible inputs with a value: pointer -> value (numbers as typed, checkboxes true/false).
function shownInputs() {
  return page.evaluate(() => {
    const out = {};
    for (const e of document.querySelectorAll('#mission [data-pointer]')) {
      if (!['INPUT', 'SELECT'].includes(e.tagName) || e.disabled || e.closest('[hidden]')) continue;
      if (e.type === 'checkbox') out[e.dataset.pointer] = e.checked;
      else if (e.value.trim() !== '') out[e.dataset.pointer] = e.tagName === 'SELECT' ? e.value : Number(e.value);
    }
    return out;
  });
}

// The leaves of a request: pointer -> value.
function leaves(o, prefix = '', out = {}) {
  for (const [k, v] of Object.entries(o)) {
    if (v && typeof v === 'object') leaves(v, `${prefix}/${k}`, out);
    else out[`${prefix}/${k}`] = v;
  }
  return out;
}

async function checkAction(action, legs) {
  assert.equal(await act(action), 'ok', `${action} with ${legs} legs`);
  const request = await page.evaluate((id) => window.heave.app.results[id].request, action);
  const sent = leaves(request);
  const shown = await shownInputs();
  // A single leg's target goes to /target_depth_m; choices left at the API's default may be left out;
  // the true vehicle is derived from % errors (its presence is checked, not its value).
  const expected = {};
  for (const [p, v] of Object.entries(shown)) {
    if (!READS[action](p)) continue;
    const q = legs === 1 && p === '/legs/0/target_depth_m' ? '/target_depth_m' : p;
    expected[q] = v;
  }
  for (const [p, v] of Object.entries(expected)) {
    if (p.startsWith('/truth/')) continue;
    if (p === '/reference' && v === 'time_optimal') continue; // the default reference is left out
    if (p === '/objective' && v === 'time') continue; // the default objective is left out
    if (p === '/simulation/sync_to_reference' && v === false) continue; // sent only when on
    const want = /^\/monte_carlo\/spread\/(inertia|drag)_fraction$/.test(p) ? v / 100 : v;
    assert.equal(sent[p], want, `${action}: ${p} is shown as ${v}, sent as ${sent[p]}`);
  }
  for (const p of Object.keys(sent)) {
    if (p.startsWith('/truth/')) continue;
    if (p === '/vehicle/preset' || p === '/controller/kind') continue; // shown as the select's value too
    assert.ok(p in expected, `${action}: sends ${p} = ${sent[p]}, which the form does not show for it`);
  }
}

test('every action sends exactly the inputs the form shows, for one leg and for several', async () => {
  await setInputs(page, { legs: [[5, 0]], fields: { maxSpeed: '0.8', arriveBy: '40' } });
  for (const action of ['plan', 'simulate', 'montecarlo']) await checkAction(action, 1);
  await page.fill('#maxSpeed', '');
  await checkAction('compare', 1);
  // Compare says what it does not apply.
  await page.fill('#maxSpeed', '0.8');
  await checkAction('compare', 1);
  assert.match(await page.textContent('#compare-unsent'), /speed limit.*arrive-by|arrive-by.*speed limit/s);
  await page.fill('#arriveBy', '');
  await setInputs(page, { legs: [[5, 10], [12, 0], [3, 5]] });
  for (const action of ['plan', 'simulate', 'montecarlo']) await checkAction(action, 3);
  const mc = await page.evaluate(() => window.heave.app.results.montecarlo.request);
  assert.deepEqual(mc.legs, [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 12, dwell_s: 0 }, { target_depth_m: 3, dwell_s: 5 }]);
  assert.equal(mc.target_depth_m, undefined, 'Monte-Carlo of a schedule flies its legs, not leg 1');
  assert.equal(mc.arrive_by_s, undefined);
});

// The three-leg schedule of the issue: a 0.3 m hop whose brake (0.51 s) and acceleration (1.2 s)
// are shorter than the 1.55 s spacing of 30 samples over 45 s.
const HOP = { legs: [[10, 5], [10.3, 0], [4, 0]], fields: { z0: 0, v0: 0, samples: 30, maxSpeed: '' } };

test('plans are drawn exactly: every phase end is a point of every plotted series, thrust a step function', async () => {
  await page.click('label[for="vm-preset"]');
  await page.selectOption('#preset', 'remus-like');
  await setInputs(page, { thrust: 'actuator', fields: { actMin: -40, actMax: 40, margin: 10 } });
  await setInputs(page, HOP);
  assert.equal(await plan(page), 'ok');
  const { phases, feasibility, data } = await page.evaluate(() => {
    const { app, plots } = window.heave;
    const r = app.results.plan.response;
    const legs = r.schedule.legs;
    return {
      phases: legs.flatMap((l) => l.plan.phases.map((p) => ({ ...p, start_s: p.start_s + l.start_s, end_s: p.end_s + l.start_s }))),
      feasibility: r.feasibility,
      data: Object.fromEntries(plots.charts.map((u, i) => [['depth', 'velocity', 'acceleration', 'thrust'][i], [u.data[0], u.data[1]]])),
    };
  });
  const short = phases.filter((p) => p.end_s - p.start_s < 1.5486);
  assert.ok(short.length >= 2, `phases shorter than the sample spacing: ${short.map((p) => p.kind)}`);
  // The model's acceleration at a state, from its own coefficients (the REMUS-like preset: a, b, N).
  const vehicles = await (await fetch(new URL('/api/v1/vehicles', page.url()))).json();
  const m = vehicles.vehicles.find((v) => v.id === 'remus-like').vehicle;
  const accel = (u, v) => (u - m.net_buoyancy_n - m.drag_kg_per_m * v * Math.abs(v)) / m.inertia_kg;
  const near = (x, y, tol) => Math.abs(x - y) <= tol;
  const valuesAt = (key, t) => data[key][0].flatMap((x, i) => (x === t ? [data[key][1][i]] : []));
  for (const p of phases) {
    for (const [t, z, v] of [[p.start_s, p.start_depth_m, p.start_velocity_m_s], [p.end_s, p.end_depth_m, p.end_velocity_m_s]]) {
      assert.ok(valuesAt('depth', t).some((y) => near(y, z, 1e-12)), `depth at ${p.kind} ${t} s: ${valuesAt('depth', t)} (API ${z})`);
      assert.ok(valuesAt('velocity', t).some((y) => near(y, v, 1e-12)), `velocity at ${t} s`);
    }
    // Thrust: the phase's value at its start and at its end (the step's two corners).
    assert.ok(valuesAt('thrust', p.start_s).includes(p.thrust_n), `thrust ${p.thrust_n} N at the start of ${p.kind} (${p.start_s} s)`);
    assert.ok(valuesAt('thrust', p.end_s).includes(p.thrust_n), `thrust ${p.thrust_n} N at the end of ${p.kind}`);
    assert.ok(valuesAt('acceleration', p.start_s).some((y) => near(y, accel(p.thrust_n, p.start_velocity_m_s), 1e-9)), `acceleration at the start of ${p.kind}`);
    assert.ok(valuesAt('acceleration', p.end_s).some((y) => near(y, accel(p.thrust_n, p.end_velocity_m_s), 1e-9)), `acceleration at the end of ${p.kind}`);
  }
  // Between two consecutive points the thrust is constant or jumps in place (a step, never a ramp).
  const [tx, ty] = data.thrust;
  for (let i = 1; i < tx.length; i++) assert.ok(ty[i] === ty[i - 1] || tx[i] === tx[i - 1], `thrust ramps between ${tx[i - 1]} and ${tx[i]} s`);
  assert.ok(feasibility.hover_thrust_n === m.net_buoyancy_n);
});

test('typed numbers: a decimal comma is refused at the field, 1e3 and spaces read as typed, an empty start shows its default', async () => {
  await page.fill('#maxSpeed', '');
  await setInputs(page, { legs: [[5, 0]] });
  await page.fill('#leg-0-depth', '2,5');
  assert.equal(await plan(page), 'problem');
  assert.equal(await page.getAttribute('#leg-0-depth', 'aria-invalid'), 'true');
  assert.match(await page.textContent('#leg-0-depth-err'), /comma.*2\.5/);
  assert.ok(await page.isVisible('#leg-0-depth-err'));
  assert.equal(await page.evaluate(() => document.activeElement.id), 'leg-0-depth');
  await page.fill('#leg-0-depth', ' 1e1 ');
  await page.fill('#z0', '');
  assert.equal(await plan(page), 'ok');
  const req = await page.evaluate(() => window.heave.app.results.plan.request);
  assert.equal(req.target_depth_m, 10);
  assert.equal(req.start.depth_m, undefined, 'an empty start depth is left out...');
  assert.equal(await page.getAttribute('#z0', 'placeholder'), '0', '...and its input shows the 0 m the API then uses');
  await page.fill('#z0', '0x10');
  assert.equal(await plan(page), 'problem');
  assert.equal(await page.textContent('#z0-err'), 'is not a number');
  await page.fill('#z0', '0');
});

test('the defaults simulate with the guarantee holding', async () => {
  const ctx2 = await launch();
  const p = await firstPage(ctx2);
  await open(p);
  assert.equal(await plan(p, () => p.click('#simulate')), 'ok');
  const sm = await p.evaluate(() => window.heave.app.results.simulate.response.sliding_mode);
  assert.equal(sm.guarantee_applies, true, JSON.stringify(sm));
  assert.deepEqual(sm.advice, []);
  assert.ok(await p.isHidden('#simulate-advice'));
  await ctx2.close();
});

test('guarantee advice: the failed condition in words with its number, and Apply makes it hold', async () => {
  await page.click('#tab-plan');
  await setSimField('estKind', 'observer');
  await setSimField('simSync', false);
  assert.equal(await act('simulate'), 'ok');
  let sm = await page.evaluate(() => window.heave.app.results.simulate.response.sliding_mode);
  assert.equal(sm.guarantee_applies, false);
  const shown = await page.$$eval('#simulate-advice li', (lis) => lis.map((li) => li.textContent));
  assert.equal(shown.length, sm.advice.length);
  for (const [i, a] of sm.advice.entries()) assert.ok(shown[i].includes(a.message), `${shown[i]} shows "${a.message}"`);
  assert.ok(shown.some((t) => /true velocity/.test(t)));
  const rate = sm.advice.find((a) => a.changes.some((c) => c.field === '/simulation/controller_rate_hz'));
  assert.ok(rate && /at least \d+ Hz/.test(rate.message), JSON.stringify(sm.advice));
  // Apply each condition's first item: the form takes the values, Simulate runs again.
  for (const cond of ['sensing_exact', 'sampling_fast_enough']) {
    const i = sm.advice.findIndex((a) => a.condition === cond);
    assert.ok(i >= 0, cond);
    const changes = sm.advice[i].changes;
    assert.equal(await plan(page, () => page.click(`#simulate-advice li[data-index="${i}"] .apply-advice`)), 'ok');
    sm = await page.evaluate(() => window.heave.app.results.simulate.response.sliding_mode);
    assert.equal(sm[cond], true, `${cond} holds after Apply`);
    const req = await page.evaluate(() => window.heave.app.results.simulate.request);
    for (const c of changes) {
      const got = c.field.split('/').slice(1).reduce((o, t) => o?.[t], req);
      assert.equal(got, c.value, `the request carries ${c.field} = ${c.value}`);
    }
  }
  // What remains (the thrust margin of this mission) is applied in turn: then the guarantee holds.
  for (let k = 0; k < 4 && sm.advice.length > 0; k++) {
    assert.equal(await plan(page, () => page.click('#simulate-advice li[data-index="0"] .apply-advice')), 'ok');
    sm = await page.evaluate(() => window.heave.app.results.simulate.response.sliding_mode);
  }
  assert.equal(sm.guarantee_applies, true, JSON.stringify(sm));
  assert.ok(await page.isHidden('#simulate-advice'));
});

test('a failed request keeps the last good result, dimmed and stale; a long error reads across the form; the busy state shows', async () => {
  await page.click('#tab-plan');
  await setInputs(page, { legs: [[5, 0]], fields: { maxSpeed: '' } });
  assert.equal(await plan(page), 'ok');
  const duration = await page.evaluate(() => window.heave.app.results.plan.response.plan.duration_s);
  await page.fill('#actMin', '8');
  assert.equal(await plan(page), 'problem');
  assert.ok(await page.isVisible('#panel-plan'), 'the last good result is still shown');
  assert.ok(await page.$eval('#panel-plan', (e) => e.classList.contains('failed')));
  assert.ok(await page.isVisible('#stale'));
  assert.match(await page.textContent('#stale'), /inputs were refused, by the page or the API/);
  // Dimmed: the curves faded, the cards and tables greyed, the text still readable (the axe check).
  const dim = await page.evaluate(() => ({
    canvas: Number(getComputedStyle(document.querySelector('#plots canvas')).opacity),
    filter: getComputedStyle(document.getElementById('summary')).filter,
    outline: getComputedStyle(document.getElementById('summary')).outlineStyle,
  }));
  assert.ok(dim.canvas < 0.6, `curves faded: opacity ${dim.canvas}`);
  assert.match(dim.filter, /grayscale\(1\)/);
  assert.equal(dim.outline, 'dashed');
  assert.equal(JSON.parse(await page.getAttribute('[data-card="duration"] .card-value', 'data-value')), duration);
  // The server's message (about 90 characters, at the margin the defaults' 23 N no longer fits): as
  // wide as the form, 3 lines at most.
  const box = await page.$eval('#margin-err', (e) => ({ w: e.getBoundingClientRect().width, h: e.getBoundingClientRect().height, lh: parseFloat(getComputedStyle(e).lineHeight), text: e.textContent }));
  assert.ok(box.text.length > 40, box.text);
  assert.ok(box.w > 250 && box.h <= 3.2 * box.lh, `error box ${box.w} x ${box.h} px for "${box.text}"`);
  await page.fill('#actMin', '-40');
  // A slow answer: the busy note names the request, the button is marked, the old result stays until the new one.
  await page.route('**/api/v1/plan', async (route) => { await new Promise((r) => setTimeout(r, 700)); await route.continue(); });
  await page.click('#plan');
  await page.waitForSelector('#busy:not([hidden])');
  assert.match(await page.textContent('#busy'), /Planning… POST \/api\/v1\/plan/);
  assert.equal(await page.getAttribute('#plan', 'aria-busy'), 'true');
  await page.waitForSelector('#busy', { state: 'hidden' });
  await page.unroute('**/api/v1/plan');
  assert.ok(!(await page.$eval('#panel-plan', (e) => e.classList.contains('failed'))), 'a good answer is current again');
  assert.ok(await page.isHidden('#stale'));
});

test('the surface is drawn on the depth plot; a target above it is warned of in the plot, the panel and the legs table', async () => {
  await page.click('#tab-plan');
  await setInputs(page, { legs: [[5, 0]], fields: { z0: 0, maxSpeed: '', arriveBy: '' } });
  assert.equal(await plan(page), 'ok');
  // The surface line: a row of its colour (#0e7490) at y(0 m) in the depth plot.
  const surfacePixels = () => page.evaluate(() => {
    const u = window.heave.plots.charts[0];
    const y = Math.round((u.valToPos(0, 'y', true)));
    const d = u.ctx.getImageData(0, Math.max(0, y - 1), u.ctx.canvas.width, 3).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 150 && Math.abs(d[i] - 0x0e) + Math.abs(d[i + 1] - 0x74) + Math.abs(d[i + 2] - 0x90) < 60) n++;
    return n;
  });
  assert.ok(await surfacePixels() > 100, 'the surface line is drawn');
  assert.ok(await page.isHidden('#plan-warnings'));
  await setInputs(page, { legs: [[5, 0], [-3, 0]] });
  assert.equal(await plan(page), 'ok');
  assert.match(await page.textContent('#plan-warnings'), /Above the surface.*leg 2 \(-3 m\)/);
  assert.match(await page.textContent('#legs-table tr[data-leg="1"]'), /above the surface/);
  assert.ok(await surfacePixels() > 100);
  await setInputs(page, { legs: [[5, 0]] });
});

test('numbers on screen are formatted: no long digit strings, no round-off shown as a value', async () => {
  await page.click('#tab-plan');
  await setInputs(page, { legs: [[10, 5], [10.3, 0], [4, 0]], fields: { maxSpeed: '' } });
  assert.equal(await plan(page), 'ok');
  for (const action of ['plan', 'simulate']) {
    if (action !== 'plan') assert.equal(await act(action), 'ok');
    // Hover the middle of each plot, so the live legends show values too.
    for (const box of await page.$$(`#${action === 'plan' ? '' : `${action}-`}plots .u-over`)) {
      const b = await box.boundingBox();
      await page.mouse.move(b.x + b.width * 0.62, b.y + b.height / 2);
    }
    const bad = await page.evaluate((id) => {
      const root = document.getElementById(`panel-${id}`);
      const out = [];
      // More than 6 significant digits (0.003639 has 4), or an exponent of round-off (e-10 and below).
      const long = (t) => /e-(1\d|[2-9]\d)\b/.test(t)
        || (t.match(/\d+(?:\.\d+)?/g) ?? []).some((x) => x.replace('.', '').replace(/^0+/, '').length > 6);
      const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        if (n.parentElement.closest('pre, [hidden]')) continue;
        const t = n.textContent;
        if (long(t)) out.push(t.trim());
      }
      // The axis tick labels are drawn on canvas: uPlot keeps their text in the axis splits' values.
      for (const u of (id === 'plan' ? window.heave.plots : window.heave.groups[id]).charts) {
        for (const ax of u.axes) for (const v of ax._values ?? []) if (long(String(v))) out.push(`axis ${v}`);
      }
      return out;
    }, action);
    assert.deepEqual(bad, [], `${action}: numbers printed unformatted`);
  }
  await setInputs(page, { legs: [[5, 0]] });
});

// The depth plot's y values at the API's own sample times, and its axis labels.
const depthPlot = (group) => page.evaluate((g) => {
  const u = (g === 'plan' ? window.heave.plots : window.heave.groups[g]).charts[0];
  return { x: u.data[0], y: u.data[1], ylabel: u.axes[1].label, xlabel: u.axes[0].label, xticks: u.axes[0]._values };
}, group);

test('units: in feet and mm:ss the plots and the simulation panels show them; the API stays SI', async () => {
  await page.click('#tab-plan');
  await setInputs(page, { legs: [[10, 0]], fields: { z0: 0, maxSpeed: '', arriveBy: '' } });
  assert.equal(await plan(page), 'ok');
  const metres = await depthPlot('plan');
  assert.match(metres.ylabel, /\(m\)/);
  assert.match(metres.xlabel, /\(s\)/);
  await page.selectOption('#depthUnit', 'ft');
  await page.selectOption('#timeUnit', 'mmss');
  assert.equal(await plan(page), 'ok');
  const res = await page.evaluate(() => window.heave.app.results.plan);
  assert.ok(Math.abs((res.request.target_depth_m ?? res.request.legs?.[0]?.target_depth_m) - 10) < 1e-8, 'the request is in metres');
  const feet = await depthPlot('plan');
  assert.match(feet.ylabel, /\(ft\)/);
  assert.match(feet.xlabel, /mm:ss/);
  assert.ok(feet.xticks.length > 1 && feet.xticks.every((t) => /^-?\d+:\d\d(\.\d+)?$/.test(t)), `mm:ss ticks: ${feet.xticks}`);
  // Every sample of the API at its time, in feet (x stays seconds).
  const smp = res.response.samples;
  let checked = 0;
  for (let i = 0; i < smp.count; i++) {
    const j = feet.x.indexOf(smp.time_s[i]);
    if (j < 0) continue;
    assert.ok(Math.abs(feet.y[j] - smp.depth_m[i] / 0.3048) <= 1e-9 * Math.max(1, Math.abs(feet.y[j])), `depth at ${smp.time_s[i]} s`);
    checked += 1;
  }
  assert.ok(checked > smp.count / 2, `${checked} of ${smp.count} samples checked`);
  assert.equal(await page.textContent('#plots figure[data-key="depth"] figcaption .unit'), 'ft');
  assert.equal(await page.textContent('#plots figure[data-key="velocity"] figcaption .unit'), 'ft/s');
  assert.equal(await page.textContent('#plots figure[data-key="thrust"] figcaption .unit'), 'N');
  // The depth handle sits at the target, 32.81 ft.
  const at = await page.evaluate(() => {
    const u = window.heave.plots.charts[0];
    const h = document.querySelector('.handle-depth[data-leg="0"]');
    return { top: parseFloat(h.style.top), want: u.valToPos(10 / 0.3048, 'y') };
  });
  assert.ok(Math.abs(at.top - at.want) < 0.5, `handle at ${at.top} px, the target at ${at.want} px`);
  // Simulate: the depth plot in feet, the error in inches, the cards and the metrics in the units.
  assert.equal(await act('simulate'), 'ok');
  const sim = await page.evaluate(() => window.heave.app.results.simulate.response);
  const sd = await depthPlot('simulate');
  assert.match(sd.ylabel, /\(ft\)/);
  const k = sd.x.indexOf(sim.series.time_s[Math.floor(sim.series.count / 2)]);
  assert.ok(k >= 0 && Math.abs(sd.y[k] - sim.series.depth_m[Math.floor(sim.series.count / 2)] / 0.3048) < 1e-9);
  assert.equal(await page.textContent('#simulate-plots figure[data-key="error"] figcaption .unit'), 'in');
  const arrival = await page.textContent('#simulate-summary [data-card="arrival"] .card-value');
  const t = sim.metrics.arrival_time_s;
  assert.equal(arrival, `${Math.floor(t / 60)}:${(t % 60).toFixed(1).padStart(4, '0')}`);
  assert.equal(JSON.parse(await page.getAttribute('#simulate-summary [data-card="max-error"] .card-value', 'data-value')), sim.metrics.max_error_m, 'data-value stays SI');
  assert.equal(await page.textContent('#simulate-summary [data-card="max-error"] .card-value'), `${sig4(sim.metrics.max_error_m / 0.0254)} in`);
  assert.match(await page.textContent('#simulate-metrics tr[data-row="max_error_m"] th'), /\bin\b/);
  assert.equal(await page.textContent('#simulate-metrics tr[data-row="max_error_m"] td'), sig4(sim.metrics.max_error_m / 0.0254));
  await page.selectOption('#depthUnit', 'm');
  await page.selectOption('#timeUnit', 's');
  assert.equal(await plan(page, () => page.click('#tab-plan').then(() => page.click('#plan'))), 'ok');
  assert.match((await depthPlot('plan')).ylabel, /\(m\)/);
});

// One wrong input in every field the form has, in every form of the vehicle, the thrust and each
// choice (a select) that enables other inputs: each is refused at its own field with a reason, and
// nothing is sent.
test('every field refuses a wrong input at the field, with its reason, and nothing is sent', async () => {
  await page.click('#tab-plan');
  await setInputs(page, { legs: [[10, 0], [20, 0]] });
  assert.equal(await plan(page), 'ok');
  const sent = [];
  const onRequest = (r) => { if (r.url().includes('/api/v1/')) sent.push(r.url()); };
  page.on('request', onRequest);
  const tested = new Set(), missed = [];
  const shownInputs = () => page.evaluate(() => {
    for (const d of document.querySelectorAll('#mission details')) d.open = true;
    return [...document.querySelectorAll('#mission input[type="text"][data-pointer]')]
      // (Export's set-point rate is refused by Export: missions.test.mjs.)
      .filter((e) => !e.disabled && !e.closest('[hidden], .mission-io') && e.getClientRects().length > 0).map((e) => e.id);
  });
  const tryAll = async () => {
    for (const id of await shownInputs()) {
      if (tested.has(id)) continue;
      tested.add(id);
      const old = await page.inputValue(`#${id}`);
      await page.fill(`#${id}`, 'abc');
      // The action that reads it (the table of fields says which; the refusal is read from the DOM).
      const actions = REQUEST_FIELDS.find((f) => f.key === id)?.actions ?? ['plan'];
      const action = actions.includes('plan') ? 'plan' : actions[0];
      const outcome = await plan(page, () => (action === 'plan' ? page.press(`#${id}`, 'Enter') : page.click(`#${action}`)));
      const r = await page.evaluate((i) => ({
        invalid: document.getElementById(i).getAttribute('aria-invalid'),
        err: document.getElementById(`${i}-err`)?.textContent ?? '',
      }), id);
      if (outcome !== 'problem' || r.invalid !== 'true' || !/not a (number|time|whole number|thrust:power pair)/.test(r.err)) missed.push(`${id} (${action}): ${outcome}, aria-invalid ${r.invalid}, "${r.err}"`);
      await page.fill(`#${id}`, old);
    }
  };
  await tryAll();
  for (const mode of ['vm-coef', 'vm-phys', 'tm-des']) {
    await page.click(`label[for="${mode}"]`);
    await tryAll();
  }
  await page.click('label[for="vm-preset"]');
  await page.click('label[for="tm-act"]');
  // Every option of every choice, for the inputs it enables.
  const selects = await page.evaluate(() => [...document.querySelectorAll('#mission select[data-pointer]')]
    .filter((e) => !e.disabled).map((e) => ({ id: e.id, value: e.value, options: [...e.options].map((o) => o.value) })));
  for (const sel of selects) {
    for (const v of sel.options) {
      if (await page.isDisabled(`#${sel.id}`)) break;
      await page.selectOption(`#${sel.id}`, v);
      await tryAll();
    }
    await page.selectOption(`#${sel.id}`, sel.value);
  }
  page.off('request', onRequest);
  assert.deepEqual(missed, [], 'inputs not refused at their field');
  assert.deepEqual(sent, [], 'a request was sent with a wrong input');
  assert.ok(tested.size >= 50, `${tested.size} fields tried: ${[...tested].join(' ')}`);
  // The inputs that are not request fields: the yo-yo generator's and the mission start.
  await page.fill('#yoyoCycles', '2.5');
  await page.click('#yoyo-fill');
  assert.equal(await page.getAttribute('#yoyoCycles', 'aria-invalid'), 'true');
  assert.match(await page.textContent('#yoyoCycles-err'), /whole number/);
  await page.fill('#yoyoCycles', '3');
  await page.fill('#missionStart', '25:00');
  await page.press('#missionStart', 'Tab');
  assert.match(await page.textContent('#missionStart-err'), /HH:MM/);
  await page.fill('#missionStart', '');
  await page.press('#missionStart', 'Tab');
  assert.equal(await plan(page), 'ok');
});

// The true vehicle is typed in % of the nominal (N added to it): a truth the API would refuse (its
// bounds are in kg, kg/m and N, on the truth it is sent) is refused at the % field in %, with the
// bounds on what is typed, and nothing is sent; whatever is run, as a field with a range. REMUS-like:
// a = 65.979 kg, b = 131 kg/m, N = 7 N (GET /vehicles), so a >= 1 kg is an error of at least
// 100 (1/65.979 - 1) = -98.484360...%, and N in [-1e6, 1e6] an added force in [-1000007, 999993] N.
test('a true vehicle the API would refuse is refused at its field in %, not in the API kg, and nothing is sent', async () => {
  await page.click('#tab-plan');
  await setInputs(page, { vehicle: 'preset', legs: [[10, 0]] });
  const { vehicle } = (await (await fetch(new URL('api/v1/vehicles', page.url())).then((r) => r.json())).vehicles.find((v) => v.id === 'remus-like'));
  assert.deepEqual([vehicle.inertia_kg, vehicle.drag_kg_per_m, vehicle.net_buoyancy_n], [65.979, 131, 7]);
  const sent = [];
  const onRequest = (r) => { if (r.url().includes('/api/v1/')) sent.push(r.url()); };
  page.on('request', onRequest);
  const before = { truthA: await page.inputValue('#truthA'), truthB: await page.inputValue('#truthB'), truthN: await page.inputValue('#truthN') };
  try {
    await setSimInputs(page, { truthA: '-100', truthB: '-100', truthN: '-1000008' });
    assert.equal(await act('simulate'), 'problem');
    const err = (id) => page.textContent(`#${id}-err`);
    assert.equal(await err('truthA'), "must be between -98.48436 % and 151463.3 % (got -100 %): the true inertia would be 0 kg, outside the API's 1 to 100000 kg");
    assert.equal(await err('truthB'), "must be between -99.99236 % and 76235.87 % (got -100 %): the true drag would be 0 kg/m, outside the API's 0.01 to 100000 kg/m");
    assert.equal(await err('truthN'), "must be between -1000007 N and 999993 N (got -1000008 N): the true net buoyancy would be -1000001 N, outside the API's -1000000 to 1000000 N");
    for (const id of ['truthA', 'truthB', 'truthN']) assert.equal(await page.getAttribute(`#${id}`, 'aria-invalid'), 'true', id);
    assert.match(await page.textContent('#truth-info'), /True a = 0 kg .*\(outside the API's range: not sent\)$/);
    assert.equal(await act('compare'), 'problem');
    assert.match(await err('truthA'), /\(got -100 %\)/);
    // Whatever is run: a plan does not fly the truth, but it is refused where it is typed.
    assert.equal(await plan(page), 'problem');
    assert.match(await err('truthA'), /^must be between -98.48436 % and /);
    await page.screenshot({ path: `${ARTIFACTS}/web-truth-refused.png`, fullPage: false });
    assert.deepEqual(sent, [], 'no request for a truth refused at its field');
    // Inside the bounds, the truth is sent as typed (the bounds themselves: fields.test.mjs).
    await setSimInputs(page, { truthA: '-50', truthB: '10', truthN: '-2' });
    assert.equal(await act('simulate'), 'ok');
    assert.deepEqual(await page.evaluate(() => window.heave.app.results.simulate.request.truth), { inertia_kg: 65.979 * 0.5, drag_kg_per_m: 131 * 1.1, net_buoyancy_n: 5 });
  } finally {
    page.off('request', onRequest);
    await setSimInputs(page, before);
  }
});

// Times typed in mm:ss are answered in mm:ss: the API's seconds in its messages at a time field
// (arrive-by, a leg's dwell and deadline) as m:ss, exactly (the minimum time read from the message,
// typed back, is met), and a sign in mm:ss is refused at the field ("-0:05" was read as 5 s).
test('a time typed in mm:ss is answered in mm:ss, exactly; a signed mm:ss is refused at its field', async () => {
  await page.click('#tab-plan');
  await page.selectOption('#timeUnit', 'mmss');
  const clock = (s) => { const x = Number(s), m = Math.floor(x / 60), r = x - 60 * m; return `${m}:${r < 10 ? '0' : ''}${r}`; };
  try {
    await setInputs(page, { legs: [[10, 0]], fields: { arriveBy: '0:02' } });
    const answer = page.waitForResponse((r) => r.url().endsWith('/api/v1/plan'));
    assert.equal(await plan(page), 'problem');
    const api = (await (await answer).json()).errors.find((e) => e.field === '/arrive_by_s').message;
    const [, minimum] = /minimum time (\S+) s/.exec(api);
    const shown = await page.textContent('#arriveBy-err');
    assert.equal(shown, api.replace(/(\d+(?:\.\d+)?) s\b/g, (_, x) => clock(x)), `the API said: ${api}`);
    assert.match(shown, /^0:02 is shorter than the minimum time 0:\d\d\.\d+ /);
    // The minimum as shown, typed back: the plan arrives then (it is the API's minimum to the bit).
    await setInputs(page, { fields: { arriveBy: /minimum time (\S+)/.exec(shown)[1] } });
    assert.equal(await plan(page), 'ok');
    assert.equal((await page.evaluate(() => window.heave.app.results.plan.request.arrive_by_s)), Number(minimum));
    // A schedule's deadline, at the leg's input.
    await page.fill('#arriveBy', '');
    await setInputs(page, { legs: [[10, 0], [5, 0]] });
    await page.fill('#leg-1-by', '0:05');
    assert.equal(await plan(page), 'problem');
    assert.match(await page.textContent('#leg-1-by-err'), /^cannot arrive by 0:05: the leg starts at \d+:\d\d(\.\d+)? .* at the earliest$/);
    assert.doesNotMatch(await page.textContent('#leg-1-by-err'), /\d s\b/);
    // A signed m:ss is no time.
    await page.fill('#leg-1-by', '');
    await page.fill('#leg-0-dwell', '-0:05');
    assert.equal(await plan(page), 'problem');
    assert.equal(await page.textContent('#leg-0-dwell-err'), 'cannot be negative: a time is 0 or more (mm:ss, h:mm:ss or seconds)');
  } finally {
    await setInputs(page, { legs: [[10, 0]], fields: { arriveBy: '' } });
    await page.selectOption('#timeUnit', 's');
  }
});

test('no uncaught errors in the page', () => {
  assert.deepEqual(pageErrors, []);
});
