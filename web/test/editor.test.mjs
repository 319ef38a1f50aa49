// Browser tests of the profile editor: per-leg speed limits and arrive-by times in the legs table and
// in the request, the table's insert / move / remove with undo and redo, the yo-yo generator, the
// handles on the depth plot (drag, keys, the bar of the selected leg), the display units and clock
// times (the Plan panel's cards and tables in them), and the page staying responsive while a 100-leg
// schedule is dragged (long tasks).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { dragUrl, dragLeg51, calibrate } from './drag.mjs';
import { pageErrors, plan, open, setInputs, apiPost, ARTIFACTS, BASE, runs, useBrowser, cardText, cardValue, sig4 } from './lib.mjs';

let page;
useBrowser({ width: 1366, height: 900 }, (p) => { page = p; });

const legsOf = () => page.evaluate(() => window.heave.app.state.legs.map((l) => ({ ...l })));
const request = () => page.evaluate(() => window.heave.app.results.plan?.request);
const result = () => page.evaluate(() => window.heave.app.results.plan?.result);
// Waits until every plan an edit asked for is drawn.
const settled = () => page.waitForFunction(() => !window.heave.editor.planning && document.documentElement.dataset.outcome !== undefined);
async function edit(action) {
  await action();
  await page.waitForFunction(() => !window.heave.editor.planning);
  await settled();
}
// A key on the focused handle; the redrawn plot's handle of the same leg takes the focus back.
async function handleKey(key) {
  await edit(() => page.keyboard.press(key));
  await page.waitForFunction(() => document.activeElement?.classList.contains('handle'));
}
const legFields = (legs) => legs.map((l) => [l.depth, l.dwell, l.vmax, l.by]);
// A mission in the URL: the REMUS-like preset, legs "depth:dwell:vmax:by".
const missionUrl = (legs, extra = '') => `${BASE}#veh=preset&preset=remus-like&thr=actuator&amin=-40&amax=40&margin=10&z0=0&v0=0&vmax=&by=&samples=400&legs=${legs}${extra}`;
async function load(legs, extra) {
  await page.goto('about:blank');
  await open(page, missionUrl(legs, extra));
  await settled();
}

test('per-leg speed limits and arrive-by times go into the schedule request, and the legs arrive by them', async () => {
  await load('10:20,3:5:0.15,15:0::200');
  const body = await request();
  assert.deepEqual(body.legs, [
    { target_depth_m: 10, dwell_s: 20 },
    { target_depth_m: 3, dwell_s: 5, max_speed_m_s: 0.15 },
    { target_depth_m: 15, dwell_s: 0, arrive_by_s: 200 },
  ]);
  const r = await result();
  assert.ok(Math.abs(r.legs[2].arrival - 200) < 1e-6, `leg 3 arrives at ${r.legs[2].arrival}`);
  assert.equal(r.legs[1].plan.speed_limit_m_s, 0.15);
  // The same legs planned one by one through /plan give the same plans (the API's own check).
  const alone = await apiPost('/api/v1/plan', { vehicle: { preset: 'remus-like' }, thrust: { actuator_min_n: -40, actuator_max_n: 40, margin_n: 10 },
    start: { depth_m: 3, velocity_m_s: 0 }, target_depth_m: 15, arrive_by_s: 200 - r.legs[2].start, samples: 0 });
  assert.equal(alone.status, 200);
  assert.ok(Math.abs(alone.body.plan.duration_s - r.legs[2].plan.duration_s) < 1e-9);
  // The legs table shows the deadline and its slack.
  const by = await page.textContent('#legs-table tr[data-leg="2"] [data-col="by"]');
  assert.match(by, /200 s \(slack (-?0|0\.0+) s\)/);
  // A deadline the leg cannot meet is refused at that leg's input, with the API's reason.
  await page.fill('#leg-2-by', '60');
  assert.equal(await plan(page), 'problem');
  assert.equal(await page.getAttribute('#leg-2-by', 'aria-invalid'), 'true');
  assert.match(await page.textContent('#leg-2-by-err'), /earliest/);
  // One leg: the per-leg inputs are disabled (the request's speed limit and arrive-by apply).
  await load('10:0');
  for (const f of ['dwell', 'vmax', 'by']) assert.equal(await page.isDisabled(`#leg-0-${f}`), true, f);
});

test('the legs table inserts, moves and removes legs, re-plans at once, and undo / redo step back and forth', async () => {
  await load('10:1,20:2,30:3');
  const n0 = await runs(page);
  await edit(() => page.click('#legs-body tr:nth-child(1) .leg-insert'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '10', '20', '30']);
  await edit(() => page.click('#legs-body tr:nth-child(4) .leg-up'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '10', '30', '20']);
  await edit(() => page.click('#legs-body tr:nth-child(2) .leg-down'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '30', '10', '20']);
  await edit(() => page.click('#legs-body tr:nth-child(3) .remove-leg'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '30', '20']);
  assert.ok(await runs(page) > n0, 'the edits re-planned');
  assert.deepEqual((await request()).legs.map((l) => l.target_depth_m), [10, 30, 20], 'the plan shown is of the edited legs');
  // Undo four times: back to the start; redo twice.
  for (let i = 0; i < 4; i += 1) await edit(() => page.click('#undo'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '20', '30']);
  assert.equal(await page.isDisabled('#undo'), true);
  await edit(() => page.click('#redo'));
  await edit(() => page.click('#redo'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '10', '30', '20']);
  // The keyboard: Ctrl+Z and Ctrl+Shift+Z outside a text field.
  await page.focus('#redo');
  await edit(() => page.keyboard.press('Control+z'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '10', '20', '30']);
  await edit(() => page.keyboard.press('Control+Shift+z'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10', '10', '30', '20']);
  assert.deepEqual((await request()).legs.map((l) => l.target_depth_m), [10, 10, 30, 20]);
  // A typed edit is one step of the history too.
  await page.fill('#leg-0-depth', '12');
  await page.press('#leg-0-depth', 'Tab');
  await edit(() => page.click('#undo'));
  assert.equal((await legsOf())[0].depth, '10');
});

test('the yo-yo generator fills the legs table, and refuses bad inputs at their fields', async () => {
  await load('10:0');
  await page.click('#d-yoyo summary');
  await page.fill('#yoyoTop', '5');
  await page.fill('#yoyoBottom', '40');
  await page.fill('#yoyoCycles', '3');
  await page.fill('#yoyoDwell', '10');
  await page.fill('#yoyoVmax', '0.3');
  await edit(() => page.click('#yoyo-fill'));
  const legs = await legsOf();
  assert.deepEqual(legFields(legs), Array.from({ length: 3 }, () => [['40', '10', '0.3', ''], ['5', '10', '0.3', '']]).flat());
  const r = await result();
  assert.equal(r.legs.length, 6);
  assert.deepEqual(r.legs.map((l) => l.target), [40, 5, 40, 5, 40, 5]);
  assert.ok(r.legs.every((l) => l.plan.peak_speed_m_s <= 0.3 + 1e-12));
  // Undo restores the legs it replaced.
  await edit(() => page.click('#undo'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10']);
  // Bad inputs: named at their fields, the legs untouched.
  await page.fill('#yoyoBottom', '2');
  await page.fill('#yoyoCycles', '600');
  await page.click('#yoyo-fill');
  assert.match(await page.textContent('#yoyoBottom-err'), /deeper than the top/);
  assert.match(await page.textContent('#yoyoCycles-err'), /1200 legs/);
  assert.equal(await page.getAttribute('#yoyoCycles', 'aria-invalid'), 'true');
  await page.fill('#yoyoCycles', '2,5');
  await page.click('#yoyo-fill');
  assert.match(await page.textContent('#yoyoCycles-err'), /whole number/);
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['10']);
});

// The centre of a handle on the page.
async function handleAt(kind, leg) {
  const b = await page.locator(`.handle-${kind}[data-leg="${leg}"]`).boundingBox();
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

test('dragging a handle on the depth plot sets the leg\'s depth or dwell and re-plans while dragging', async () => {
  await load('10:20,3:5,15:0');
  const before = await runs(page);
  const p = await handleAt('depth', 0);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k += 1) {
    await page.mouse.move(p.x, p.y + 5 * k);
    await page.waitForTimeout(40);
  }
  await page.mouse.up();
  await settled();
  const legs = await legsOf();
  const depth = Number(legs[0].depth);
  assert.ok(depth > 11 && depth < 20, `dragged down to ${depth} m`);
  assert.ok(await runs(page) >= before + 2, 're-planned during the drag, not only at its end');
  // The plan on screen is of the dragged depth, and its handle sits where the leg arrives.
  const r = await result();
  assert.equal(r.legs[0].target, depth);
  const after = await handleAt('depth', 0);
  assert.ok(Math.abs(after.y - (p.y + 40)) < 4, `handle at ${after.y}, pointer left at ${p.y + 40}`);
  // The whole drag is one step of the history.
  await edit(() => page.click('#undo'));
  assert.equal((await legsOf())[0].depth, '10');
  // The dwell's handle: dragged right, the dwell grows by the time under the pointer.
  const d = await handleAt('dwell', 1);
  await page.mouse.move(d.x, d.y);
  await page.mouse.down();
  await page.mouse.move(d.x + 20, d.y, { steps: 4 });
  await page.mouse.move(d.x + 40, d.y, { steps: 4 });
  await page.mouse.up();
  await settled();
  const dwell = Number((await legsOf())[1].dwell);
  assert.ok(dwell > 5, `dwell ${dwell} s`);
  assert.equal((await result()).legs[1].dwell, dwell);
});

test('a focused handle takes the arrow keys and Delete; the bar moves, inserts and deletes the selected leg; Shift+click inserts', async () => {
  await load('10:20,3:5,15:0');
  await page.focus('.handle-depth[data-leg="1"]');
  await handleKey('ArrowDown');
  assert.equal((await legsOf())[1].depth, '4');
  await handleKey('Shift+ArrowUp');
  assert.equal((await legsOf())[1].depth, '-6');
  assert.equal((await result()).legs[1].target, -6);
  await page.focus('.handle-dwell[data-leg="0"]');
  await handleKey('ArrowRight');
  assert.equal((await legsOf())[0].dwell, '21');
  assert.match(await page.textContent('#edit-leg'), /Leg 1 of 3/);
  await edit(() => page.click('#edit-later'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['-6', '10', '15']);
  await edit(() => page.click('#edit-insert'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['-6', '10', '10', '15']);
  await edit(() => page.click('#edit-delete'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['-6', '10', '15']);
  await page.focus('.handle-depth[data-leg="2"]');
  await edit(() => page.keyboard.press('Delete'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['-6', '10']);
  // Shift+click on the plot, late in the schedule: a leg after the last one, at the depth clicked.
  const box = await page.locator('figure[data-key="depth"] .u-over').boundingBox();
  const r = await result();
  const t = r.legs[1].start + 0.5 * (r.duration - r.legs[1].start); // late in the schedule: in leg 2
  const x = box.x + (t / r.duration) * box.width;
  await page.keyboard.down('Shift');
  await edit(() => page.mouse.click(x, box.y + 0.3 * box.height));
  await page.keyboard.up('Shift');
  const legs = await legsOf();
  assert.equal(legs.length, 3);
  assert.ok(Number(legs[2].depth) > -8 && Number(legs[2].depth) < 10, `inserted at ${legs[2].depth}`);
});

test('units: feet and mm:ss are typed, converted to SI in the request, shown in the answer, and a clock runs from the mission start', async () => {
  await load('10:90,20:0::300');
  await edit(() => page.selectOption('#depthUnit', 'ft'));
  assert.deepEqual(legFields(await legsOf()), [['32.80839895', '90', '', ''], ['65.6167979', '0', '', '300']]);
  assert.equal(await page.textContent('#fs-legs thead [data-unit="depth"]'), 'ft');
  let body = await request();
  assert.ok(Math.abs(body.legs[0].target_depth_m - 10) < 1e-8 && Math.abs(body.legs[1].target_depth_m - 20) < 1e-8);
  await edit(() => page.selectOption('#timeUnit', 'mmss'));
  assert.deepEqual(legFields(await legsOf()), [['32.80839895', '1:30', '', ''], ['65.6167979', '0:00', '', '5:00']]);
  await page.fill('#leg-0-depth', '100');
  await page.fill('#leg-0-dwell', '2:05.5');
  await page.fill('#leg-1-vmax', '1');
  assert.equal(await plan(page), 'ok');
  body = await request();
  assert.deepEqual(body.legs, [{ target_depth_m: 30.48, dwell_s: 125.5 }, { target_depth_m: 65.6167979 * 0.3048, dwell_s: 0, max_speed_m_s: 0.3048, arrive_by_s: 300 }]);
  // A time that is not one is refused at its field.
  await page.fill('#leg-0-dwell', '2:75');
  assert.equal(await plan(page), 'problem');
  assert.match(await page.textContent('#leg-0-dwell-err'), /below 60/);
  await page.fill('#leg-0-dwell', '2:05.5');
  // Back to metres and seconds: the values typed come back as they were.
  await edit(() => page.selectOption('#depthUnit', 'm'));
  await edit(() => page.selectOption('#timeUnit', 's'));
  assert.deepEqual(legFields(await legsOf()), [['30.48', '125.5', '', ''], ['20', '0', '0.3048', '300']]);
  // A value whose 10-digit conversion does not convert back to its text (50 m -> 164.0419948 ft ->
  // 50.00000002 m) comes back as typed; an edit made in feet is converted, not replaced by the old text.
  await page.fill('#leg-0-depth', '50');
  await page.fill('#leg-1-depth', '89.7089424');
  await edit(() => page.selectOption('#depthUnit', 'ft'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['164.0419948', '294.3206772']);
  await page.fill('#leg-1-depth', '100');
  await edit(() => page.selectOption('#depthUnit', 'm'));
  assert.deepEqual((await legsOf()).map((l) => l.depth), ['50', '30.48']);
  await page.fill('#leg-0-depth', '30.48');
  await page.fill('#leg-1-depth', '20');
  // The clock: arrivals from 09:30 in the legs table.
  await page.fill('#missionStart', '09:30');
  await edit(() => page.press('#missionStart', 'Tab'));
  const clock = JSON.parse(await page.getAttribute('#legs-table tr[data-leg="1"] [data-col="clock"]', 'data-value'));
  assert.equal(clock[2], '09:35:00');
  await page.fill('#missionStart', '9h30');
  await page.press('#missionStart', 'Tab');
  assert.match(await page.textContent('#missionStart-err'), /HH:MM/);
  // The units travel in the link.
  await page.fill('#missionStart', '');
  await page.selectOption('#depthUnit', 'ft');
  await settled();
  assert.match(await page.evaluate(() => location.hash), /du=ft/);
});

// m:ss(.s) or h:mm:ss(.s) read back into seconds (the test's own reading, not the page's).
const clockSeconds = (text) => text.split(':').reduce((acc, x) => acc * 60 + Number(x), 0);
// A number followed by an SI unit of length, speed or time ("25.04 s", "10 m", "0.35 m/s").
const SI_QUANTITY = /\d\s*(m\/s|m|s)(?![\w/²·])/;

test('the Plan panel follows the display units: cards, legs and feasibility tables, envelope and variant notes in ft and mm:ss', async () => {
  await load('20:30,5:20,12:0', '&emax=60');
  await page.fill('#maxSpeed', '0.35');
  assert.equal(await plan(page), 'ok');
  await plan(page, () => page.click('#keep-variant'));
  await edit(() => page.selectOption('#depthUnit', 'ft'));
  await edit(() => page.selectOption('#timeUnit', 'mmss'));
  assert.equal(await page.inputValue('#envMax'), '196.8503937', 'the envelope is typed in feet too');
  const res = await page.evaluate(() => ({ request: window.heave.app.results.plan.request, response: window.heave.app.results.plan.response }));
  assert.ok(Math.abs(res.request.envelope.max_depth_m - 60) < 1e-7, 'and sent in metres');
  const ft = (m) => sig4(m / 0.3048);
  const sched = res.response.schedule, f = res.response.feasibility;
  // The legs table: its headers name the display units, its cells are in them.
  const heads = await page.$$eval('#legs-table thead th', (ths) => ths.map((th) => th.textContent));
  for (const h of ['Target (ft)', 'Start (mm:ss)', 'Arrival (mm:ss)', 'Travel (mm:ss)', 'Dwell (mm:ss)', 'End (mm:ss)', 'Switches (mm:ss)', 'Peak (ft/s)']) assert.ok(heads.includes(h), `header ${h} in ${heads}`);
  for (const h of heads) assert.doesNotMatch(h, /\((m|s|m\/s)\)/, `header ${h}`);
  const rows = await page.$$eval('#legs-table tbody tr', (trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent)));
  sched.legs.forEach((l, i) => {
    const [target, start, arrival, travel, dwell, end, , switches, peak] = rows[i];
    assert.equal(target, ft(l.target_depth_m), `leg ${i + 1} target`);
    assert.equal(peak, ft(l.plan.peak_speed_m_s), `leg ${i + 1} peak speed`);
    for (const [text, t] of [[start, l.start_s], [arrival, l.arrival_s], [travel, l.plan.duration_s], [dwell, l.dwell_s], [end, l.end_s]]) {
      assert.match(text, /^\d+:\d\d(\.\d)?$/, `leg ${i + 1}: ${text} as m:ss`);
      assert.ok(Math.abs(clockSeconds(text) - t) <= 0.05, `leg ${i + 1}: ${text} for ${t} s`);
    }
    switches.split(', ').forEach((text, k) => assert.ok(Math.abs(clockSeconds(text) - (l.start_s + l.plan.switch_times_s[k])) <= 0.05, `switch ${text}`));
  });
  // The cards.
  const duration = await cardText(page, 'duration');
  assert.ok(Math.abs(clockSeconds(duration) - sched.duration_s) <= 0.05, `duration card ${duration} for ${sched.duration_s} s`);
  assert.equal(await cardText(page, 'peak'), `${ft(Math.max(...sched.legs.map((l) => l.plan.peak_speed_m_s)))} ft/s`);
  assert.equal(await cardValue(page, 'duration'), sched.duration_s, 'the card keeps the SI value');
  // The feasibility table.
  const feas = (row) => page.$$eval(`#feas-table tr[data-row="${row}"] > *`, (cells) => cells.map((c) => c.textContent));
  assert.deepEqual(await feas('terminal'), ['Terminal speed ft/s', ft(f.descent.terminal_speed_m_s), ft(f.ascent.terminal_speed_m_s)]);
  const cruise = (dir) => (dir.speed_limit_binds ? ft(dir.cruise_threshold_m) : '—');
  assert.ok(f.descent.speed_limit_binds || f.ascent.speed_limit_binds, 'the 0.35 m/s limit binds one way at least');
  assert.deepEqual((await feas('cruise-threshold')).slice(1), [cruise(f.descent), cruise(f.ascent)]);
  assert.equal((await feas('length'))[1], ft(f.length_scale_m));
  // Nothing of the panel's text is left in metres or seconds (forces stay N).
  const envelope = await page.textContent('#panel-plan .envelope-note');
  assert.match(envelope, /ft/);
  assert.match(await page.textContent('#variant-note'), /B: 3 legs, \d+:\d\d/);
  for (const sel of ['#summary', '#panel-plan .envelope-note', '#variant-note', '#legs-table', '#feas-table', '#legs-info']) {
    const text = await page.textContent(sel);
    assert.doesNotMatch(text, SI_QUANTITY, `${sel}: ${text}`);
  }
  await plan(page, () => page.click('#clear-variant'));
  await edit(() => page.selectOption('#depthUnit', 'm'));
  await edit(() => page.selectOption('#timeUnit', 's'));
});

// Long tasks and latencies are measured and written, not asserted: they are wall-clock figures of a
// shared machine (docs/web.md gives them with the calibration, test/drag.mjs).
test('dragging a leg of a 100-leg schedule at the default samples: plans drawn during the drag, long tasks measured', async () => {
  await page.goto('about:blank');
  await open(page, dragUrl(BASE));
  await settled();
  assert.equal((await result()).legs.length, 100);
  assert.equal((await request()).samples, 400, 'the page default');
  const { longTasks, latencies, replans } = await dragLeg51(page);
  const sorted = [...latencies].sort((a, b) => a - b);
  const calibration = await calibrate(page);
  const figures = {
    legs: 100, samples: 400, pointer_moves: 30, plans_drawn: latencies.length, calibration_ms: calibration,
    edit_to_replot_ms: { median: sorted[Math.floor(sorted.length / 2)], max: sorted[sorted.length - 1] },
    long_tasks_ms: longTasks,
  };
  mkdirSync(ARTIFACTS, { recursive: true });
  writeFileSync(join(ARTIFACTS, 'editor-timing.json'), `${JSON.stringify(figures, null, 2)}\n`);
  console.log(`editor: ${JSON.stringify(figures)}`);
  // Serialised re-planning: several plans drawn while the pointer moves, never more than were asked for.
  assert.ok(latencies.length >= 2, `plans drawn during the drag: ${latencies.length} (${replans} requested)`);
  assert.ok(latencies.length <= replans);
  // The plan on screen at the end is of the legs the drag left.
  const legsNow = await legsOf();
  assert.equal((await result()).legs[50].target, Number(legsNow[50].depth));
});

test('saved vehicles: save the vehicle and thrust shown under a name, use it later (sent as coefficients), delete it', async () => {
  await load('10:0');
  await page.waitForFunction(() => window.heave.app.vehicles.length > 0);
  await page.fill('#vehicleName', '');
  await page.click('#save-vehicle');
  assert.match(await page.textContent('#vehicleName-err'), /name/);
  // The preset, saved as its coefficients, with designed thrust bounds.
  await setInputs(page, { thrust: 'designed', fields: { uMin: '-25', uMax: '35' } });
  await page.fill('#vehicleName', 'REMUS, trimmed');
  await page.click('#save-vehicle');
  assert.equal(await page.isHidden('#vehicleName-err'), true);
  // Another vehicle typed in, saved too.
  await setInputs(page, { vehicle: 'coefficients', thrust: 'actuator', fields: { a: '150', b: '120', n: '10', actMin: '-80', actMax: '120', margin: '10' } });
  await page.fill('#vehicleName', 'work ROV');
  await page.click('#save-vehicle');
  assert.deepEqual(await page.$$eval('#savedVehicle option', (o) => o.map((x) => x.value)), ['work ROV', 'REMUS, trimmed']);
  // Using the first: its inputs come back and the plan is made with them.
  await page.selectOption('#savedVehicle', 'REMUS, trimmed');
  assert.equal(await plan(page, () => page.click('#use-vehicle')), 'ok');
  const body = await request();
  assert.deepEqual(body.vehicle, { inertia_kg: 65.979, drag_kg_per_m: 131, net_buoyancy_n: 7 });
  assert.deepEqual(body.thrust, { min_n: -25, max_n: 35 });
  // Kept across a reload (localStorage), and deleted.
  await page.reload();
  await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
  assert.equal(await page.locator('#savedVehicle option').count(), 2);
  await page.selectOption('#savedVehicle', 'work ROV');
  await page.click('#delete-vehicle');
  assert.deepEqual(await page.$$eval('#savedVehicle option', (o) => o.map((x) => x.value)), ['REMUS, trimmed']);
  // Inputs that are not numbers are not saved.
  await setInputs(page, { vehicle: 'coefficients', fields: { a: '2,5' } });
  await page.fill('#vehicleName', 'bad');
  await page.click('#save-vehicle');
  assert.match(await page.textContent('#vehicleName-err'), /must be numbers/);
  assert.equal(await page.locator('#savedVehicle option').count(), 1);
});

test('a second plan variant is overlaid on the same axes, and the note compares the two', async () => {
  await load('40:30,5:0');
  const fastest = await result();
  await plan(page, () => page.click('#keep-variant'));
  await page.fill('#maxSpeed', '0.2');
  assert.equal(await plan(page), 'ok');
  const limited = await result();
  // Each plot carries B's curve as its last series, with the variant's own points (none lost).
  const plotted = await page.evaluate(() => window.heave.plots.charts.map((u) => ({
    key: u.root.closest('figure').dataset.key, labels: u.series.map((s) => s.label), n: u.data[0].length,
    b: u.data[u.data.length - 1].filter((v) => v !== null).length, a: u.data[1].filter((v) => v !== null).length,
  })));
  assert.deepEqual(plotted.map((p) => p.key), ['depth', 'velocity', 'acceleration', 'thrust']);
  for (const p of plotted) {
    assert.equal(p.labels[p.labels.length - 1], 'B', p.key);
    assert.equal(p.a + p.b, p.n, `${p.key}: the merged axis holds both curves' points`);
  }
  const depthB = await page.evaluate(() => {
    const u = window.heave.plots.charts[0];
    const last = u.data.length - 1;
    const pts = u.data[0].map((t, i) => [t, u.data[last][i]]).filter(([, v]) => v !== null);
    return pts[pts.length - 1];
  });
  assert.ok(Math.abs(depthB[0] - fastest.duration) < 1e-9 && depthB[1] === 5, `B ends at its own arrival: ${depthB}`);
  const note = JSON.parse(await page.getAttribute('#variant-note', 'data-value'));
  assert.equal(note.a.duration, limited.duration);
  assert.equal(note.b.duration, fastest.duration);
  assert.ok(limited.duration > fastest.duration);
  assert.match(await page.textContent('#variant-note'), /B: 2 legs/);
  assert.equal(await plan(page, () => page.click('#clear-variant')), 'ok');
  assert.equal(await page.isHidden('#variant-note'), true);
  assert.ok((await page.evaluate(() => window.heave.plots.charts[0].series.map((s) => s.label))).every((l) => l !== 'B'));
});

test('the mission brief prints the profile, the legs with times, feasibility, energy, vehicle and date', async () => {
  await load('40:30:0.3,5:0::200', '&du=ft&tu=mmss&t0=09:30');
  await page.evaluate(() => window.heave.buildBrief(undefined, new Date('2026-12-18T10:00:00Z')));
  await page.emulateMedia({ media: 'print' });
  try {
    assert.equal(await page.isVisible('#brief'), true);
    assert.equal(await page.isVisible('#mission'), false, 'only the brief prints');
    assert.match(await page.textContent('#brief [data-brief="date"]'), /2026-12-18 10:00 UTC · mission start 09:30/);
    assert.match(await page.textContent('#brief [data-brief="vehicle"]'), /REMUS-like.*designed thrust -30 … 30 N/);
    assert.match(await page.textContent('#brief [data-brief="units"]'), /depths in ft, speeds in ft\/s, times in mm:ss/);
    assert.doesNotMatch(await page.textContent('#brief'), /null|undefined|NaN/, 'no missing value printed');
    const r = await result();
    // The legs: times since the start and on the clock, in the display units, from the plan's own numbers.
    const cell = (leg, col) => page.textContent(`#brief .brief-legs tr[data-leg="${leg}"] [data-col="${col}"]`);
    assert.equal(await cell(0, 'target'), String(Number((40).toFixed(4))));
    assert.equal(await cell(1, 'arrival'), '3:20 · 09:33:20');
    assert.equal(await cell(0, 'limit'), '0.3 ft/s');
    assert.match(await cell(1, 'by'), /^3:20 \(0:00\)$/);
    const end0 = r.legs[0].end;
    const mm = `${Math.floor(end0 / 60)}:${(end0 % 60).toFixed(1).padStart(4, '0')}`;
    assert.ok((await cell(0, 'end')).startsWith(mm.replace(/\.0$/, '')), `${await cell(0, 'end')} vs ${mm}`);
    assert.match(await page.textContent('#brief [data-row="impulse"]'), new RegExp(`${Math.round(r.energy.impulse)}`));
    assert.match(await page.textContent('#brief [data-row="terminal"]'), /ft\/s/);
    // The profile is the depth plot as drawn (an image of it).
    const img = await page.evaluate(() => { const i = document.querySelector('#brief img.brief-profile'); return { w: i.naturalWidth, src: i.src.slice(0, 22) }; });
    assert.equal(img.src, 'data:image/png;base64,');
    assert.ok(img.w > 300);
    mkdirSync(join(ARTIFACTS, 'screenshots'), { recursive: true });
    await page.screenshot({ path: join(ARTIFACTS, 'screenshots', 'brief-print.png'), fullPage: true });
    const pdf = await page.pdf({ format: 'A4' });
    writeFileSync(join(ARTIFACTS, 'brief.pdf'), pdf);
    assert.ok(pdf.length > 20000 && pdf.subarray(0, 5).toString() === '%PDF-', `a PDF of ${pdf.length} bytes`);
  } finally {
    await page.emulateMedia({ media: 'screen' });
  }
  assert.equal(await page.isVisible('#brief'), false, 'hidden on screen');
});

test('screenshots of the editor (docs/web.md)', async () => {
  await load('40:30:0.8,5:30,40:30,5:30,40:30,5:0::720', '&du=ft&tu=mmss&t0=09:30');
  await plan(page, () => page.click('#keep-variant'));
  await page.fill('#leg-1-vmax', '');
  await page.fill('#maxSpeed', '0.6');
  await plan(page);
  await page.focus('.handle-depth[data-leg="2"]');
  await page.waitForTimeout(200);
  mkdirSync(join(ARTIFACTS, 'screenshots'), { recursive: true });
  await page.screenshot({ path: join(ARTIFACTS, 'screenshots', 'editor-1366x900.png') });
  assert.ok(await page.locator('.handle').count() >= 12);
});

test('no page errors', () => {
  assert.deepEqual(pageErrors, []);
});
