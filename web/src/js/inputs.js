// The inputs as a whole: Defaults (undoable from the status line) and Copy link.
import { defaultState, cloneState } from './state.js';
import { $, app } from './page.js';
import { writeForm, applyPreset, persist } from './form.js';
import { run } from './panels.js';

export function wireInputActions() {
  // Defaults replaces every input; the inputs before it are one Undo away (the note offers it until the next edit).
  function restoreInputs(s) {
    app.state = s;
    if (s.vehicleMode === 'preset') applyPreset(s.preset, { thrust: false });
    writeForm(s);
    persist();
    run('plan', { focus: false });
  }
  $('reset-inputs').addEventListener('click', () => {
    const before = cloneState(app.state);
    restoreInputs(defaultState());
    const status = $('link-status');
    const undo = document.createElement('button');
    undo.type = 'button';
    undo.className = 'small';
    undo.id = 'undo-defaults';
    undo.textContent = 'Undo';
    undo.addEventListener('click', () => {
      status.replaceChildren('Inputs restored.');
      restoreInputs(before);
    });
    status.replaceChildren('Inputs reset to the defaults. ', undo);
    undo.focus();
  });
  $('copy-link').addEventListener('click', async () => {
    persist();
    const status = $('link-status');
    try {
      await navigator.clipboard.writeText(location.href);
      status.textContent = 'Link copied: opening it restores these inputs.';
    } catch {
      status.textContent = `Link: ${location.href}`;
    }
  });
}
