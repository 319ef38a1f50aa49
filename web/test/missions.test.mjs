// Browser tests of the page's mission Import and Export (web/src/js/missions.js) against a real
// `heave serve`: a real ArduSub file picked in the file chooser fills the legs table with the legs the
// API reads and plans them; Export downloads exactly what POST /api/v1/export answers for the page's
// request (with the imported file's horizontal positions and home kept); a binary file is refused in
// the banner and leaves the legs as they were.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { BASE, pageErrors, plan, useBrowser, LAPTOP } from './lib.mjs';

const DATA = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'tests', 'data', 'missions');
const WPL = readFileSync(join(DATA, 'ardusub_sub_mission.txt'), 'utf8');

async function post(path, body, type) {
  const res = await fetch(new URL(path, BASE), { method: 'POST', headers: { 'Content-Type': type }, body });
  return { status: res.status, text: await res.text() };
}

let page;
useBrowser(LAPTOP, (p) => { page = p; });

const legsOnPage = () => page.evaluate(() => [...document.querySelectorAll('#legs-body tr')].map((r) => [
  r.querySelector('[data-field="depth"]').value, r.querySelector('[data-field="dwell"]').value]));

test('Import: a real ArduSub mission fills the legs and is planned as /schedule', async () => {
  const imported = JSON.parse((await post('api/v1/import', WPL, 'text/plain')).text);
  const outcome = await plan(page, () => page.setInputFiles('#mission-file', { name: 'sub_mission.waypoints', mimeType: '', buffer: Buffer.from(WPL) }));
  assert.equal(outcome, 'ok');
  assert.deepEqual(await legsOnPage(), imported.legs.map((l) => [String(l.target_depth_m), String(l.dwell_s)]));
  assert.deepEqual(await legsOnPage(), [['50', '0'], ['50', '0'], ['50', '0'], ['25', '0'], ['0', '0']]);
  const sent = await page.evaluate(() => window.heave.app.results.plan);
  assert.equal(sent.endpoint, '/api/v1/schedule');
  assert.deepEqual(sent.request.legs, imported.legs);
  assert.match(await page.textContent('#mission-status'), /^Imported 5 legs from sub_mission\.waypoints \(qgc-wpl\); 1 item skipped/);
  assert.ok(await page.isVisible('#mission-details'));
  await page.click('#mission-details summary');
  const items = await page.$$eval('#mission-skipped li', (li) => li.map((x) => x.textContent));
  assert.ok(items[0].startsWith('line 2: home position:'), items[0]);
  assert.ok(items.some((t) => t.startsWith('line 6: MAV_CMD_NAV_LOITER_TURNS (18):')), items.join('\n'));
});

test('Export: each format downloads what the API answers for the page\'s request', async () => {
  const imported = JSON.parse((await post('api/v1/import', WPL, 'text/plain')).text);
  const request = await page.evaluate(() => window.heave.app.results.plan.request);
  const home = imported.source.home;
  for (const [format, ext, rate] of [['qgc-wpl', 'waypoints', ''], ['qgc-plan', 'plan', ''], ['moos', 'bhv', '0.5'], ['csv', 'csv', '2']]) {
    await page.selectOption('#mission-format', format);
    await page.fill('#mission-rate', rate);
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#mission-export')]);
    assert.equal(dl.suggestedFilename(), `heave-mission.${ext}`);
    const got = readFileSync(await dl.path(), 'utf8');
    const query = new URLSearchParams({ format });
    const body = { ...request };
    if (format.startsWith('qgc')) {
      body.horizontal = imported.horizontal;
      query.set('home_latitude_deg', String(home.latitude_deg));
      query.set('home_longitude_deg', String(home.longitude_deg));
    }
    if (rate) query.set('rate_hz', rate);
    const want = await post(`api/v1/export?${query}`, JSON.stringify(body), 'application/json');
    assert.equal(want.status, 200, want.text);
    assert.equal(got, want.text, format);
    if (format === 'csv' || format === 'qgc-wpl') assert.match(got, /\n# datum: /, `${ext} states its datum by default`);
    assert.match(await page.textContent('#mission-status'), new RegExp(`^Exported 5 legs as heave-mission\\.${ext}\\.`));
  }
  // Without '#' lines (the box unticked): the CSV and WPL downloads are the API's answers with
  // comments=false, the CSV starting with its header and the WPL list only its 12-field item lines.
  assert.ok(await page.isChecked('#mission-comments'), 'the datum and times are written by default');
  await page.uncheck('#mission-comments');
  for (const [format, ext] of [['csv', 'csv'], ['qgc-wpl', 'waypoints']]) {
    await page.selectOption('#mission-format', format);
    await page.fill('#mission-rate', '');
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#mission-export')]);
    const got = readFileSync(await dl.path(), 'utf8');
    const query = new URLSearchParams({ format });
    const body = { ...request };
    if (format === 'qgc-wpl') {
      body.horizontal = imported.horizontal;
      query.set('home_latitude_deg', String(home.latitude_deg));
      query.set('home_longitude_deg', String(home.longitude_deg));
    }
    query.set('comments', 'false');
    const want = await post(`api/v1/export?${query}`, JSON.stringify(body), 'application/json');
    assert.equal(got, want.text, `${ext} without comments`);
    assert.ok(!got.includes('#'), `${ext} without comments has no '#' line`);
    if (format === 'csv') assert.match(got, /^time_s,depth_m,/);
    else for (const line of got.trimEnd().split('\n').slice(1)) assert.equal(line.split('\t').length, 12, line);
  }
  await page.check('#mission-comments');
  // The downloaded waypoint list keeps the file's positions and home: importing it gives them back.
  await page.selectOption('#mission-format', 'qgc-wpl');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#mission-export')]);
  const again = JSON.parse((await post('api/v1/import', readFileSync(await dl.path(), 'utf8'), 'text/plain')).text);
  assert.deepEqual(again.legs, imported.legs);
  assert.deepEqual(again.horizontal, imported.horizontal);
  assert.deepEqual(again.source.home, { latitude_deg: home.latitude_deg, longitude_deg: home.longitude_deg, altitude_m: 0 });
});

// A waypoint list with DO_CHANGE_SPEED (written here: the real files set no speed): each leg's own
// speed limit goes into its row, the form's speed limit is cleared (a leg without its own would take
// it), depths and dwells are converted into the display unit (feet) and sent back in SI; Undo restores
// the legs before the import.
const SPEEDS = ['QGC WPL 110',
  '0\t1\t0\t16\t0\t0\t0\t0\t47.1\t8.5\t0\t1',
  '1\t0\t3\t178\t0\t0.4\t-1\t0\t0\t0\t0\t1',
  '2\t0\t3\t16\t12.5\t0\t0\t0\t47.1\t8.5\t-30.48\t1',
  '3\t0\t3\t178\t0\t-2\t-1\t0\t0\t0\t0\t1',
  '4\t0\t3\t16\t0\t0\t0\t0\t47.1\t8.5\t-3.048\t1', ''].join('\n');

test('Import: per-leg speed limits, display units and Undo', async () => {
  const imported = JSON.parse((await post('api/v1/import', SPEEDS, 'text/plain')).text);
  assert.deepEqual(imported.legs, [{ target_depth_m: 30.48, dwell_s: 12.5, max_speed_m_s: 0.4 }, { target_depth_m: 3.048, dwell_s: 0 }]);
  await page.selectOption('#depthUnit', 'ft');
  const before = await legsOnPage();
  await page.fill('#maxSpeed', '0.5');
  const outcome = await plan(page, () => page.setInputFiles('#mission-file', { name: 'speeds.waypoints', mimeType: '', buffer: Buffer.from(SPEEDS) }));
  assert.equal(outcome, 'ok');
  const rows = await page.evaluate(() => [...document.querySelectorAll('#legs-body tr')].map((r) =>
    ['depth', 'dwell', 'vmax', 'by'].map((f) => r.querySelector(`[data-field="${f}"]`).value)));
  // 30.48 m = 100 ft, 0.4 m/s = 1.312335958 ft/s (10 significant digits), 3.048 m = 10 ft.
  assert.deepEqual(rows, [['100', '12.5', '1.312335958', ''], ['10', '0', '', '']]);
  assert.equal(await page.inputValue('#maxSpeed'), '');
  assert.match(await page.textContent('#mission-status'), /1 leg with the file's speed limit; cleared: Speed limit ft\/s 0\.5\./);
  const sent = await page.evaluate(() => window.heave.app.results.plan.request);
  assert.equal(sent.max_speed_m_s, undefined);
  assert.equal(sent.legs.length, 2);
  for (const [i, want] of imported.legs.entries()) {
    for (const key of ['target_depth_m', 'dwell_s', 'max_speed_m_s']) {
      if (want[key] === undefined) assert.equal(sent.legs[i][key], undefined, `${i} ${key}`);
      else assert.ok(Math.abs(sent.legs[i][key] - want[key]) <= 1e-9 * Math.abs(want[key]), `${i} ${key}: ${sent.legs[i][key]}`);
    }
  }
  const items = await page.$$eval('#mission-skipped li', (li) => li.map((x) => x.textContent));
  assert.ok(items.some((t) => t.startsWith('line 3: MAV_CMD_DO_CHANGE_SPEED (178): max_speed_m_s 0.4')), items.join('\n'));
  await page.click('#undo');
  assert.deepEqual(await legsOnPage(), before);
  await page.selectOption('#depthUnit', 'm');
});

test('bad files and exports are refused where the fault is, the legs unchanged', async () => {
  const before = await legsOnPage();
  await page.setInputFiles('#mission-file', { name: 'photo.png', mimeType: 'image/png', buffer: Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0]) });
  await page.waitForFunction(() => /refused/.test(document.getElementById('mission-status').textContent));
  assert.ok(await page.isVisible('#banner'));
  assert.match(await page.textContent('#banner'), /Import of photo\.png/);
  assert.match(await page.textContent('#banner'), /not text/);
  assert.deepEqual(await legsOnPage(), before);
  // A truncated .plan: the JSON's own problem (400) in the banner.
  await page.setInputFiles('#mission-file', { name: 'cut.plan', mimeType: 'application/json', buffer: Buffer.from('{"fileType": "Plan", "mission": {"items": [') });
  await page.waitForFunction(() => /cut\.plan refused/.test(document.getElementById('mission-status').textContent));
  assert.match(await page.textContent('#banner'), /HTTP 400/);
  assert.deepEqual(await legsOnPage(), before);

  // A rate typed with a decimal comma is refused at its field, before any request.
  await page.selectOption('#mission-format', 'csv');
  await page.fill('#mission-rate', '2,5');
  await page.click('#mission-export');
  await page.waitForFunction(() => /^Export refused/.test(document.getElementById('mission-status').textContent));
  assert.ok(await page.isVisible('#mission-rate-err'));
  assert.equal(await page.getAttribute('#mission-rate', 'aria-invalid'), 'true');
  // A rate over the bound: the API's error, at the same field.
  await page.fill('#mission-rate', '5000');
  await page.click('#mission-export');
  await page.waitForFunction(() => /must be a number above 0 to 1000 Hz/.test(document.getElementById('mission-rate-err').textContent));
  // A leg above the surface cannot be a MOOS depth: the error is at that leg's depth.
  await page.fill('#mission-rate', '');
  await page.selectOption('#mission-format', 'moos');
  await page.fill('#leg-1-depth', '-2');
  await page.click('#mission-export');
  await page.waitForFunction(() => document.getElementById('leg-1-depth').getAttribute('aria-invalid') === 'true');
  assert.match(await page.textContent('#leg-1-depth-err'), /above the surface/);
  await page.fill('#leg-1-depth', before[1][0]);
});

test('no uncaught errors', () => {
  assert.deepEqual(pageErrors, []);
});
