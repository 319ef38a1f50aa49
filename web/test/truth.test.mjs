// Browser tests that the page shows the mission on screen and nothing else: every action sends
// exactly the inputs the form shows enabled and filled in (read from the page's DOM, not from the
// page's own table of fields), typed numbers are read as typed or refused at the field.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { pageErrors, launch, removeProfiles, firstPage, plan, open, setInputs } from './lib.mjs';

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

const act = (id) => plan(page, () => page.click(`#${id}`));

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

test('no uncaught errors in the page', () => {
  assert.deepEqual(pageErrors, []);
});
