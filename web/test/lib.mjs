// Shared by the browser tests: a fresh Chromium profile per launch, the API asked directly, and the
// page's "answer shown" signal (<html data-runs data-outcome>).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { before, after } from 'node:test';
import { chromium } from 'playwright-core';

export const BASE = process.env.HEAVE_URL;
if (!BASE) throw new Error('set HEAVE_URL to a running heave serve (scripts/test_web.sh does)');
const CHROMIUM = process.env.HEAVE_CHROMIUM || '/usr/bin/chromium';
const REPO = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const ARTIFACTS = process.env.HEAVE_ARTIFACTS || join(REPO, 'artifacts');
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
export const LAPTOP = { width: 1366, height: 768 };
export const TABLET = { width: 768, height: 1024 };

const profiles = [];
const contexts = []; // every context launched: closed after the file's tests, also when one fails
export const pageErrors = [];

// A fresh browser profile (empty localStorage and cache) each time.
export async function launch(viewport = LAPTOP) {
  const dir = mkdtempSync(join(tmpdir(), 'heave-web-test-'));
  profiles.push(dir);
  const ctx = await chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM, headless: true, args: ARGS, viewport, acceptDownloads: true,
  });
  contexts.push(ctx);
  ctx.on('page', watch);
  ctx.pages().forEach(watch);
  return ctx;
}
function watch(page) {
  page.on('pageerror', (e) => pageErrors.push(`${page.url()}: ${e.message}`));
}
export function removeProfiles() {
  for (const d of profiles) rmSync(d, { recursive: true, force: true });
}
export async function firstPage(ctx) {
  return ctx.pages()[0] ?? ctx.newPage();
}

// The browser of a test file: before its tests, a fresh profile at `viewport` and its first page with
// the page opened (its first plan shown), handed to `ready(page, ctx)`; after them, every context the
// file launched is closed (a test's own second profile too, also when the test failed) and the
// profiles are removed.
export function useBrowser(viewport, ready) {
  before(async () => {
    const ctx = await launch(viewport);
    const page = await firstPage(ctx);
    await open(page);
    ready(page, ctx);
  });
  after(async () => {
    for (const c of contexts.splice(0)) await c.close().catch(() => {});
    removeProfiles();
  });
}

export async function apiPost(path, body) {
  const res = await fetch(new URL(path, BASE), { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  return { status: res.status, body: await res.json() };
}

export const runs = async (page) => Number((await page.getAttribute('html', 'data-runs')) ?? 0);

// Performs `action` (default: click Plan) and waits until the page has shown the answer.
export async function plan(page, action = () => page.click('#plan')) {
  const n = await runs(page);
  await action();
  await page.waitForFunction((k) => Number(document.documentElement.dataset.runs ?? 0) > k, n);
  return page.getAttribute('html', 'data-outcome');
}

export async function open(page, url = BASE) {
  await page.goto(url);
  await page.waitForFunction(() => Number(document.documentElement.dataset.runs ?? 0) > 0);
}

// Sets the inputs a test names; vehicle and thrust forms by their radio labels, legs by rows.
export async function setInputs(page, { vehicle, thrust, fields = {}, legs }) {
  if (vehicle) await page.click(`label[for="${{ preset: 'vm-preset', coefficients: 'vm-coef', physical: 'vm-phys' }[vehicle]}"]`);
  if (thrust) await page.click(`label[for="${{ actuator: 'tm-act', designed: 'tm-des' }[thrust]}"]`);
  if (legs) {
    while ((await page.locator('#legs-body tr').count()) < legs.length) await page.click('#add-leg');
    while ((await page.locator('#legs-body tr').count()) > legs.length) await page.locator('.remove-leg').last().click();
    for (const [i, [depth, dwell]] of legs.entries()) {
      await page.fill(`#leg-${i}-depth`, String(depth));
      if (legs.length > 1) await page.fill(`#leg-${i}-dwell`, String(dwell));
    }
  }
  for (const [id, v] of Object.entries(fields)) await page.fill(`#${id}`, String(v));
}

// Sets simulation inputs by id: opens the collapsed group first; selects by value, checkboxes by bool.
export async function setSimInputs(page, fields) {
  for (const [id, v] of Object.entries(fields)) {
    const kind = await page.evaluate((i) => {
      const e = document.getElementById(i);
      for (let d = e.closest('details'); d; d = d.parentElement?.closest('details')) d.open = true;
      return e.tagName === 'SELECT' ? 'select' : e.type;
    }, id);
    if (kind === 'select') await page.selectOption(`#${id}`, String(v));
    else if (kind === 'checkbox') await page.setChecked(`#${id}`, Boolean(v));
    else await page.fill(`#${id}`, String(v));
  }
}

export const cardValue = async (page, key, root = '') => JSON.parse(await page.getAttribute(`${root} [data-card="${key}"] .card-value`.trim(), 'data-value'));
export const cardText = (page, key, root = '') => page.textContent(`${root} [data-card="${key}"] .card-value`.trim());
export const sig4 = (x) => String(Number(x.toPrecision(4)));
