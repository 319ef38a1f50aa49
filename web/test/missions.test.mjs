// Browser tests of the page's mission Import and Export (web/src/js/missions.js) against a real
// `heave serve`: a real ArduSub file picked in the file chooser fills the legs table with the legs the
// API reads and plans them; Export downloads exactly what POST /api/v1/export answers for the page's
// request (with the imported file's horizontal positions and home kept); a binary file is refused in
// the banner and leaves the legs as they were.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { BASE, pageErrors, launch, removeProfiles, firstPage, plan, open } from './lib.mjs';

const DATA = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'tests', 'data', 'missions');
const WPL = readFileSync(join(DATA, 'ardusub_sub_mission.txt'), 'utf8');

async function post(path, body, type) {
  const res = await fetch(new URL(path, BASE), { method: 'POST', headers: { 'Content-Type': type }, body });
  return { status: res.status, text: await res.text() };
}

let ctx, page;
before(async () => {
  ctx = await launch();
  page = await firstPage(ctx);
  await open(page);
});
after(async () => {
  await ctx?.close();
  removeProfiles();
});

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
    assert.match(await page.textContent('#mission-status'), new RegExp(`^Exported 5 legs as heave-mission\\.${ext}\\.`));
  }
  // The downloaded waypoint list keeps the file's positions and home: importing it gives them back.
  await page.selectOption('#mission-format', 'qgc-wpl');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#mission-export')]);
  const again = JSON.parse((await post('api/v1/import', readFileSync(await dl.path(), 'utf8'), 'text/plain')).text);
  assert.deepEqual(again.legs, imported.legs);
  assert.deepEqual(again.horizontal, imported.horizontal);
  assert.deepEqual(again.source.home, { latitude_deg: home.latitude_deg, longitude_deg: home.longitude_deg, altitude_m: 0 });
});

test('a binary file is refused in the banner and leaves the legs as they were', async () => {
  const before = await legsOnPage();
  await page.setInputFiles('#mission-file', { name: 'photo.png', mimeType: 'image/png', buffer: Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0]) });
  await page.waitForFunction(() => /refused/.test(document.getElementById('mission-status').textContent));
  assert.ok(await page.isVisible('#banner'));
  assert.match(await page.textContent('#banner'), /Import of photo\.png/);
  assert.match(await page.textContent('#banner'), /not text/);
  assert.deepEqual(await legsOnPage(), before);
  // An export at a rate over the bound names the parameter.
  await page.selectOption('#mission-format', 'csv');
  await page.fill('#mission-rate', '5000');
  await page.click('#mission-export');
  await page.waitForFunction(() => /^Export refused/.test(document.getElementById('mission-status').textContent));
  assert.match(await page.textContent('#banner'), /rate_hz/);
});

test('no uncaught errors', () => {
  assert.deepEqual(pageErrors, []);
});
