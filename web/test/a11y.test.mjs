// Accessibility and the phone layout, in headless Chromium: axe-core (the npm package, pinned in
// web/package.json, injected into the page) finds no serious or critical violation on any panel, at the
// laptop and the phone size; a skip link leads to the results; the focus is never hidden under the
// sticky action bar; a selected button shows its focus ring; Defaults can be undone; on a phone the
// page does not overflow sideways, tap targets are at least 24 px and an action brings the results into view;
// at 1366 and 390 px no label, option or placeholder of the form is cut.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { pageErrors, launch, firstPage, plan, open, setInputs, useBrowser, LAPTOP, ARTIFACTS } from './lib.mjs';

const require = createRequire(import.meta.url);
const AXE = require.resolve('axe-core/axe.min.js');
const PHONE = { width: 390, height: 844 };

let page;
useBrowser(LAPTOP, (p) => { page = p; });

// The serious and critical violations of the page as it is now: "rule: target, ..." lines.
async function violations(p) {
  if (!(await p.evaluate(() => typeof window.axe !== 'undefined'))) await p.addScriptTag({ path: AXE });
  const found = await p.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.filter((v) => ['serious', 'critical'].includes(v.impact))
      .map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 4).map((n) => n.target.join(' ')).join(', ')}`);
  });
  return found;
}

async function everyPanel(p, where) {
  for (const action of ['plan', 'simulate', 'compare', 'montecarlo']) {
    if (action === 'montecarlo') await p.fill('#mcRuns', '20');
    assert.equal(await plan(p, () => p.click(`#${action}`)), 'ok', `${where}: ${action}`);
    // The groups open too, so their inputs are checked.
    await p.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
    assert.deepEqual(await violations(p), [], `${where}, ${action} panel`);
  }
}

// What the form cuts: every visible label, legend, summary, heading, header cell and button whose text
// is wider than its box (scrollWidth > clientWidth: an ellipsis or a clipped word), every option of a
// select wider than the select less its arrow (20 px), every placeholder wider than its input (both
// measured with the element's own font on a canvas). A schedule of three legs with a speed limit and
// every group open: each input shown.
async function cutTexts(p) {
  await p.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  return p.evaluate(() => {
    const out = [];
    const shown = (e) => e.getClientRects().length > 0 && !e.closest('.sr-only');
    for (const e of document.querySelectorAll('#mission :is(label, legend, summary, h2, h3, th, button, .fold-title)')) {
      if (shown(e) && e.scrollWidth > e.clientWidth + 1) out.push(`${e.tagName.toLowerCase()} "${e.textContent.trim()}" ${e.scrollWidth} > ${e.clientWidth} px`);
    }
    const ctx = document.createElement('canvas').getContext('2d');
    const width = (e, text) => {
      const cs = getComputedStyle(e);
      ctx.font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      return ctx.measureText(text).width + parseFloat(cs.paddingLeft);
    };
    for (const e of document.querySelectorAll('#mission select')) {
      if (!shown(e)) continue;
      for (const o of e.options) if (width(e, o.text) + 20 > e.clientWidth + 1) out.push(`#${e.id} option "${o.text}" > ${e.clientWidth} px`);
    }
    for (const e of document.querySelectorAll('#mission input[placeholder]')) {
      const cs = getComputedStyle(e);
      if (shown(e) && e.placeholder && width(e, e.placeholder) + parseFloat(cs.paddingRight) > e.clientWidth + 1) out.push(`#${e.id} placeholder "${e.placeholder}" > ${e.clientWidth} px`);
    }
    return out;
  });
}

test('no label, option or placeholder of the form is cut (laptop, 1366 px)', async () => {
  await setInputs(page, { legs: [[20, 30], [5, 20], [12, 0]], fields: { maxSpeed: '0.35' } });
  assert.equal(await plan(page), 'ok');
  assert.equal(await page.getAttribute('#leg-0-vmax', 'placeholder'), '0.35', 'an empty leg speed limit shows the one it takes');
  assert.deepEqual(await cutTexts(page), [], 'cut at 1366 px');
  await setInputs(page, { legs: [[10, 0]], fields: { maxSpeed: '' } });
});

// The messages of a leg's inputs in the legs table: each visible one, its box and its lines, and where
// the inputs of its row sit against those of a row without an error.
async function legErrors(p) {
  return p.evaluate(() => [...document.querySelectorAll('#legs-body .err:not([hidden])')].map((e) => {
    const r = e.getBoundingClientRect();
    const row = e.closest('tr');
    const x = (tr) => [...tr.querySelectorAll('input')].map((i) => Math.round(i.getBoundingClientRect().left));
    const plain = [...row.parentElement.rows].find((tr) => !tr.querySelector('.err:not([hidden])'));
    return { id: e.id, width: r.width, lines: r.height / parseFloat(getComputedStyle(e).lineHeight), rect: [r.left, r.top, r.right, r.bottom],
      rowWidth: row.getBoundingClientRect().width, inputs: x(row), plainInputs: plain ? x(plain) : null, cut: e.scrollWidth > e.clientWidth + 1 };
  }));
}

// A leg's error in the legs table reads across its row (in its 75 px cell it was a column of broken
// words, 40 px wide and 31 lines at 1366 px), two errors of one row one under the other; the inputs
// stay in their columns, and axe finds nothing.
test("a leg's errors in the legs table read across the row, not in a narrow column (laptop, 1366 px)", async () => {
  await setInputs(page, { legs: [[20, 0], [5, 0], [12, 0]], fields: { envMax: '10' } });
  try {
    assert.equal(await plan(page), 'problem');
    const one = await legErrors(page);
    assert.deepEqual(one.map((e) => e.id), ['leg-0-depth-err']);
    // Two in one row and one in another: refused by the API's ranges in one answer.
    await setInputs(page, { fields: { envMax: '', 'leg-0-depth': '1e9', 'leg-1-dwell': '-5', 'leg-1-by': '-3' } });
    assert.equal(await plan(page), 'problem');
    const three = await legErrors(page);
    assert.deepEqual(three.map((e) => e.id), ['leg-0-depth-err', 'leg-1-dwell-err', 'leg-1-by-err']);
    mkdirSync(join(ARTIFACTS, 'screenshots'), { recursive: true });
    await page.locator('#fs-legs').screenshot({ path: join(ARTIFACTS, 'screenshots', 'legs-errors-1366.png') });
    for (const e of [...one, ...three]) {
      assert.ok(e.width >= 0.8 * e.rowWidth, `${e.id}: ${e.width} px wide in a row of ${e.rowWidth} px`);
      // (The envelope's message is 140 characters: four lines of a 285 px row; it was 31.)
      assert.ok(e.lines <= 4.2, `${e.id}: ${e.lines.toFixed(1)} lines`);
      assert.equal(e.cut, false, `${e.id} cut`);
      assert.ok(e.inputs.every((x, i) => Math.abs(x - e.plainInputs[i]) <= 2), `${e.id}: the row's inputs at ${e.inputs}, the others at ${e.plainInputs}`);
    }
    const [, a, b] = three.map((e) => e.rect);
    assert.ok(a[3] <= b[1] + 0.5 || b[3] <= a[1] + 0.5, `the two messages of leg 2 overlap: ${a} and ${b}`);
    assert.deepEqual(await violations(page), [], 'axe with the legs errors shown');
  } finally {
    await setInputs(page, { legs: [[10, 0]], fields: { envMax: '' } });
  }
});

test('axe-core: no serious or critical violation on any panel (laptop)', async () => {
  await everyPanel(page, 'laptop');
  // An error shown next to its field, and the banner, too.
  await page.click('label[for="tm-des"]');
  await page.fill('#uMin', '8');
  assert.equal(await plan(page), 'problem');
  assert.deepEqual(await violations(page), [], 'with a field error');
  await page.click('label[for="tm-act"]');
});

test('skip link, focus ring on a selected button, focus never under the sticky bar', async () => {
  await page.reload();
  await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.className), 'skip-link');
  assert.ok(await page.isVisible('.skip-link'), 'the skip link shows when focused');
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'results', 'it moves the focus to the results');
  // The selected tab, focused by the keyboard: an outline of at least 2 px.
  await page.focus('#tab-plan');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  const ring = await page.$eval('#tab-plan', (e) => ({ sel: e.getAttribute('aria-selected'), w: parseFloat(getComputedStyle(e).outlineWidth), s: getComputedStyle(e).outlineStyle }));
  assert.equal(ring.sel, 'true');
  assert.ok(ring.w >= 2 && ring.s !== 'none', `focus ring on the selected tab: ${JSON.stringify(ring)}`);
  const seg = await page.evaluate(() => {
    document.getElementById('vm-preset').focus();
    const l = document.querySelector('label[for="vm-preset"]');
    return getComputedStyle(l).boxShadow;
  });
  assert.match(seg, /inset/, 'the checked segment shows its focus ring');
  // Every input of the form, focused in turn, is not under the sticky action bar.
  const hidden = await page.evaluate(() => {
    const bar = document.getElementById('actions').getBoundingClientRect();
    const out = [];
    for (const e of document.querySelectorAll('#mission input:not([type="radio"]), #mission select')) {
      if (e.disabled || e.closest('[hidden]') || e.closest('details:not([open])')) continue;
      e.focus();
      const r = e.getBoundingClientRect();
      const barNow = document.getElementById('actions').getBoundingClientRect();
      if (getComputedStyle(document.getElementById('actions')).position === 'sticky' && r.bottom > barNow.top && r.top < barNow.bottom) out.push(e.id);
    }
    return { out, bar: bar.height };
  });
  assert.deepEqual(hidden.out, [], 'inputs hidden under the sticky action bar when focused');
});

test('Defaults can be undone', async () => {
  await setInputs(page, { legs: [[7, 0], [3, 5]], fields: { z0: 1 } });
  assert.equal(await plan(page), 'ok');
  const before = await page.evaluate(() => window.heave.app.results.plan.request);
  assert.equal(await plan(page, () => page.click('#reset-inputs')), 'ok');
  assert.match(await page.textContent('#link-status'), /reset to the defaults/);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'undo-defaults');
  assert.equal(await page.locator('#legs-body tr').count(), 1);
  assert.equal(await plan(page, () => page.click('#undo-defaults')), 'ok');
  assert.deepEqual(await page.evaluate(() => window.heave.app.results.plan.request), before, 'Undo plans the inputs from before');
  assert.equal(await page.inputValue('#leg-1-depth'), '3');
});

test('phone (390 x 844): no horizontal overflow, nothing of the form cut, tap targets of 24 px, results brought into view, axe clean', async () => {
  const pctx = await launch(PHONE);
  const p = await firstPage(pctx);
  await open(p);
  const layout = () => p.evaluate(() => {
    const small = [];
    for (const e of document.querySelectorAll('button, select, input, .seg label, a')) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || e.closest('[hidden]') || e.closest('details:not([open])') || (e.tagName === 'INPUT' && e.type === 'radio')) continue;
      if (r.width < 24 || r.height < 24) small.push(`${e.id || e.className || e.tagName} ${Math.round(r.width)}x${Math.round(r.height)}`);
    }
    return { overflow: document.documentElement.scrollWidth - document.documentElement.clientWidth, small };
  });
  let l = await layout();
  assert.ok(l.overflow <= 0, `horizontal overflow ${l.overflow} px`);
  assert.deepEqual(l.small, [], 'tap targets under 24 px');
  // The action bar is on screen at the top of the form, and Simulate brings the results into view.
  const bar = await p.$eval('#actions', (e) => e.getBoundingClientRect().bottom <= window.innerHeight + 1);
  assert.ok(bar, 'the action bar is reachable without scrolling past the form');
  assert.equal(await plan(p, () => p.click('#simulate')), 'ok');
  const top = await p.$eval('#results', (e) => e.getBoundingClientRect().top);
  assert.ok(Math.abs(top) < 5, `the results are scrolled into view (top at ${top} px)`);
  l = await layout();
  assert.ok(l.overflow <= 0, `horizontal overflow with a result: ${l.overflow} px`);
  await setInputs(p, { legs: [[20, 30], [5, 20], [12, 0]], fields: { maxSpeed: '0.35' } });
  assert.equal(await plan(p), 'ok');
  assert.deepEqual(await cutTexts(p), [], 'cut at 390 px');
  await setInputs(p, { legs: [[10, 0]], fields: { maxSpeed: '' } }); // (Compare takes one leg)
  await everyPanel(p, 'phone');
});

test('no uncaught errors in the pages', () => {
  assert.deepEqual(pageErrors, []);
});
