// The table of request fields (web/src/js/fields.js) against the page (web/src/index.html) and the
// API (api/openapi.json), and the request builder (request.js) on it. No browser, no server: node
// reads the files. A field added to the form, the table or the API without the other two fails here.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { REQUEST_FIELDS, ACTIONS, parseNumber, applies } from '../src/js/fields.js';
import { buildRequest } from '../src/js/request.js';
import { DEFAULTS, defaultState, PAGE_SETTINGS } from '../src/js/state.js';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const html = readFileSync(join(ROOT, 'web', 'src', 'index.html'), 'utf8');
const openapi = JSON.parse(readFileSync(join(ROOT, 'api', 'openapi.json'), 'utf8'));

// ---- index.html as a tree of tags (enough for attributes and ancestry) -------------------------
const VOID = new Set(['input', 'meta', 'link', 'br', 'img', 'hr', 'col', 'source', 'wbr']);
function parseTags(text) {
  const elements = [];
  const stack = [];
  const re = /<(\/?)([a-zA-Z][a-zA-Z0-9]*)((?:[^>"']|"[^"]*"|'[^']*')*)>/g;
  for (const m of text.replace(/<!--[^]*?-->/g, '').matchAll(re)) {
    const [, close, tagName, rest] = m;
    const tag = tagName.toLowerCase();
    if (close) {
      const i = stack.map((e) => e.tag).lastIndexOf(tag);
      if (i >= 0) stack.length = i;
      continue;
    }
    const attrs = Object.fromEntries([...rest.matchAll(/([\w-]+)(?:="([^"]*)")?/g)].map(([, k, v]) => [k, v ?? '']));
    const e = { tag, attrs, ancestors: [...stack], children: [] };
    stack[stack.length - 1]?.children.push(e);
    elements.push(e);
    if (!VOID.has(tag) && !rest.trim().endsWith('/')) stack.push(e);
  }
  return elements;
}
const elements = parseTags(html);
const inputs = elements.filter((e) => (e.tag === 'input' || e.tag === 'select') && e.attrs.name && e.attrs.type !== 'radio');
const byName = new Map(inputs.map((e) => [e.attrs.name, e]));

// The choices under which index.html shows an input: the vehicle and thrust forms' data-mode, and
// the data-show / data-enable of the groups around it.
function shownUnder(e) {
  const conds = [];
  for (const a of e.ancestors) {
    if (a.attrs['data-mode']) {
      const fs = e.ancestors.find((x) => x.attrs.id === 'fs-vehicle' || x.attrs.id === 'fs-thrust');
      conds.push(`${fs.attrs.id === 'fs-vehicle' ? 'vehicleMode' : 'thrustMode'}=${a.attrs['data-mode']}`);
    }
    if (a.attrs['data-show']) conds.push(a.attrs['data-show']);
    if (a.attrs['data-enable']) conds.push(a.attrs['data-enable']);
  }
  return conds.sort();
}

// ---- the OpenAPI request schemas --------------------------------------------------------------
const SCHEMAS = {
  plan: { one: 'PlanRequest', many: 'ScheduleRequest' },
  simulate: { one: 'SimulateRequest', many: 'SimulateRequest' },
  compare: { one: 'CompareRequest', many: 'CompareRequest' },
  montecarlo: { one: 'MonteCarloRequest', many: 'MonteCarloRequest' },
};
const deref = (s) => (s?.$ref ? deref(openapi.components.schemas[s.$ref.split('/').pop()]) : s);
// Every schema a value at `pointer` may have to satisfy (through $ref, allOf, oneOf, anyOf).
function schemasAt(schema, tokens) {
  const s = deref(schema);
  if (!s) return [];
  const alternatives = [...(s.allOf ?? []), ...(s.oneOf ?? []), ...(s.anyOf ?? [])];
  const here = tokens.length === 0 ? [s] : [];
  const nested = alternatives.flatMap((x) => schemasAt(x, tokens));
  if (tokens.length === 0) return [...here, ...nested];
  const [t, ...rest] = tokens;
  const next = /^(\d+|\*)$/.test(t) ? s.items : s.properties?.[t];
  return [...(next ? schemasAt(next, rest) : []), ...nested];
}
const pointerTokens = (p) => p.split('/').slice(1);
const typesOf = (list) => new Set(list.flatMap((s) => [s.type, ...(s.enum ? ['string'] : []), ...('const' in s ? [typeof s.const] : [])]).filter(Boolean));
const defaultOf = (list) => list.map((s) => s.default).find((d) => d !== undefined);

const shapes = (row) => (row.legs ? [row.legs] : ['one', 'many']);

test('every request field has its input in index.html: the name, the data-pointer, shown under the same choices', () => {
  for (const row of REQUEST_FIELDS) {
    if (row.key.startsWith('legs.')) continue; // the legs' inputs are made by form.js (browser tests)
    const e = byName.get(row.key);
    assert.ok(e, `${row.key}: no input named ${row.key} in index.html`);
    assert.equal(e.attrs['data-pointer'], row.input ?? row.pointer, `${row.key}: data-pointer`);
    assert.deepEqual(shownUnder(e), [...(row.when ?? [])].sort(), `${row.key}: index.html shows it under other choices than the table applies it`);
    if (row.type === 'number') {
      assert.equal(e.attrs.type, 'text', `${row.key}: a number is typed as text, read by parseNumber (no browser reinterpretation)`);
      assert.ok(/^(decimal|numeric)$/.test(e.attrs.inputmode), `${row.key}: inputmode for the phone's keypad`);
    }
    if (row.type === 'bool' || row.type === 'flag') assert.equal(e.attrs.type, 'checkbox', `${row.key}: a checkbox`);
    if (row.type === 'choice') assert.equal(e.tag, 'select', `${row.key}: a select`);
  }
});

test('every named input of index.html is in the table (none is read but never sent)', () => {
  const keys = new Set(REQUEST_FIELDS.map((r) => r.key));
  for (const name of byName.keys()) assert.ok(keys.has(name), `input ${name} of index.html is not in REQUEST_FIELDS`);
  // ...and the state (localStorage, the link) holds exactly these fields, the vehicle and thrust forms and the legs.
  // (The page settings, units and the mission's start, are no request field.)
  const stateKeys = Object.keys(DEFAULTS).filter((k) => !['vehicleMode', 'thrustMode', 'legs', ...PAGE_SETTINGS].includes(k)).sort();
  assert.deepEqual(stateKeys, [...new Set([...keys].filter((k) => !k.startsWith('legs.')))].sort());
});

test('every request field is a field of the OpenAPI request schema of each action that sends it, of its type', () => {
  for (const row of REQUEST_FIELDS) {
    for (const action of row.actions) {
      for (const shape of shapes(row)) {
        if (action === 'compare' && shape === 'many') continue; // refused by the page: one depth change only
        const name = SCHEMAS[action][shape];
        const at = schemasAt(openapi.components.schemas[name], pointerTokens(row.pointer.replace('*', '0')));
        assert.ok(at.length > 0, `${row.pointer} (${row.key}) is not a field of ${name}`);
        const types = typesOf(at);
        const want = { number: ['number', 'integer'], choice: ['string'], bool: ['boolean'], flag: ['boolean'], derived: ['number'], pairs: ['array'] }[row.type];
        assert.ok(want.some((t) => types.has(t)), `${row.pointer} in ${name}: ${[...types]} is not ${row.type}`);
      }
    }
  }
});

test('every option of a choice is one the API takes', () => {
  for (const row of REQUEST_FIELDS.filter((r) => r.type === 'choice')) {
    const e = byName.get(row.key);
    if (row.key === 'preset') continue; // the presets come from GET /api/v1/vehicles
    const options = e.children.filter((c) => c.tag === 'option').map((o) => o.attrs.value);
    assert.ok(options.length > 0, `${row.key}: options`);
    for (const action of row.actions) {
      const enums = schemasAt(openapi.components.schemas[SCHEMAS[action].one], pointerTokens(row.pointer)).flatMap((s) => s.enum ?? []);
      for (const o of options) assert.ok(enums.includes(o), `${row.key} option ${o}: not in the API's enum (${enums})`);
    }
  }
});

test('an empty input shows the default the API then uses (its placeholder)', () => {
  const missing = [];
  for (const row of REQUEST_FIELDS.filter((r) => r.type === 'number' && !r.key.startsWith('legs.'))) {
    const def = defaultOf(row.actions.flatMap((a) => schemasAt(openapi.components.schemas[SCHEMAS[a].one], pointerTokens(row.pointer))));
    if (typeof def !== 'number') continue;
    const ph = byName.get(row.key).attrs.placeholder;
    if (ph === undefined) { missing.push(`${row.key} (${def})`); continue; }
    if (!(Math.abs(parseFloat(ph) * (row.scale ?? 1) - def) < 1e-12)) missing.push(`${row.key}: "${ph}" is not ${def}`);
  }
  assert.deepEqual(missing, [], 'inputs without a placeholder for the API default they fall to');
});

test('typed numbers: what is typed is what is read, or it is refused with a reason', () => {
  const cases = [
    ['2.5', 2.5], [' 2.5 ', 2.5], ['-40', -40], ['+3', 3], ['.5', 0.5], ['5.', 5], ['1e3', 1000], ['1E-3', 0.001], ['-0', -0],
  ];
  for (const [t, v] of cases) assert.equal(parseNumber(t).value, v, `"${t}"`);
  assert.deepEqual(parseNumber('   '), { empty: true });
  assert.equal(parseNumber('2,5').code, 'client_decimal_comma');
  assert.match(parseNumber('2,5').message, /2\.5/);
  for (const t of ['0x10', 'Infinity', 'NaN', '1 000', '2.5.1', '1e', '--1', '5 m', '1,000.5']) assert.equal(parseNumber(t).code, 'client_type', `"${t}"`);
  assert.equal(parseNumber('1e999').code, 'client_range');
});

// A state with several legs and every optional field filled in.
function twoLegs(extra = {}) {
  return { ...defaultState(), legs: [{ depth: '5', dwell: '10' }, { depth: '12', dwell: '0' }], maxSpeed: '0.8', arriveBy: '60', ...extra };
}

test('Monte-Carlo of several legs sends the legs (not leg 1 and an arrive-by)', () => {
  const r = buildRequest('montecarlo', twoLegs());
  assert.deepEqual(r.body.legs, [{ target_depth_m: 5, dwell_s: 10 }, { target_depth_m: 12, dwell_s: 0 }]);
  assert.equal(r.body.target_depth_m, undefined);
  assert.equal(r.body.arrive_by_s, undefined);
  assert.equal(r.body.max_speed_m_s, 0.8);
  assert.equal(r.body.monte_carlo.spread.inertia_fraction, 0.3);
  assert.equal(r.body.series_points, undefined, 'Monte-Carlo has band points, not series points');
  assert.equal(r.endpoint, '/api/v1/montecarlo');
});

test('Compare says what it does not apply; a plan maps its target back to the leg input', () => {
  const s = { ...defaultState(), maxSpeed: '0.8', arriveBy: '60' };
  const cmp = buildRequest('compare', s);
  assert.equal(cmp.body.arrive_by_s, undefined);
  assert.equal(cmp.body.max_speed_m_s, undefined);
  assert.deepEqual(cmp.unsent.map((u) => u.key).sort(), ['arriveBy', 'maxSpeed']);
  const p = buildRequest('plan', s);
  assert.equal(p.body.arrive_by_s, 60);
  assert.deepEqual(p.unsent, []);
  assert.equal(p.toInput('/target_depth_m'), '/legs/0/target_depth_m');
  assert.equal(p.endpoint, '/api/v1/plan');
  assert.equal(buildRequest('plan', twoLegs()).endpoint, '/api/v1/schedule');
  assert.equal(buildRequest('plan', twoLegs()).body.arrive_by_s, undefined, 'a schedule has no arrive-by');
  assert.equal(buildRequest('compare', twoLegs()).errors[0].code, 'client_not_applicable');
});

test('a field is sent exactly when the table applies it: every action, both vehicle forms, the controllers', () => {
  const states = [
    defaultState(), twoLegs(), twoLegs({ vehicleMode: 'physical', thrustMode: 'designed', ctrl: 'pid', pidAw: 'back_calculation', estKind: 'true_velocity' }),
    { ...defaultState(), vehicleMode: 'coefficients', smSwitching: 'sign', simSync: '1', simRef: 'quintic' },
  ];
  const get = (o, p) => p.split('/').slice(1).reduce((x, t) => (x === undefined ? x : x[t]), o);
  for (const s of states) {
    for (const action of ACTIONS) {
      const { body, errors } = buildRequest(action, s, { vehicles: [{ id: 'remus-like', vehicle: { inertia_kg: 65, drag_kg_per_m: 131, net_buoyancy_n: 7 } }] });
      if (action === 'compare' && s.legs.length > 1) { assert.equal(errors.length, 1); continue; }
      assert.deepEqual(errors, []);
      const rows = REQUEST_FIELDS.filter((r) => r.type !== 'derived' && !r.key.includes('*'));
      for (const pointer of new Set(rows.map((r) => r.pointer))) {
        // Two inputs may hold one field (the drag of the coefficient and the physical forms).
        const expected = rows.filter((r) => r.pointer === pointer).some((row) => {
          const text = row.key.startsWith('legs.') ? s.legs[0].depth : s[row.key];
          const filled = row.type === 'flag' ? text === '1' : row.type === 'choice' ? text !== row.omit : text.trim() !== '';
          return applies(row, s, action) && filled;
        });
        assert.equal(get(body, pointer) !== undefined, expected, `${action} ${pointer} with ${s.legs.length} legs, ${s.vehicleMode}, ${s.ctrl}`);
      }
    }
  }
});

test("a field's range is the API's bounds in the input's units; every scaled (%) field has one", () => {
  const bounded = [];
  for (const row of REQUEST_FIELDS) {
    if (row.scale) assert.ok(row.range, `${row.key}: typed in other units than sent, so the page refuses it in its own (range)`);
    if (!row.range) continue;
    const at = schemasAt(openapi.components.schemas[SCHEMAS[row.actions[0]].one], pointerTokens(row.pointer));
    const s = Object.assign({}, ...at);
    const k = row.scale ?? 1;
    const lo = s.minimum ?? s.exclusiveMinimum, hi = s.maximum ?? s.exclusiveMaximum;
    assert.deepEqual([row.range.lo * k, Boolean(row.range.loOpen), row.range.hi * k, Boolean(row.range.hiOpen)],
      [lo, 'exclusiveMinimum' in s, hi, 'exclusiveMaximum' in s], `${row.key}: the range against ${row.pointer} in the OpenAPI document`);
    bounded.push(row.key);
  }
  assert.ok(['batteryReserve', 'envRisk', 'battery'].every((k) => bounded.includes(k)));
});

test('a value outside a range is refused at its field in its units, for every action (also one that does not send it)', () => {
  const s = { ...defaultState(), legs: [{ depth: '20', dwell: '0', vmax: '', by: '' }], batteryReserve: '100', envRisk: '2', mcSpreadA: '150', battery: '0' };
  for (const action of ACTIONS) {
    const req = buildRequest(action, s, {});
    const byField = Object.fromEntries(req.errors.map((e) => [e.field, e.message]));
    assert.equal(byField['/battery_reserve_fraction'], 'must be at least 0 % and less than 100 % (got 100 %)', action);
    assert.equal(byField['/envelope/max_breach_probability'], 'must be greater than 0 and at most 1 (got 2)', action);
    assert.equal(byField['/monte_carlo/spread/inertia_fraction'], 'must be at least 0 % and less than 100 % (got 150 %)', action);
    assert.equal(byField['/battery_wh'], 'must be greater than 0 Wh and at most 1000000000 Wh (got 0 Wh)', action);
    assert.equal(req.body.battery_reserve_fraction, undefined);
  }
  const ok = buildRequest('plan', { ...s, battery: '5', batteryReserve: '0', envRisk: '1', mcSpreadA: '99' }, {});
  assert.deepEqual(ok.errors, []);
  assert.equal(ok.body.battery_reserve_fraction, 0);
  assert.equal(buildRequest('montecarlo', { ...s, batteryReserve: '', envMax: '50', envRisk: '0.5', mcSpreadA: '' }, {}).body.envelope.max_breach_probability, 0.5);
});

test("the true vehicle's bounds are the API's on the truth, refused at the % field in %, the bounds as written taken", () => {
  const truth = openapi.components.schemas.Truth.properties;
  const rows = REQUEST_FIELDS.filter((r) => r.type === 'derived');
  assert.deepEqual(rows.map((r) => r.pointer).sort(), Object.keys(truth).map((k) => `/truth/${k}`).sort());
  for (const row of rows) {
    const s = truth[row.pointer.split('/').pop()];
    assert.deepEqual([row.truth.lo, row.truth.hi, 'exclusiveMinimum' in s || 'exclusiveMaximum' in s], [s.minimum, s.maximum, false], row.key);
    // (The nominal vehicle's bounds are the same: a nominal outside them is the vehicle field's error.)
    const v = openapi.components.schemas.VehicleCoefficients.properties[row.pointer.split('/').pop()];
    assert.deepEqual([v.minimum, v.maximum], [s.minimum, s.maximum], row.key);
  }
  const vehicles = [{ id: 'remus-like', vehicle: { inertia_kg: 65.979, drag_kg_per_m: 131, net_buoyancy_n: 7 } }];
  const s = { ...defaultState(), vehicleMode: 'preset', preset: 'remus-like', legs: [{ depth: '10', dwell: '0', vmax: '', by: '' }] };
  for (const action of ACTIONS) {
    const { errors, body } = buildRequest(action, { ...s, truthA: '-100', truthB: '', truthN: '' }, { vehicles });
    assert.deepEqual(errors.map((e) => [e.field, e.code]), [['/truth/inertia_kg', 'client_range']], action);
    assert.match(errors[0].message, /^must be between -98.48436 % and 151463.3 % \(got -100 %\)/);
    assert.equal(body.truth, undefined);
  }
  // The bounds as written are inside (rounded inwards); just beyond them is refused.
  const edge = { ...s, truthA: '-98.48436', truthB: '76235.87', truthN: '-1000007' };
  const ok = buildRequest('simulate', edge, { vehicles });
  assert.deepEqual(ok.errors, []);
  assert.ok(ok.body.truth.inertia_kg >= 1 && ok.body.truth.drag_kg_per_m <= 1e5 && ok.body.truth.net_buoyancy_n === -1e6, JSON.stringify(ok.body.truth));
  const out = buildRequest('simulate', { ...edge, truthA: '-98.48437', truthB: '76235.88', truthN: '-1000008' }, { vehicles });
  assert.deepEqual(out.errors.map((e) => e.field), ['/truth/inertia_kg', '/truth/drag_kg_per_m', '/truth/net_buoyancy_n']);
  // Typed coefficients are the nominal too: 10 kg, -95 % makes 0.5 kg. (-90 % is 10 (1 - 0.9) =
  // 0.9999999999999998 kg in doubles, which the API refuses as well: the bound is -89.99999 %.)
  const typed = buildRequest('compare', { ...s, vehicleMode: 'coefficients', a: '10', b: '50', n: '0', truthA: '-95', truthB: '', truthN: '' }, {});
  assert.equal(typed.errors[0].message, "must be between -89.99999 % and 999900 % (got -95 %): the true inertia would be 0.5 kg, outside the API's 1 to 100000 kg");
  // A nominal the API refuses itself (a = 0.5 kg, below the vehicle's 1 kg) is its field's error, not the truth's.
  assert.deepEqual(buildRequest('plan', { ...s, vehicleMode: 'coefficients', a: '0.5', b: '50', n: '0', truthA: '20', truthB: '', truthN: '' }, {}).errors, []);
  assert.equal(buildRequest('compare', { ...s, vehicleMode: 'coefficients', a: '10', b: '50', n: '0', truthA: '-90', truthB: '', truthN: '' }, {}).errors.length, 1);
});

test("the API's messages in feet: every metre figure, and a range refusal wholly in the field's unit", async () => {
  const { messageInUnits } = await import('../src/js/units.js');
  const ft = { depth: 'ft', time: 's', start: '' };
  // The bounds rounded inwards at 7 digits (40000 m = 131233.5958 ft: 131233.5, since 131233.6 ft is
  // 40000.00128 m, which typed back would be refused again).
  assert.equal(messageInUnits('must be between 0 and 40000 m (got -0.3048)', 'depth', ft), 'must be between 0 and 131233.5 ft (got -1 ft)');
  assert.equal(messageInUnits('must be between -20000 and 20000 m (got 304800)', 'depth', ft), 'must be between -65616.79 and 65616.79 ft (got 1000000 ft)');
  assert.equal(messageInUnits('must be at most 50 m/s (got 0.6096)', 'speed', ft), 'must be at most 164.0419 ft/s (got 2 ft/s)');
  // Every bound shown, typed back in feet, satisfies the SI bound it came from.
  for (const [lo, hi] of [[0, 40000], [-20000, 20000], [-11034, 10994], [0.001, 1e-4 + 3]]) {
    const shown = messageInUnits(`must be between ${lo} and ${hi} m (got ${hi + 1})`, 'depth', ft);
    const [, a, b] = /^must be between (\S+) and (\S+) ft/.exec(shown);
    assert.ok(Number(a) * 0.3048 >= lo, `${a} ft is below ${lo} m`);
    assert.ok(Number(b) * 0.3048 <= hi, `${b} ft is above ${hi} m`);
  }
  assert.equal(messageInUnits('must be deeper than min_depth_m 6.096 m (got 3.048 m)', 'depth', ft), 'must be deeper than min_depth_m 20 ft (got 10 ft)');
  // Not a length: unchanged (m^2, kg/m^3, W), and a range at a field of another kind is left whole.
  for (const m of ['must be greater than 0 and at most 10000 m^2 (got 0)', 'must be between 0 and 20000 kg/m^3 (got 0)', 'must be between 0 and 40000 m (got -0.3048)']) {
    assert.equal(messageInUnits(m, undefined, ft), m);
  }
  assert.equal(messageInUnits('must be between 0 and 40000 m (got -1)', 'depth', { depth: 'm', time: 's', start: '' }), 'must be between 0 and 40000 m (got -1)');
});

test("the API's messages at a time field in mm:ss: every second figure in m:ss, exactly; a range wholly", async () => {
  const { messageInUnits, readTime } = await import('../src/js/units.js');
  const mm = { depth: 'm', time: 'mmss', start: '' };
  assert.equal(messageInUnits('must be between 0 and 10000000 s (got 10080000)', 'time', mm), 'must be between 0:00 and 2777:46:40 (got 2800:00:00)');
  assert.equal(messageInUnits('2 s is shorter than the minimum time 33.21115901956308 s of this depth change', 'time', mm),
    '0:02 is shorter than the minimum time 0:33.21115901956308 of this depth change');
  assert.equal(messageInUnits('cannot arrive by 5 s: the leg starts at 60 s and its minimum time is 65.5 s, so it arrives at 125.5 s at the earliest', 'time', mm),
    'cannot arrive by 0:05: the leg starts at 1:00 and its minimum time is 1:05.5, so it arrives at 2:05.5 at the earliest');
  // In feet and mm:ss both: the depths too.
  assert.equal(messageInUnits('cannot arrive by 5 s at 3.048 m', 'time', { depth: 'ft', time: 'mmss', start: '' }), 'cannot arrive by 0:05 at 10 ft');
  assert.equal(messageInUnits('must be between 0 and 10000000 s (got -5)', 'time', { depth: 'ft', time: 'mmss', start: '' }), 'must be between 0:00 and 2777:46:40 (got -0:05)');
  // Typed back, a time of the message is the API's to the last bit.
  for (const x of [33.21115901956308, 3599.9999999999995, 7322.123456789012, 0.1 + 0.2]) {
    const shown = messageInUnits(`at ${x} s`, 'time', mm).slice(3);
    assert.equal(readTime(shown, 'mmss').value, x, shown);
  }
  // In seconds, and at a field of another kind, unchanged; no m/s or 1/s taken for seconds.
  for (const [m, kind, u] of [['must be between 0 and 10000000 s (got -5)', 'time', { depth: 'm', time: 's', start: '' }], ['must be between 0 and 10 s (got 11)', 'depth', mm], ['must be at most 50 m/s (got 60)', 'time', mm], ['λ 2 1/s', 'time', mm]]) {
    assert.equal(messageInUnits(m, kind, u), m);
  }
  // A sign in mm:ss is refused: "-0:05" read as 5 s before.
  assert.deepEqual(readTime('-0:05', 'mmss'), { message: 'cannot be negative: a time is 0 or more (mm:ss, h:mm:ss or seconds)', code: 'client_range' });
  assert.equal(readTime('0:-05', 'mmss').code, 'client_type');
  assert.equal(readTime('1:-05', 's').code, 'client_type');
});

test('every input and group with a data-pointer has its error slot (id-err), so that an API error there is shown at it', () => {
  const ids = new Set(elements.map((e) => e.attrs.id).filter(Boolean));
  for (const e of elements.filter((x) => x.attrs['data-pointer'] !== undefined)) {
    assert.ok(e.attrs.id, `${e.tag} with data-pointer ${e.attrs['data-pointer']} has no id`);
    assert.ok(ids.has(`${e.attrs.id}-err`), `#${e.attrs.id} (${e.attrs['data-pointer']}) has no #${e.attrs.id}-err: its errors would go to the banner`);
  }
});
