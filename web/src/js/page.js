// What the page's modules share: the elements every one uses and the page's state `app` (the
// inputs, the presets, the results of the panels). form.js reads and writes the form, notes.js
// derives its notes, panels.js runs the actions and shows their answers, app.js wires the events.
export const $ = (id) => document.getElementById(id);
export const form = $('mission');
export const banner = $('banner');

export const app = {
  state: null,
  vehicles: [],
  results: {}, // panel id -> { endpoint, request, response, text, state, hash, result, unsent, replay? }
  active: 'plan', // the tab shown
  emptyFor: null, // the panel whose failure the empty area lists
  failed: {}, // panel id -> its last request failed (its result, if any, is kept dimmed and stale)
  seq: 0,
  timing: {}, // panel id -> { requestMs, renderMs } of its last answer
  runs: 0, // completed runs, also in <html data-runs data-outcome> for the browser tests
  editing: false, // a plan asked for by an edit of the profile (editor.js): the plots are updated in place
  deferTables: false, // a handle is being dragged: the plan's tables wait for the end of the drag
  tablesPending: null, // the result whose tables wait
  variant: null, // the plan kept as variant B, overlaid on the plots (variant.js)
};

// One run finished: the browser tests wait on <html data-runs> and read <html data-outcome>.
export function done(outcome) {
  app.runs += 1;
  document.documentElement.dataset.outcome = outcome;
  document.documentElement.dataset.runs = String(app.runs);
}

// Writes an element's text, or its hidden flag, only when it changes: an equal write still replaces
// the text node (a relayout), and the re-plans of an edit rewrite the same notes many times a second.
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}
export function setHidden(el, hidden) {
  if (el.hidden !== hidden) el.hidden = hidden;
}
