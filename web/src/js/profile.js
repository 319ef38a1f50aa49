// The depth profile as a list of legs, and what the editor does to it: insert, delete, move, set a
// leg's depth or dwell, generate a yo-yo; and the undo/redo history of those edits. A leg here is the
// state's row of strings as typed ({depth, dwell, vmax, by}), in the display units. No DOM.

export const LEG_FIELDS = Object.freeze(['depth', 'dwell', 'vmax', 'by']);
export const blankLeg = (over = {}) => ({ depth: '', dwell: '0', vmax: '', by: '', ...over });
export const cloneLegs = (legs) => legs.map((l) => ({ ...blankLeg(), ...l }));

export function insertLeg(legs, index, leg) {
  const out = cloneLegs(legs);
  out.splice(Math.max(0, Math.min(index, out.length)), 0, blankLeg(leg));
  return out;
}

export function deleteLeg(legs, index) {
  if (legs.length <= 1) return cloneLegs(legs);
  const out = cloneLegs(legs);
  out.splice(index, 1);
  return out;
}

// Moves leg `from` to position `to` (both 0-based; `to` is clamped to the list).
export function moveLeg(legs, from, to) {
  const out = cloneLegs(legs);
  const t = Math.max(0, Math.min(to, out.length - 1));
  if (from < 0 || from >= out.length || t === from) return out;
  const [leg] = out.splice(from, 1);
  out.splice(t, 0, leg);
  return out;
}

export function setLeg(legs, index, fields) {
  const out = cloneLegs(legs);
  if (out[index]) Object.assign(out[index], fields);
  return out;
}

// ---- the yo-yo (profiling) generator --------------------------------------------------------
// `cycles` times: down to `bottom`, hover `dwell`, up to `top`, hover `dwell` (2 x cycles legs, in the
// display units; each number kept as typed). `limits`: the leg count the schedule allows.
// Returns { legs } or { errors: [{ key, message }] } naming the generator's own inputs.
export function yoyoLegs({ top, bottom, cycles, dwell = '0', dwellTop, vmax = '' }, { maxLegs = 1000, read } = {}) {
  const errors = [];
  const num = (key, text, { required = true, min, integer = false } = {}) => {
    const t = String(text ?? '').trim();
    if (t === '') {
      if (required) errors.push({ key, message: 'is required' });
      return undefined;
    }
    const r = read ? read(key, t) : { value: Number(t) };
    if (r.error || !Number.isFinite(r.value)) {
      errors.push({ key, message: r.error ?? 'is not a number' });
      return undefined;
    }
    if (integer && !Number.isInteger(r.value)) errors.push({ key, message: 'must be a whole number' });
    else if (min !== undefined && r.value < min) errors.push({ key, message: `must be at least ${min}` });
    return r.value;
  };
  const zt = num('top', top), zb = num('bottom', bottom);
  const n = num('cycles', cycles, { min: 1, integer: true });
  num('dwell', dwell, { required: false, min: 0 });
  num('dwellTop', dwellTop, { required: false, min: 0 });
  num('vmax', vmax, { required: false });
  if (zt !== undefined && zb !== undefined && !(zb > zt)) {
    errors.push({ key: 'bottom', message: 'must be deeper than the top (depth is positive down)' });
  }
  if (n !== undefined && Number.isInteger(n) && 2 * n > maxLegs) {
    errors.push({ key: 'cycles', message: `gives ${2 * n} legs; a schedule has at most ${maxLegs} (at most ${Math.floor(maxLegs / 2)} cycles)` });
  }
  if (errors.length > 0) return { errors };
  const d = String(dwell ?? '').trim() || '0';
  const dt = String(dwellTop ?? '').trim() || d;
  const v = String(vmax ?? '').trim();
  const legs = [];
  for (let i = 0; i < n; i += 1) {
    legs.push(blankLeg({ depth: String(bottom).trim(), dwell: d, vmax: v }));
    legs.push(blankLeg({ depth: String(top).trim(), dwell: dt, vmax: v }));
  }
  return { legs };
}

// ---- undo / redo ------------------------------------------------------------------------------
// A linear history of snapshots (whatever the editor keeps: here the legs). `push` records the state
// after an edit (a drag is one edit: push once when it ends); `undo` / `redo` step through them.
export function createHistory(initial, { limit = 200 } = {}) {
  let past = [];
  let present = initial;
  let future = [];
  return {
    get present() { return present; },
    get canUndo() { return past.length > 0; },
    get canRedo() { return future.length > 0; },
    push(next) {
      if (JSON.stringify(next) === JSON.stringify(present)) return false;
      past.push(present);
      if (past.length > limit) past = past.slice(past.length - limit);
      present = next;
      future = [];
      return true;
    },
    // Replaces the present without a step (for a state loaded from elsewhere).
    reset(next) {
      past = [];
      future = [];
      present = next;
    },
    undo() {
      if (past.length === 0) return null;
      future.push(present);
      present = past.pop();
      return present;
    },
    redo() {
      if (future.length === 0) return null;
      past.push(present);
      present = future.pop();
      return present;
    },
  };
}
