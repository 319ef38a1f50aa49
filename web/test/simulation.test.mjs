// Browser tests of the Simulate, Compare and Monte-Carlo panels against a real `heave serve`
// (HEAVE_URL). As in page.test.mjs, every expected number comes from the API, asked by the test with
// a request the test writes (or, for the replay, the document the API itself returned).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  BASE, ARTIFACTS, LAPTOP, pageErrors, launch, firstPage, apiPost, plan, open, setInputs, cardValue, cardText, useBrowser, setSimInputs,
} from './lib.mjs';

const MM = 1000;


// Clicks an action button and waits for its answer; returns the outcome ('ok' | 'problem').
const act = (page, id) => plan(page, () => page.click(`#${id}`));

// The simulation inputs of the tests' standard dive: section 6 of docs/simulation.md (REMUS-like,
// +-40 N actuator, 2 m dive, a 20 % heavier truth with 1 N more buoyancy, a 2 N wave at 0.1 Hz, exact
// sensing at 1 kHz, lambda = 2/s, phi = 0.01 m/s), with the designed thrust `margin` N inside it.
const SIM_FIELDS = {
  simRef: 'time_optimal', ctrl: 'sliding_mode', smLambda: 2, smSwitching: 'boundary_layer', smPhi: 0.01, smSurface: 'proportional',
  smGain: '', unA: '', unB: '', unN: '', unD: '', unAmax: '', unEta: '',
  truthA: 20, truthB: 0, truthN: 1,
  simActMin: '', simActMax: '', actLag: 0, actRate: 0,
  dConst: 0, dLoss: 0, dRampStart: '', dRampEnd: '', sineAmp: 2, sineFreq: 0.1, sinePhase: 0, rndRms: 0, rndFmin: '', rndFmax: '', rndComp: '',
  senNoise: 0, senBias: 0, senRate: '', estKind: 'true_velocity',
  simRate: 1000, simStep: 0.001, simHorizon: '', simSettle: '', arrTol: '', seriesPts: 400, simSync: false,
};
async function enterSimDive(page, margin) {
  await page.click('label[for="vm-preset"]');
  await page.selectOption('#preset', 'remus-like'); // also sets its suggested actuator limits
  await setInputs(page, { thrust: 'actuator', legs: [[2, 0]], fields: { actMin: -40, actMax: 40, margin, z0: 0, v0: 0, maxSpeed: '', arriveBy: '' } });
  await setSimInputs(page, SIM_FIELDS);
}

let nominal; // the REMUS-like preset's coefficients, from GET /api/v1/vehicles
function simBody(margin) {
  return {
    vehicle: { preset: 'remus-like' },
    thrust: { actuator_min_n: -40, actuator_max_n: 40, margin_n: margin },
    start: { depth_m: 0, velocity_m_s: 0 },
    target_depth_m: 2,
    truth: { inertia_kg: nominal.inertia_kg * (1 + 20 / 100), drag_kg_per_m: nominal.drag_kg_per_m * (1 + 0 / 100), net_buoyancy_n: nominal.net_buoyancy_n + 1 },
    controller: { kind: 'sliding_mode', sliding_mode: { lambda_per_s: 2, switching: 'boundary_layer', boundary_layer_m_s: 0.01, surface: 'proportional' } },
    actuator: { time_constant_s: 0, rate_limit_n_per_s: 0 },
    disturbance: { constant_n: 0, buoyancy_loss_n: 0, sine: { amplitude_n: 2, frequency_hz: 0.1, phase_rad: 0 }, random: { rms_n: 0 } },
    sensor: { noise_m: 0, bias_m: 0 },
    estimator: { kind: 'true_velocity' },
    simulation: { controller_rate_hz: 1000, plant_step_s: 0.001 },
    series_points: 400,
  };
}

// The guarantee's condition names as the page shows them (a failed one is named).
const CONDITION_NAMES = {
  gain_covers_bounds: 'gain covers the bounds', bounds_cover_truth: 'bounds cover the truth', starts_in_layer: 'starts in the layer', sampling_fast_enough: 'sampling fast enough',
  sensing_exact: 'exact sensing', actuator_ideal: 'ideal actuator', command_within_actuator: 'command within the actuator',
};

// Canvas pixels of a colour (within a small distance) in the plot `key` of a panel's plot group.
async function colourPixels(page, panel, key, hex) {
  return page.evaluate(([sel, c]) => {
    const canvas = document.querySelector(sel);
    if (!canvas) return -1;
    const rgb = [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
    const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] > 200 && Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) < 40) n++;
    }
    return n;
  }, [`#${panel}-plots .plot[data-key="${key}"] canvas`, hex]);
}

const cell = async (page, sel) => JSON.parse(await page.getAttribute(sel, 'data-value'));

let page;
before(async () => {
  const res = await fetch(new URL('/api/v1/vehicles', BASE));
  nominal = (await res.json()).vehicles.find((v) => v.id === 'remus-like').vehicle;
});
useBrowser(LAPTOP, (p) => { page = p; });

test('Simulate: the request the inputs stand for, the cards and the guarantee as the API computes them, the error plot drawn', async () => {
  await enterSimDive(page, 20);
  assert.equal(await act(page, 'simulate'), 'ok');
  const body = simBody(20);
  assert.deepEqual(await page.evaluate(() => window.heave.app.results.simulate.request), body, 'the page sent the test\'s request');
  const api = await apiPost('/api/v1/simulate', body);
  assert.equal(api.status, 200);
  const { metrics: m, sliding_mode: sm } = api.body;
  assert.equal(sm.guarantee_applies, true, 'precondition: with a 20 N margin the guarantee applies (docs/simulation.md section 3)');
  assert.equal(await page.getAttribute('#tab-simulate', 'aria-selected'), 'true', 'the Simulation tab is shown');
  assert.ok(await page.isVisible('#panel-simulate'));
  assert.equal(await page.textContent('#simulate-endpoint'), 'POST /api/v1/simulate');
  const S = '#simulate-summary';
  assert.equal(await cardValue(page, 'guarantee', S), sm.guarantee_applies);
  assert.equal(await cardText(page, 'guarantee', S), 'holds');
  assert.deepEqual(JSON.parse(await page.getAttribute(`${S} [data-card="guarantee"]`, 'data-failed')), []);
  assert.equal(await cardValue(page, 'bound-held', S), sm.bound_held);
  assert.equal(await cardText(page, 'bound-held', S), sm.bound_held ? 'yes' : 'no');
  assert.equal(await cardValue(page, 'bound', S), sm.error_bound_m);
  assert.equal(await cardText(page, 'bound', S), `±${Number((sm.error_bound_m * MM).toPrecision(4))} mm`);
  assert.equal(await cardValue(page, 'margin', S), sm.margin_covers_gain);
  assert.equal(await cardValue(page, 'gain', S), sm.gain_max_n);
  assert.equal(await cardValue(page, 'max-error', S), m.max_error_m);
  assert.equal(await cardText(page, 'max-error', S), `${Number((m.max_error_m * MM).toPrecision(4))} mm`);
  assert.equal(await cardValue(page, 'rms-error', S), m.rms_error_m);
  assert.equal(await cardValue(page, 'overshoot', S), m.overshoot_m);
  assert.equal(await cardValue(page, 'saturated', S), m.time_saturated_s);
  assert.equal(await cardValue(page, 'energy', S), m.thrust_squared_n2_s);
  assert.equal(await cardValue(page, 'arrival', S), m.arrived ? m.arrival_time_s : null);
  // Every condition of the report, in the guarantee table.
  for (const k of [...Object.keys(CONDITION_NAMES), 'guarantee_applies', 'bound_held', 'gain_required_n', 'error_bound_m']) {
    assert.equal(await cell(page, `#simulate-guarantee tr[data-row="${k}"] td`), sm[k], `guarantee table: ${k}`);
  }
  assert.equal(await cell(page, '#simulate-metrics tr[data-row="chattering_n_per_s"] td'), m.chattering_n_per_s);
  // The error plot has drawn its curve and the bound; every plot of the panel its first series.
  assert.ok((await colourPixels(page, 'simulate', 'error', '#b45309')) > 100, 'tracking error curve drawn');
  assert.ok((await colourPixels(page, 'simulate', 'error', '#15803d')) > 100, '±bound lines drawn');
  assert.ok((await colourPixels(page, 'simulate', 'depth', '#1b5fb4')) > 100, 'true depth drawn');
  assert.ok((await colourPixels(page, 'simulate', 'sliding', '#8a3ab9')) > 100, 'sliding variable drawn');
  assert.ok((await colourPixels(page, 'simulate', 'thrust', '#c2410c')) > 100, 'applied thrust drawn');
  // The plotted error is the API's, in mm, and the bound lines sit at +-error_bound_m.
  const plotted = await page.evaluate(() => {
    const u = window.heave.groups.simulate.charts.find((c) => c.root.closest('.plot').dataset.key === 'error');
    return { e: u.data[1], n: u.data[0].length };
  });
  assert.equal(plotted.n, api.body.series.count);
  plotted.e.forEach((v, i) => assert.ok(Math.abs(v - api.body.series.error_m[i] * MM) < 1e-9, `error sample ${i}`));
  // The plots are linked in time: a zoom of one zooms the four.
  const box = await page.locator('#simulate-plots .plot[data-key="error"] .u-over').boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  const scales = await page.evaluate(() => window.heave.groups.simulate.charts.map((u) => [u.scales.x.min, u.scales.x.max]));
  assert.equal(scales.length, 4);
  for (const s of scales) assert.deepEqual(s, scales[0]);
  await page.click('#simulate-reset-zoom');
});

test('a no-margin design (thrust designed at the full actuator range): the guarantee does not hold, the failed condition named', async () => {
  await enterSimDive(page, 0);
  assert.equal(await act(page, 'simulate'), 'ok');
  const api = await apiPost('/api/v1/simulate', simBody(0));
  const sm = api.body.sliding_mode;
  assert.equal(sm.guarantee_applies, false, 'precondition: without margin the command leaves the actuator');
  const failed = Object.keys(CONDITION_NAMES).filter((k) => sm[k] === false).map((k) => CONDITION_NAMES[k]);
  assert.ok(failed.includes('command within the actuator'), JSON.stringify(failed));
  const S = '#simulate-summary';
  assert.equal(await cardValue(page, 'guarantee', S), false);
  assert.equal(await cardText(page, 'guarantee', S), 'does not hold');
  assert.deepEqual(JSON.parse(await page.getAttribute(`${S} [data-card="guarantee"]`, 'data-failed')), failed);
  assert.equal(await page.textContent(`${S} [data-card="guarantee"] .card-sub`), `failed: ${failed.join(', ')}`);
  assert.ok(await page.locator(`${S} [data-card="guarantee"].warn`).count() === 1, 'marked as a warning');
  assert.equal(await cardValue(page, 'bound-held', S), sm.bound_held);
  assert.equal(await cardValue(page, 'max-error', S), api.body.metrics.max_error_m);
  assert.equal(await cell(page, '#simulate-guarantee tr[data-row="command_within_actuator"] td'), false);
  assert.match(await page.textContent('#simulate-guarantee tr[data-row="command_within_actuator"] td'), /no/);
});

test('Compare: the three durations and each run\'s tracking metrics equal the API\'s; the overlays drawn', async () => {
  await enterSimDive(page, 20);
  assert.equal(await act(page, 'compare'), 'ok');
  const body = simBody(20);
  const cmp = await page.evaluate(() => window.heave.app.results.compare.request);
  assert.deepEqual(cmp, body, 'the same body as Simulate (one depth change, the time-optimal reference)');
  const api = (await apiPost('/api/v1/compare', body)).body;
  const d = api.durations;
  const C = '#compare-summary';
  assert.equal(await cardValue(page, 'time_optimal', C), d.time_optimal_s);
  assert.equal(await cardValue(page, 'quintic', C), d.quintic_s);
  assert.equal(await cardValue(page, 'filtered_step', C), d.filtered_step_s);
  assert.equal(await cardText(page, 'quintic', C), `${Number(d.quintic_s.toPrecision(4))} s`);
  const durations = { time_optimal: d.time_optimal_s, quintic: d.quintic_s, filtered_step: d.filtered_step_s };
  const longer = { quintic: d.quintic_longer_percent, filtered_step: d.filtered_step_longer_percent };
  for (const k of ['time_optimal', 'quintic', 'filtered_step']) {
    const row = `#compare-table tr[data-run="${k}"]`;
    const run = api.runs[k];
    assert.equal(await cell(page, `${row} td[data-col="duration"]`), durations[k], `${k} duration`);
    if (longer[k] !== undefined) assert.equal(await cell(page, `${row} td[data-col="longer"]`), longer[k], `${k} % longer`);
    assert.equal(await cell(page, `${row} td[data-col="max_error"]`), run.metrics.max_error_m, `${k} max error`);
    assert.equal(await cell(page, `${row} td[data-col="rms_error"]`), run.metrics.rms_error_m, `${k} rms error`);
    assert.equal(await cell(page, `${row} td[data-col="guarantee"]`), run.sliding_mode.guarantee_applies, `${k} guarantee`);
    if (run.metrics.arrived) assert.equal(await cell(page, `${row} td[data-col="arrival"]`), run.metrics.arrival_time_s, `${k} arrival`);
  }
  assert.ok(d.quintic_s > d.time_optimal_s && d.filtered_step_s > d.quintic_s);
  for (const colour of ['#1b5fb4', '#c2410c', '#1d7f3f']) {
    assert.ok((await colourPixels(page, 'compare', 'depth', colour)) > 100, `reference depth ${colour} drawn`);
    assert.ok((await colourPixels(page, 'compare', 'error', colour)) > 50, `error ${colour} drawn`);
  }
});

let mcResult = null; // the Monte-Carlo response the page shows, for the replay test
test('Monte-Carlo: the bands plot drawn, P95 of the max error and the counts equal the API\'s', async () => {
  await enterSimDive(page, 20);
  await setSimInputs(page, { estKind: 'observer', simRate: 200, senNoise: 0.001, mcRuns: 40, mcSeed: 7, mcSampling: 'uniform', mcSpreadA: 30, mcSpreadB: 30, mcSpreadN: '', mcBand: 150, mcWorst: 'max_error_m', mcVaryDist: true, mcVaryNoise: true });
  assert.equal(await act(page, 'montecarlo'), 'ok');
  const sent = await page.evaluate(() => window.heave.app.results.montecarlo.request);
  const body = simBody(20);
  delete body.truth; // drawn by the Monte-Carlo
  delete body.series_points;
  Object.assign(body, {
    estimator: { kind: 'observer', bandwidth_rad_s: 10 }, simulation: { controller_rate_hz: 200, plant_step_s: 0.001 },
    sensor: { noise_m: 0.001, bias_m: 0 },
    monte_carlo: { runs: 40, seed: 7, sampling: 'uniform', spread: { inertia_fraction: 0.3, drag_fraction: 0.3 }, vary_disturbance: true, vary_noise: true, worst_by: 'max_error_m', band_points: 150 },
  });
  assert.deepEqual(sent, body);
  const api = (await apiPost('/api/v1/montecarlo', body)).body;
  mcResult = api;
  const M = '#montecarlo-summary';
  assert.equal(await cardValue(page, 'p95-max-error', M), api.summary.max_error_m.p95);
  assert.equal(await cardText(page, 'p95-max-error', M), `${Number((api.summary.max_error_m.p95 * MM).toPrecision(4))} mm`);
  for (const [card, key] of [['runs', 'runs'], ['arrived', 'arrived'], ['saturated', 'saturated'], ['bound-held', 'bound_held'], ['guarantee', 'guarantee_applies']]) {
    assert.equal(await cardValue(page, card, M), api[key], `${card} count`);
  }
  for (const q of ['min', 'mean', 'p50', 'p95', 'max']) {
    assert.equal(await cell(page, `#montecarlo-table tr[data-row="max_error_m"] td[data-col="${q}"]`), api.summary.max_error_m[q], `max error ${q}`);
  }
  assert.equal(await cell(page, '#montecarlo-worst tr[data-row="index"] td'), api.worst.index);
  assert.equal(await cell(page, '#montecarlo-worst tr[data-row="inertia_kg"] td'), api.worst.inputs.plant.inertia_kg);
  assert.ok(api.worst.inputs.seed < 2 ** 53, 'seeds are exact JavaScript numbers');
  // Regression: at 1366 px the worst-run table was wider than its card and its values were cut off.
  const overflow = await page.evaluate(() => {
    const card = document.querySelector('#montecarlo-worst').closest('.table-card').getBoundingClientRect();
    const table = document.querySelector('#montecarlo-worst-table').getBoundingClientRect();
    return { card: card.right, table: table.right, viewport: window.innerWidth };
  });
  assert.ok(overflow.table <= overflow.card + 1 && overflow.card <= overflow.viewport, `worst-run table inside its card: ${JSON.stringify(overflow)}`);
  // P50 drawn as a line, the P5..P95 band shaded: translucent blue pixels (the canvas is transparent
  // where nothing is drawn), many more than a line has.
  assert.ok((await colourPixels(page, 'montecarlo', 'error', '#1b5fb4')) > 100, 'P50 error line drawn');
  const shaded = await page.evaluate(() => {
    const canvas = document.querySelector('#montecarlo-plots .plot[data-key="error"] canvas');
    const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 30 && d[i + 3] < 200 && d[i + 2] > 100 && d[i + 2] - d[i] > 60) n++;
    return n;
  });
  assert.ok(shaded > 8000, `P5..P95 band shaded: ${shaded} pixels`);
  const plotted = await page.evaluate(() => window.heave.groups.montecarlo.charts.map((u) => u.data[0].length));
  assert.deepEqual(plotted, [api.bands.count, api.bands.count, api.bands.count]);
});

test('Replay worst run: POSTs the response\'s replay document to /simulate and reproduces the worst run\'s max error', async () => {
  assert.ok(mcResult, 'needs the previous test');
  const shown = await page.evaluate(() => window.heave.app.results.montecarlo.response.worst);
  assert.deepEqual(shown, mcResult.worst, 'the page shows the same Monte-Carlo as the API gives the test');
  const posted = [];
  const onRequest = (r) => { if (r.url().endsWith('/api/v1/simulate')) posted.push(r.postDataJSON()); };
  page.on('request', onRequest);
  assert.equal(await act(page, 'replay-worst'), 'ok');
  page.off('request', onRequest);
  assert.equal(posted.length, 1);
  assert.deepEqual(posted[0], mcResult.worst.replay, 'the replay document, unchanged (seeds included)');
  assert.equal(await page.getAttribute('#tab-simulate', 'aria-selected'), 'true');
  assert.match(await page.textContent('#simulate-origin'), new RegExp(`run #${mcResult.worst.index}\\b`));
  assert.equal(await cardValue(page, 'max-error', '#simulate-summary'), mcResult.worst.metrics.max_error_m, 'the worst run\'s max error, exactly');
  assert.equal(await cardValue(page, 'rms-error', '#simulate-summary'), mcResult.worst.metrics.rms_error_m);
  assert.ok(await page.isHidden('#simulate-stale'), 'a replay is not stale against the form');
});

test('CSV export of the simulation series (all columns, units in the header) and JSON export of each response', async () => {
  await enterSimDive(page, 20);
  assert.equal(await act(page, 'simulate'), 'ok');
  const api = (await apiPost('/api/v1/simulate', simBody(20))).body;
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#simulate-export-csv')]);
  const lines = readFileSync(await csv.path(), 'utf8').trimEnd().split('\n');
  const cols = ['time_s', 'depth_m', 'reference_depth_m', 'velocity_m_s', 'reference_velocity_m_s', 'thrust_command_n', 'thrust_applied_n', 'error_m', 'sliding_m_s', 'measured_depth_m', 'estimated_velocity_m_s'];
  assert.equal(lines[0], 'time [s],depth [m],reference depth [m],velocity [m/s],reference velocity [m/s],thrust command [N],thrust applied [N],error [m],sliding variable [m/s],measured depth [m],estimated velocity [m/s]');
  assert.deepEqual(Object.keys(api.series).filter((k) => k !== 'count').sort(), [...cols].sort(), 'every column of the API');
  assert.equal(lines.length - 1, api.series.count);
  lines.slice(1).forEach((line, i) => {
    const cells = line.split(',').map(Number);
    cols.forEach((c, j) => assert.equal(cells[j], api.series[c][i], `row ${i + 1} ${c}`));
  });
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#simulate-export-json')]);
  assert.deepEqual(JSON.parse(readFileSync(await json.path(), 'utf8')), api);
  // Monte-Carlo (shown earlier) exports its bands and its response.
  await page.click('#tab-montecarlo');
  const mc = await page.evaluate(() => window.heave.app.results.montecarlo);
  const [bands] = await Promise.all([page.waitForEvent('download'), page.click('#montecarlo-export-csv')]);
  const rows = readFileSync(await bands.path(), 'utf8').trimEnd().split('\n');
  assert.equal(rows[0], 'time [s],depth P5 [m],depth P50 [m],depth P95 [m],error P5 [m],error P50 [m],error P95 [m],thrust applied P5 [N],thrust applied P50 [N],thrust applied P95 [N]');
  assert.equal(rows.length - 1, mc.response.bands.count);
  assert.equal(Number(rows[5].split(',')[6]), mc.response.bands.error_m.p95[4]);
  const [mcJson] = await Promise.all([page.waitForEvent('download'), page.click('#montecarlo-export-json')]);
  assert.equal(readFileSync(await mcJson.path(), 'utf8'), mc.text, 'the response text as the service sent it');
});

test('invalid simulation values: the API\'s message next to the field it names, collapsed groups opened', async () => {
  const cases = [
    { name: 'sliding-mode slope', input: 'smLambda', set: { smLambda: -1 }, field: '/controller/sliding_mode/lambda_per_s', action: 'simulate', patch: (b) => { b.controller.sliding_mode.lambda_per_s = -1; } },
    { name: 'boundary layer', input: 'smPhi', set: { smPhi: 0 }, field: '/controller/sliding_mode/boundary_layer_m_s', action: 'simulate', patch: (b) => { b.controller.sliding_mode.boundary_layer_m_s = 0; } },
    // (A truth the API would refuse in kg is the page's to refuse, in %: truth.test.mjs. Its message,
    // next to the field and with the group opened, as the API's would be.)
    { name: 'true inertia', input: 'truthA', set: { truthA: -100 }, field: '/truth/inertia_kg', action: 'simulate',
      own: "must be between -98.48436 % and 151463.3 % (got -100 %): the true inertia would be 0 kg, outside the API's 1 to 100000 kg" },
    { name: 'sine too fast for the plant step', input: 'sineFreq', set: { sineFreq: 150 }, field: '/disturbance/sine/frequency_hz', action: 'compare', patch: (b) => { b.disturbance.sine.frequency_hz = 150; } },
    { name: 'plant step', input: 'simStep', set: { simStep: 5 }, field: '/simulation/plant_step_s', action: 'simulate', patch: (b) => { b.simulation.plant_step_s = 5; } },
    { name: 'Monte-Carlo runs', input: 'mcRuns', set: { mcRuns: 0 }, field: '/monte_carlo/runs', action: 'montecarlo', endpoint: 'montecarlo', patch: null },
  ];
  for (const c of cases) {
    await page.reload();
    await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
    await enterSimDive(page, 20);
    await setSimInputs(page, { mcRuns: 40, mcBand: 100 });
    // Collapse every group: the error must open the one that holds the field.
    await page.evaluate(() => document.querySelectorAll('#mission details').forEach((d) => { d.open = false; }));
    await page.evaluate(([id, v]) => { const e = document.getElementById(id); e.value = String(v); e.dispatchEvent(new Event('input', { bubbles: true })); }, [c.input, Object.values(c.set)[0]]);
    assert.equal(await act(page, c.action), 'problem', c.name);
    const body = simBody(20);
    let api;
    if (c.own) {
      api = { body: { errors: [{ field: c.field, message: c.own }] } };
    } else if (c.patch) {
      c.patch(body);
      api = await apiPost(`/api/v1/${c.action}`, body);
    } else {
      api = { body: { errors: [] } };
      api = await apiPost('/api/v1/montecarlo', { vehicle: body.vehicle, thrust: body.thrust, target_depth_m: 2, monte_carlo: { runs: 0 } });
    }
    const e = api.body.errors?.find((x) => x.field === c.field);
    assert.ok(e, `${c.name}: the API names ${c.field} (got ${JSON.stringify(api.body)})`);
    assert.equal(await page.getAttribute(`#${c.input}`, 'aria-invalid'), 'true', c.name);
    assert.equal(await page.textContent(`#${c.input}-err`), e.message, c.name);
    assert.ok(await page.isVisible(`#${c.input}-err`), `${c.name}: the message is visible (its group opened)`);
    assert.equal(await page.locator('[aria-invalid="true"]').count(), 1, `${c.name}: only that field is marked`);
    assert.ok(await page.isHidden('#banner'), `${c.name}: no banner`);
    assert.equal(await page.evaluate(() => document.activeElement.id), c.input, `${c.name}: focus on the field`);
    // An earlier result stays, dimmed and marked stale; none is shown as current.
    assert.ok(await page.isHidden(`#panel-${c.action}`) || await page.$eval(`#panel-${c.action}`, (e) => e.classList.contains('failed')),
      `${c.name}: no result shown as current`);
  }
  // Fixed, the marks go.
  await setSimInputs(page, { mcRuns: 40 });
  assert.equal(await act(page, 'montecarlo'), 'ok');
  assert.equal(await page.locator('[aria-invalid="true"]').count(), 0);
});

test('Enter in a simulation field simulates, in the Monte-Carlo group runs it; tabs work with the keyboard', async () => {
  await enterSimDive(page, 20);
  await page.focus('#smLambda');
  assert.equal(await plan(page, () => page.keyboard.press('Enter')), 'ok');
  assert.equal(await page.getAttribute('#tab-simulate', 'aria-selected'), 'true');
  assert.equal(await page.evaluate(() => window.heave.app.results.simulate.endpoint), '/api/v1/simulate');
  await setSimInputs(page, { mcRuns: 20 });
  await page.focus('#mcRuns');
  assert.equal(await plan(page, () => page.keyboard.press('Enter')), 'ok');
  assert.equal(await page.getAttribute('#tab-montecarlo', 'aria-selected'), 'true');
  assert.equal(await page.evaluate(() => window.heave.app.results.montecarlo.request.monte_carlo.runs), 20);
  await page.focus('#leg-0-depth');
  assert.equal(await plan(page, () => page.keyboard.press('Enter')), 'ok');
  assert.equal(await page.getAttribute('#tab-plan', 'aria-selected'), 'true', 'Enter in a mission field plans');
  await page.focus('#tab-plan');
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'tab-simulate');
  assert.ok(await page.isVisible('#panel-simulate'), 'the kept simulation is shown again');
  // Every simulation input is labelled (with its unit where it has one).
  const unlabelled = await page.evaluate(() => [...document.querySelectorAll('#mission details input, #mission details select')]
    .filter((e) => ![...(e.labels ?? [])].some((l) => l.textContent.trim() !== '')).map((e) => e.id));
  assert.deepEqual(unlabelled, []);
});

const KEPT = { ctrl: 'pid', pidBw: 1.5, pidAw: 'back_calculation', pidKt: 0.7, pidTraj: true, truthA: -15, truthB: 25, truthN: -0.5, sineAmp: 3.5, rndRms: 0.4, estKind: 'difference_filter', estBw: 6, simRate: 250, mcRuns: 77, mcSeed: 9007199254740991, mcVaryNoise: false };
async function assertKept(p, label) {
  for (const [id, v] of Object.entries(KEPT)) {
    if (typeof v === 'boolean') assert.equal(await p.isChecked(`#${id}`), v, `${label}: #${id}`);
    else assert.equal(await p.inputValue(`#${id}`), String(v), `${label}: #${id}`);
  }
}
test('simulation inputs survive a reload and a shared link (fresh profile), and simulate the same', async () => {
  await enterSimDive(page, 20);
  await setSimInputs(page, KEPT);
  assert.equal(await act(page, 'simulate'), 'ok');
  const maxError = await cardValue(page, 'max-error', '#simulate-summary');
  const request = await page.evaluate(() => window.heave.app.results.simulate.request);
  assert.equal(request.controller.kind, 'pid');
  assert.deepEqual(request.controller.pid, { bandwidth_rad_s: 1.5, anti_windup: 'back_calculation', tracking_gain_per_s: 0.7, hover_feedforward: true, trajectory_feedforward: true });
  assert.equal(request.truth.inertia_kg, nominal.inertia_kg * (1 + -15 / 100));
  const url = page.url();
  assert.match(url, /ctrl=pid/);
  await page.reload();
  await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
  await assertKept(page, 'after reload');
  await open(page, BASE);
  assert.equal(await page.evaluate(() => window.heave.restoredFrom), 'storage');
  await assertKept(page, 'from localStorage');
  const other = await launch();
  try {
    const p = await firstPage(other);
    await open(p, url);
    assert.equal(await p.evaluate(() => window.heave.restoredFrom), 'link');
    await assertKept(p, 'from the link');
    assert.ok(await p.isHidden('#sm-group') && await p.isVisible('#pid-group'), 'the PID settings are the ones shown');
    assert.equal(await act(p, 'simulate'), 'ok');
    assert.deepEqual(await p.evaluate(() => window.heave.app.results.simulate.request), request);
    assert.equal(await cardValue(p, 'max-error', '#simulate-summary'), maxError);
  } finally {
    await other.close();
  }
  // Back to the defaults for the tests after this one.
  assert.equal(await plan(page, () => page.click('#reset-inputs')), 'ok');
});

test('screenshots of the Simulation, Compare and Monte-Carlo views, and their request and render times', async (t) => {
  const shots = join(ARTIFACTS, 'screenshots');
  mkdirSync(shots, { recursive: true });
  const c = await launch(LAPTOP);
  const timing = {};
  try {
    const p = await firstPage(c);
    // Long tasks (main thread busy > 50 ms) while the page loads and renders the three answers.
    await p.addInitScript(() => {
      window.heaveLongTasks = [];
      new PerformanceObserver((list) => window.heaveLongTasks.push(...list.getEntries().map((e) => e.duration)))
        .observe({ type: 'longtask', buffered: true });
    });
    await open(p);
    await p.waitForFunction(() => window.heave.app.vehicles.length > 0); // the truth derives from the nominal vehicle
    for (const id of ['simulate', 'compare', 'montecarlo']) {
      const times = [];
      for (let i = 0; i < 3; i++) {
        const t0 = Date.now();
        assert.equal(await act(p, id), 'ok', id);
        const clickToShownMs = Date.now() - t0;
        times.push({ ...(await p.evaluate((k) => window.heave.app.timing[k], id)), clickToShownMs });
      }
      timing[id] = times;
      timing.longTasksMs = await p.evaluate(() => window.heaveLongTasks.slice());
      await p.waitForTimeout(200);
      await p.screenshot({ path: join(shots, `${id}-1366x768.png`) });
      // The tables below the plots: the results column scrolled down.
      await p.evaluate(() => { document.getElementById('results').scrollTop = 1e6; });
      await p.waitForTimeout(100);
      await p.screenshot({ path: join(shots, `${id}-1366x768-tables.png`) });
      await p.evaluate(() => { document.getElementById('results').scrollTop = 0; });
    }
    await p.evaluate(() => document.querySelectorAll('#mission details').forEach((d) => { d.open = true; }));
    await p.setViewportSize({ width: 1366, height: 2400 });
    await p.waitForTimeout(200);
    await p.screenshot({ path: join(shots, 'inputs-open-1366x2400.png') });
  } finally {
    await c.close();
  }
  writeFileSync(join(ARTIFACTS, 'web-sim-timing.json'), `${JSON.stringify(timing, null, 2)}\n`);
  t.diagnostic(`long tasks (> 50 ms) during load and the nine runs: ${JSON.stringify(timing.longTasksMs.map(Math.round))}`);
  for (const [id, ts] of Object.entries(timing)) {
    if (id === 'longTasksMs') continue;
    t.diagnostic(`${id}: request ${ts.map((x) => x.requestMs.toFixed(0)).join('/')} ms, render ${ts.map((x) => x.renderMs.toFixed(0)).join('/')} ms, click to shown ${ts.map((x) => x.clickToShownMs).join('/')} ms`);
  }
});

test('no uncaught errors in any page', () => {
  assert.deepEqual(pageErrors, []);
});
