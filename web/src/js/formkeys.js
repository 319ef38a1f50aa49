// The form's keyboard and focus: Enter in a field runs the action of its group, Ctrl+Z / Ctrl+Shift+Z /
// Ctrl+Y undo and redo the legs outside a text field, and a focused input is scrolled clear of the
// sticky action bar.
import { $, form } from './page.js';
import { PANELS, run } from './panels.js';
import { undo, redo } from './editor.js';

export function wireFormKeys() {
  // A focused input is never left under the sticky action bar (scroll-padding is not honoured by every
  // focus scroll): the form, or the page on a phone, scrolls it clear.
  // A click's focus is left alone: what was clicked is in view, and scrolling under the pointer between
  // the press and the release would lose the click (a checkbox would not toggle).
  let pressed = false;
  form.addEventListener('pointerdown', () => {
    pressed = true;
    setTimeout(() => { pressed = false; }, 0);
  }, true);
  form.addEventListener('focusin', (e) => {
    if (pressed) return;
    const bar = $('actions');
    if (e.target === bar || bar.contains(e.target) || getComputedStyle(bar).position !== 'sticky') return;
    const r = e.target.getBoundingClientRect(), b = bar.getBoundingClientRect();
    if (r.bottom <= b.top || r.top >= b.bottom) return;
    const scroller = form.scrollHeight > form.clientHeight + 1 ? form : document.scrollingElement;
    scroller.scrollBy(0, r.bottom - b.top + 12);
  });
  // Enter in a field submits the form: it plans, or runs the action of the group the field is in
  // (data-enter: the simulation groups simulate, the Monte-Carlo group runs it).
  // (An implicit submission's submitter is the Plan button, so the group is read on the key.)
  form.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' || e.isComposing || !(e.target instanceof HTMLInputElement) || e.target.type === 'checkbox') return;
    const action = e.target.closest('[data-enter]')?.dataset.enter;
    if (!action || !PANELS[action]) return;
    e.preventDefault();
    run(action);
  });
  // Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo the legs, except in a text field (its own undo).
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const t = e.target;
    if (t instanceof HTMLInputElement && t.type === 'text') return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) { e.preventDefault(); undo(); }
    else if ((key === 'z' && e.shiftKey) || key === 'y') { e.preventDefault(); redo(); }
  });
}
