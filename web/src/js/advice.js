// The guarantee advice of a simulation (the API's sliding_mode.advice): each failed condition in
// words with its number, and a button that applies the advised request changes to the form, through
// the table of request fields (a pointer -> its input, its scale), and simulates again.
import { REQUEST_FIELDS } from './fields.js';
import { el } from './results.js';

const CONDITION_NAMES = {
  gain_covers_bounds: 'Gain covers the bounds', bounds_cover_truth: 'Bounds cover the truth', starts_in_layer: 'Starts in the layer',
  sampling_fast_enough: 'Sampling fast enough', sensing_exact: 'Exact sensing', actuator_ideal: 'Ideal actuator',
  command_within_actuator: 'Command within the actuator',
};

// The state with the advised changes, or { error } naming a field the form has no input for.
export function applyChanges(state, changes) {
  const s = { ...state, legs: state.legs.map((l) => ({ ...l })) };
  for (const { field, value } of changes) {
    const row = REQUEST_FIELDS.find((r) => r.pointer === field && !r.key.includes('.'));
    if (!row) return { error: `the form has no input for ${field}` };
    if (row.type === 'bool' || row.type === 'flag') s[row.key] = value ? '1' : '0';
    else if (row.type === 'choice') s[row.key] = String(value);
    else s[row.key] = String(row.scale ? value / row.scale : value);
  }
  return { state: s };
}

// `onApply(changes)`; `disabled`: a reason the buttons cannot apply (a replayed request is not the form's).
export function renderAdvice(container, sm, { onApply, disabled }) {
  const items = sm?.advice ?? [];
  container.hidden = items.length === 0;
  if (items.length === 0) {
    container.replaceChildren();
    return;
  }
  const list = el('ul', { class: 'advice-list' }, items.map((a, i) => {
    const applicable = a.changes.length > 0 && !disabled && !applyChanges({ legs: [] }, a.changes).error;
    const what = a.changes.map((c) => `${c.field} = ${JSON.stringify(c.value)}`).join(', ');
    return el('li', { 'data-condition': a.condition, 'data-index': String(i) },
      el('span', { class: 'advice-cond' }, `${CONDITION_NAMES[a.condition] ?? a.condition}: `),
      el('span', { class: 'advice-text' }, a.message),
      a.changes.length > 0
        ? el('button', {
          type: 'button', class: 'small apply-advice', disabled: !applicable,
          title: disabled || `Sets ${what} in the form and simulates again`, onclick: () => onApply(a.changes),
        }, 'Apply')
        : null);
  }));
  container.replaceChildren(el('h4', {}, 'To make the guarantee hold'), list);
}
