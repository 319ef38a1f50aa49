// The page's energy inputs and figure (issue 15): the power table typed as thrust:power pairs is sent as
// typed or refused at its field, the least-energy plan with a battery is drawn as its cumulative energy
// against time, whose end is the API's energy_wh, and a schedule's dwells count at hover power.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { pageErrors, launch, removeProfiles, firstPage, plan, open, setInputs, apiPost, ARTIFACTS } from './lib.mjs';
import { parsePowerTable, powerPieces, cumulativeEnergy, energyText, withEnergy } from '../src/js/energy.js';

const TABLE = '-40:420, -20:160, 0:0, 20:110, 40:300';
const PAIRS = [[-40, 420], [-20, 160], [0, 0], [20, 110], [40, 300]];

test('a power table is read as typed or refused with the point at fault', () => {
  assert.deepEqual(parsePowerTable(TABLE).value, PAIRS);
  assert.deepEqual(parsePowerTable('-40:420; 40:300\n').value, [[-40, 420], [40, 300]]);
  assert.deepEqual(parsePowerTable('  '), { empty: true });
  assert.match(parsePowerTable('-40:420, 0').message, /point 2 "0" is not a thrust:power pair/);
  assert.match(parsePowerTable('-40:420, 0:x').message, /point 2 "0:x": is not a number/);
  assert.match(parsePowerTable('-40:420, 40:').message, /a number is missing/);
  assert.equal(parsePowerTable('-40:4.2e2, 4e1:300').value[0][1], 420);
});

test('the battery lines: usable and capacity with a reserve, one line without (no labels over each other)', () => {
  const depth = { key: 'depth', x: [0, 1], vlines: [], strips: [] };
  const answer = (usable, capacity) => ({
    plan: { energy_wh: 1, phases: [] }, feasibility: { battery: { usable_wh: usable, capacity_wh: capacity, required_wh: 1, remaining_wh: usable - 1, fits: true } },
  });
  const lines = (usable, capacity) => withEnergy([depth], answer(usable, capacity)).find((s) => s.key === 'energy').hlines;
  assert.deepEqual(lines(400, 500).map((l) => [l.y, l.label]), [[400, 'usable 400 Wh'], [500, 'battery 500 Wh']]);
  assert.deepEqual(lines(500, 500).map((l) => [l.y, l.label]), [[500, 'battery 500 Wh, all usable']]);
});

test('the cumulative energy is exact for piecewise-constant power', () => {
  const pieces = [{ from: 0, to: 2, power_w: 3600 }, { from: 2, to: 5, power_w: 1800 }];
  assert.deepEqual(cumulativeEnergy(pieces, [0, 1, 2, 3.5, 5, 6]), [0, 1, 2, 2.75, 3.5, 3.5]);
});

test('the figure ends at the API energy of a plan and of a schedule with dwells (hover power)', async () => {
  const mission = { vehicle: { preset: 'remus-like' }, thrust: { min_n: -30, max_n: 30 }, power: { hotel_w: 30, thrusters: { table: PAIRS } } };
  const one = await apiPost('/api/v1/plan', { ...mission, target_depth_m: 12, objective: 'energy', samples: 0 });
  assert.equal(one.status, 200);
  const p = one.body.plan;
  assert.ok(Math.abs(cumulativeEnergy(powerPieces(one.body), [p.duration_s])[0] - p.energy_wh) <= 1e-12 * p.energy_wh);
  // The note's cruise speed and time-optimal duration follow the display units (energies stay in Wh).
  const feet = energyText(one.body, { depth: 'ft', time: 'mmss', start: '' });
  const cruiseFt = Number(feet.match(/cruise ([\d.]+) ft\/s/)?.[1]);
  assert.ok(Math.abs(cruiseFt - p.speed_limit_m_s / 0.3048) <= 1e-3 * cruiseFt, feet);
  assert.match(feet, /time-optimal [\d.]+ Wh in \d+:\d\d(\.\d)?(?!\d* s)/);
  assert.match(energyText(one.body), /cruise [\d.]+ m\/s/);
  const legs = [{ target_depth_m: 5, dwell_s: 30 }, { target_depth_m: 1, dwell_s: 20 }];
  const many = await apiPost('/api/v1/schedule', { ...mission, legs, samples: 0, battery_wh: 5 });
  assert.equal(many.status, 200);
  const s = many.body.schedule;
  const ends = cumulativeEnergy(powerPieces(many.body), s.legs.map((l) => l.end_s));
  let sum = 0;
  s.legs.forEach((l, i) => {
    sum += l.energy_wh;
    assert.ok(Math.abs(ends[i] - sum) <= 1e-12 * sum, `leg ${i}: ${ends[i]} != ${sum}`);
    assert.ok(Math.abs(many.body.feasibility.battery.remaining_after_legs_wh[i] - (5 - sum)) <= 1e-12);
  });
  assert.equal(many.body.feasibility.battery.fits, sum <= 5);
  assert.match(energyText(many.body), sum <= 5 ? /battery fits/ : /battery does NOT fit/);
});

let ctx, page;
before(async () => {
  ctx = await launch();
  page = await firstPage(ctx);
  await open(page);
});
after(async () => {
  await ctx?.close();
  removeProfiles();
  assert.deepEqual(pageErrors, []);
});

test('the page sends the power model and the battery, draws the energy and says what fits', async () => {
  await setInputs(page, { legs: [[25, 0]], fields: { hotel: '40', powerTable: TABLE, battery: '5', batteryReserve: '20' } });
  await page.selectOption('#objective', 'energy');
  assert.equal(await plan(page), 'ok');
  const res = await page.evaluate(() => window.heave.app.results.plan);
  assert.deepEqual(res.request.power, { hotel_w: 40, thrusters: { table: PAIRS } });
  assert.equal(res.request.battery_wh, 5);
  assert.equal(res.request.battery_reserve_fraction, 0.2);
  assert.equal(res.request.objective, 'energy');
  assert.equal(res.response.objective, 'energy');
  assert.ok(res.response.plan.energy_wh < res.response.time_optimal.energy_wh);
  assert.equal(await page.locator('figure.plot[data-key="energy"]').count(), 1, 'the energy figure');
  const note = await page.textContent('.energy-note');
  assert.match(note, /least energy: (cruise|no cruise phase)/);
  assert.match(note, /battery fits/);
  await page.locator('figure.plot[data-key="energy"]').screenshot({ path: `${ARTIFACTS}/web-energy.png` });
  // Without a power model there is neither figure nor note.
  await setInputs(page, { fields: { hotel: '', powerTable: '', battery: '', batteryReserve: '' } });
  await page.selectOption('#objective', 'time');
  assert.equal(await plan(page), 'ok');
  assert.equal(await page.locator('figure.plot[data-key="energy"]').count(), 0);
  assert.equal(await page.locator('.energy-note').isHidden(), true);
});

test('a hotel load without thrusters is answered at the Energy group, not in the banner', async () => {
  await setInputs(page, { legs: [[25, 0]], fields: { hotel: '40', powerTable: '' } });
  assert.equal(await plan(page), 'problem');
  assert.equal(await page.isVisible('#energy-group-err'), true);
  assert.equal(await page.textContent('#energy-group-err'), '/power/thrusters: is required');
  assert.equal(await page.isHidden('#banner'), true);
  await setInputs(page, { fields: { hotel: '' } });
});

test('a bad table is refused at its field before any request; the API refuses one too narrow at it', async () => {
  await setInputs(page, { fields: { powerTable: '-40:420, 40' } });
  assert.equal(await plan(page), 'problem');
  assert.equal(await page.isVisible('#powerTable-err'), true);
  assert.match(await page.textContent('#powerTable-err'), /point 2 "40" is not a thrust:power pair/);
  await setInputs(page, { fields: { powerTable: '-0.5:100, 0.5:100' } });
  assert.equal(await plan(page), 'problem');
  assert.match(await page.textContent('#powerTable-err'), /not the designed thrust range/);
  await setInputs(page, { fields: { powerTable: '' } });
});

// What is typed is what is sent, or it is refused at the field in its own units: a % reserve of 100 %
// or more is refused in % (the API would say "less than 1 (got 1)"), and a Max P(breach) outside
// (0, 1] whatever is run (only a Monte-Carlo sends it, so a plan went through with it before). No
// request leaves the page.
test('the reserve is refused at its field in %, Max P(breach) whatever is run, and nothing is sent', async () => {
  const sent = [];
  const watchApi = (r) => { if (r.url().includes('/api/v1/')) sent.push(r.url()); };
  page.on('request', watchApi);
  try {
    await setInputs(page, { legs: [[25, 0]], fields: { hotel: '40', powerTable: TABLE, battery: '5', batteryReserve: '100' } });
    assert.equal(await plan(page), 'problem');
    assert.equal(await page.isVisible('#batteryReserve-err'), true);
    assert.equal(await page.textContent('#batteryReserve-err'), 'must be at least 0 % and less than 100 % (got 100 %)');
    await setInputs(page, { fields: { batteryReserve: '-5' } });
    assert.equal(await plan(page), 'problem');
    assert.match(await page.textContent('#batteryReserve-err'), /at least 0 % .*\(got -5 %\)/);
    await setInputs(page, { fields: { batteryReserve: '20', envMax: '100', envRisk: '2' } });
    assert.equal(await plan(page), 'problem');
    assert.equal(await page.textContent('#envRisk-err'), 'must be greater than 0 and at most 1 (got 2)');
    assert.equal(await page.isVisible('#batteryReserve-err'), false);
    await page.screenshot({ path: `${ARTIFACTS}/web-energy-refused.png`, fullPage: true });
    assert.deepEqual(sent, [], 'no request for an input refused at its field');
    // Inside the bounds both are sent as typed (the reserve as its fraction).
    await setInputs(page, { fields: { batteryReserve: '99.5', envRisk: '1' } });
    assert.equal(await plan(page), 'ok');
    const res = await page.evaluate(() => window.heave.app.results.plan);
    assert.equal(res.request.battery_reserve_fraction, 0.995);
    assert.equal(res.request.envelope.max_breach_probability, undefined, 'a plan does not send it');
  } finally {
    page.off('request', watchApi);
    await setInputs(page, { fields: { hotel: '', powerTable: '', battery: '', batteryReserve: '', envMax: '', envRisk: '' } });
  }
});

// The envelope typed in feet is answered in feet: the API's refusals speak metres (its bounds, the
// value it got and the depths it compares), the page shows them in the unit the field is typed in.
test('an envelope typed in feet is refused in feet, not in the API metres', async () => {
  await page.selectOption('#depthUnit', 'ft');
  try {
    await setInputs(page, { legs: [[25, 0]], fields: { envMin: '20', envMax: '10' } });
    assert.equal(await plan(page), 'problem');
    assert.equal(await page.textContent('#envMax-err'), 'must be deeper than min_depth_m 20 ft (got 10 ft)');
    await setInputs(page, { fields: { envMin: '', envMax: '', envSeabed: '100', envAltitude: '-1' } });
    assert.equal(await plan(page), 'problem');
    assert.equal(await page.textContent('#envAltitude-err'), 'must be between 0 and 131233.5 ft (got -1 ft)');
    await setInputs(page, { fields: { envSeabed: '', envAltitude: '', envMax: '5' } });
    assert.equal(await plan(page), 'problem');
    assert.match(await page.textContent('#leg-0-depth-err'), /would reach 25 ft, deeper than the envelope's deepest allowed depth 5 ft/);
    await page.screenshot({ path: `${ARTIFACTS}/web-envelope-feet-refused.png` });
  } finally {
    await setInputs(page, { fields: { envMin: '', envMax: '', envSeabed: '', envAltitude: '' } });
    await page.selectOption('#depthUnit', 'm');
  }
  // In metres the API's message is shown as it is.
  await setInputs(page, { fields: { envMin: '20', envMax: '10' } });
  assert.equal(await plan(page), 'problem');
  assert.equal(await page.textContent('#envMax-err'), 'must be deeper than min_depth_m 20 m (got 10 m)');
  await setInputs(page, { fields: { envMin: '', envMax: '' } });
});
