// The request of an action, built from the table of request fields (fields.js) and the state: the
// rows that apply are written at their JSON pointers, nothing else. No DOM.
// Every builder returns { endpoint, body, errors: [{field, message, code}], unsent, toInput(pointer) }:
//   errors   inputs refused before sending (not a number, a decimal comma, ...), named by the request
//            pointer the API would use
//   unsent   fields the form shows filled in that this action does not send, with the reason, for the
//            panel to say so: [{ key, field (the input's pointer), text, reason }]
//   toInput  maps a pointer of the request (an API error's field) to the data-pointer of its input
//   inUnits  an API problem with its messages in the display units (a field typed in feet is
//            answered in feet, not in the API's metres: units.js messageInUnits)
import { REQUEST_FIELDS, applies, shown, parseNumber, rangeError, truthRangeError, stateText, expandLegs } from './fields.js';
import { nominalVehicle, truthFromErrors } from './state.js';
import { unitsOf, readQuantity, messageInUnits } from './units.js';
import { parsePowerTable } from './energy.js';

const ENDPOINTS = { simulate: '/api/v1/simulate', compare: '/api/v1/compare', montecarlo: '/api/v1/montecarlo' };

// Writes `value` at a JSON pointer, creating the objects (and, for numeric tokens, arrays) on the way.
export function setAt(obj, pointer, value) {
  const tokens = pointer.split('/').slice(1);
  let o = obj;
  tokens.forEach((t, i) => {
    if (i === tokens.length - 1) {
      o[t] = value;
      return;
    }
    o[t] ??= /^\d+$/.test(tokens[i + 1]) ? [] : {};
    o = o[t];
  });
}

// Drops empty objects, so that an untouched group falls to the API's defaults (legs stay objects).
function prune(obj) {
  for (const [k, v] of Object.entries(obj)) {
    if (Array.isArray(v)) v.forEach((x) => x && typeof x === 'object' && prune(x));
    else if (v && typeof v === 'object') {
      prune(v);
      if (Object.keys(v).length === 0) delete obj[k];
    }
  }
  return obj;
}

// action: 'plan' | 'simulate' | 'compare' | 'montecarlo'; ctx.vehicles: the presets (the nominal
// model the true vehicle's % errors apply to).
export function buildRequest(action, s, ctx = {}) {
  const many = s.legs.length > 1;
  const body = {};
  const errors = [];
  const unsent = [];
  const inputOf = new Map(); // request pointer -> input pointer, where they differ
  const kindOf = new Map(); // request pointer -> 'depth' | 'speed' | 'time' of a field typed in display units
  const units = unitsOf(s);
  if (many && ['plan', 'simulate', 'montecarlo'].includes(action)) body.legs = s.legs.map(() => ({}));
  if (many && action === 'compare') {
    errors.push({ field: '/legs', message: 'Compare takes one depth change: keep a single leg', code: 'client_not_applicable' });
  }
  for (const tableRow of REQUEST_FIELDS) {
    for (const row of expandLegs(tableRow, s.legs.length)) {
      if (row.input) inputOf.set(row.pointer, row.input);
      if (row.unit) kindOf.set(row.pointer, row.unit);
      if (!applies(row, s, action)) {
        // A bounded field is checked whatever is run: a value no action could send is refused
        // where it is typed, not only when the action that sends it runs.
        if (row.range && shown(row, s)) {
          const r = parseNumber(stateText(s, row.key));
          const bad = r.message ? r : (!r.empty && rangeError(row, r.value));
          if (bad) errors.push({ field: row.input ?? row.pointer, message: bad.message, code: bad.code });
        }
        const reason = row.unsent?.[action];
        const text = String(stateText(s, row.key)).trim();
        if (reason && text !== '' && text !== row.omit && applies(row, s, row.actions[0])) unsent.push({ key: row.key, field: row.input ?? row.pointer, text, reason });
        continue;
      }
      const text = stateText(s, row.key);
      if (row.type === 'choice') { if (text !== row.omit) setAt(body, row.pointer, text); }
      else if (row.type === 'bool') setAt(body, row.pointer, text === '1');
      else if (row.type === 'flag') { if (text === '1') setAt(body, row.pointer, true); }
      else if (row.type === 'pairs') {
        const r = parsePowerTable(text);
        if (r.message) errors.push({ field: row.pointer, message: r.message, code: r.code });
        else if (!r.empty) setAt(body, row.pointer, r.value);
      }
      else if (row.type === 'number') {
        const r = row.unit ? readQuantity(text, row.unit, units) : parseNumber(text);
        const bad = r.message ? r : (!r.empty && rangeError(row, r.value));
        if (bad) errors.push({ field: row.pointer, message: bad.message, code: bad.code });
        else if (!r.empty) setAt(body, row.pointer, row.scale ? r.value * row.scale : r.value);
      }
    }
  }
  addTruth(s, body, errors, ctx, action === 'simulate' || action === 'compare');
  prune(body);
  const endpoint = action === 'plan' ? (many ? '/api/v1/schedule' : '/api/v1/plan') : ENDPOINTS[action];
  const inUnits = (problem) => ({
    ...problem,
    errors: problem.errors?.map((e) => ({ ...e, message: messageInUnits(e.message, kindOf.get(e.field), units) })),
  });
  return { endpoint, body, errors, unsent, toInput: (pointer) => inputOf.get(pointer) ?? pointer, inUnits };
}

// The true vehicle from the % errors on the nominal one (the derived rows of the table), sent by the
// actions that fly it (`send`). Its bounds are checked whatever is run, as a row with a range: the
// API's bounds on the truth (kg, kg/m, N) as bounds on what is typed (% of the nominal, N added), so
// that a truth the API would refuse in kg is refused at the % field in % (truthRangeError).
function addTruth(s, body, errors, ctx, send) {
  const rows = REQUEST_FIELDS.filter((r) => r.type === 'derived' && r.pointer.startsWith('/truth/'));
  let ok = true;
  for (const row of rows) {
    const r = parseNumber(s[row.key]);
    if (r.message) {
      if (send) errors.push({ field: row.pointer, message: r.message, code: r.code });
      ok = false;
    }
  }
  if (!ok) return;
  const nominal = nominalVehicle(s, ctx.vehicles);
  const truth = truthFromErrors(s, nominal);
  if (truth === undefined) {
    if (send) errors.push({ field: '', message: 'the nominal vehicle is not known yet (presets not loaded, or a coefficient missing): the true vehicle cannot be derived from the % errors', code: 'client_nominal' });
    return;
  }
  if (!truth) return;
  for (const row of rows) {
    const r = parseNumber(s[row.key]);
    const bad = truthRangeError(row, r.empty ? 0 : r.value, nominal);
    if (bad) {
      errors.push({ field: row.pointer, message: bad.message, code: bad.code });
      ok = false;
    }
  }
  if (ok && send) body.truth = truth;
}
