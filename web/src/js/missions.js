// Mission files in and out (docs/missions.md, docs/web.md "Missions in and out"). Import sends a
// picked file, byte for byte, to POST /api/v1/import and puts its legs in the legs table through the
// profile editor (so the edit is recorded: Undo restores the legs before the import, and the legs are
// planned); Export plans the form's own /plan or /schedule request through POST /api/v1/export?format=
// and downloads the file. The horizontal positions and home of an imported QGC file are kept (not
// shown) and sent back with an export of as many legs.
import { ApiProblem, showBanner, hideBanner, showProblem, clearProblems } from './api.js';
import { download } from './export.js';
import { buildRequest } from './request.js';
import { parseNumber } from './fields.js';
import { unitsOf, depthText, speedText, timeText } from './units.js';
import { $, app, banner, form } from './page.js';
import { readForm, persist } from './form.js';
import { applyLegs } from './editor.js';

const EXTENSION = { moos: 'bhv', 'qgc-plan': 'plan', 'qgc-wpl': 'waypoints', csv: 'csv' };
const TYPE = { moos: 'text/plain', 'qgc-plan': 'application/json', 'qgc-wpl': 'text/plain', csv: 'text/csv' };
const status = () => $('mission-status');
const plural = (n, word) => `${n} ${word}${n === 1 ? '' : 's'}`;
let kept = null; // { horizontal: [...], home: {...} | null } of the last imported QGC file

async function post(path, body, type) {
  let res;
  try {
    res = await fetch(path, { method: 'POST', headers: { 'Content-Type': type }, body });
  } catch (e) {
    throw new ApiProblem(0, { title: 'Cannot reach the heave service', detail: String(e.message || e), errors: [] });
  }
  const text = await res.text();
  if (!res.ok) {
    let problem;
    try {
      problem = JSON.parse(text);
    } catch {
      problem = { title: `HTTP ${res.status}`, detail: text.slice(0, 300) };
    }
    throw new ApiProblem(res.status, { errors: [], ...problem });
  }
  return text;
}

function said(text) {
  status().textContent = text;
}

// ---- import -------------------------------------------------------------------------------------

// The legs of an import as the table holds them: text in the display units, as if typed.
function legsOf(answer, u) {
  return answer.legs.map((l) => ({
    depth: depthText(l.target_depth_m, u.depth),
    dwell: timeText(l.dwell_s, u.time),
    vmax: l.max_speed_m_s === undefined ? '' : speedText(l.max_speed_m_s, u.depth),
    by: '',
  }));
}

export async function importMission(file) {
  if (!file) return;
  said(`Reading ${file.name}…`);
  let answer;
  try {
    // The file as it is (a Blob): no re-encoding, so a binary file reaches the server as bytes.
    answer = JSON.parse(await post('api/v1/import', file, 'application/octet-stream'));
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    // Its errors name lines or pointers of the file: no input of the form takes them.
    clearProblems(form);
    showBanner(banner, { ...e.problem, title: `Import of ${file.name}: ${e.problem.title}` }, e.problem.errors ?? []);
    said(`Import of ${file.name} refused: ${e.problem.detail ?? e.problem.title}. The legs are unchanged.`);
    return;
  }
  hideBanner(banner);
  kept = answer.horizontal ? { horizontal: answer.horizontal, home: answer.source.home ?? null } : null;
  const u = unitsOf(app.state);
  const legs = legsOf(answer, u);
  // The file's speed limits are its legs' own: the form's speed limit (which a leg without its own
  // would take) and arrive-by are cleared, so that the plan is the file's mission. With one leg (a
  // /plan request) the leg's speed limit is the form's.
  const cleared = [];
  for (const id of ['maxSpeed', 'arriveBy']) {
    const text = form.elements[id].value.trim();
    const next = id === 'maxSpeed' && legs.length === 1 ? legs[0].vmax : '';
    if (text !== '' && text !== next) cleared.push(`${form.elements[id].labels[0].textContent.replace(/\s+/g, ' ').trim()} ${text}`);
    form.elements[id].value = next;
  }
  applyLegs(legs);
  persist();
  const speeds = answer.legs.filter((l) => l.max_speed_m_s !== undefined).length;
  const parts = [`Imported ${plural(answer.legs.length, 'leg')} from ${file.name} (${answer.source.format})`];
  if (answer.skipped.length) parts.push(`${plural(answer.skipped.length, 'item')} skipped`);
  if (speeds) parts.push(`${plural(speeds, 'leg')} with the file's speed limit`);
  if (cleared.length) parts.push(`cleared: ${cleared.join(', ')}`);
  said(`${parts.join('; ')}. Undo restores the legs before the import.`);
  renderItems(answer);
}

// Every item of the file not taken as a leg (skipped), or taken into another leg (applied), and the
// notes, each with its line or pointer.
function renderItems(answer) {
  const list = $('mission-skipped');
  list.replaceChildren();
  for (const [key, label] of [['skipped', 'reason'], ['applied', 'effect'], ['notes', 'note']]) {
    for (const n of answer[key]) {
      const li = document.createElement('li');
      const where = n.line !== undefined ? `line ${n.line}` : n.pointer ?? `item ${n.index}`;
      li.textContent = `${where}: ${n.item}: ${n[label]}`;
      li.dataset.kind = key;
      list.append(li);
    }
  }
  $('mission-details').hidden = list.children.length === 0;
}

// ---- export -------------------------------------------------------------------------------------

export async function exportMission(format) {
  clearProblems(form);
  hideBanner(banner);
  const { state } = readForm();
  const req = buildRequest('plan', state, { vehicles: app.vehicles });
  const errors = [...req.errors];
  const query = new URLSearchParams({ format });
  const rateText = $('mission-rate').value;
  if (format === 'csv' || format === 'moos') {
    const rate = parseNumber(rateText);
    if (rate.message) errors.push({ field: 'rate_hz', message: rate.message, code: rate.code });
    else if (!rate.empty) query.set('rate_hz', String(rate.value));
  }
  if (!$('mission-comments').checked && (format === 'csv' || format === 'qgc-wpl')) query.set('comments', 'false');
  if (errors.length) {
    showProblem(form, banner, { title: 'Export: some inputs cannot be sent', errors }, req.toInput)?.focus();
    said('Export refused: fix the marked inputs first.');
    return;
  }
  const body = { ...req.body };
  const legs = body.legs?.length ?? 1;
  if (kept && kept.horizontal.length === legs && format.startsWith('qgc')) {
    body.horizontal = kept.horizontal;
    if (kept.home) {
      query.set('home_latitude_deg', String(kept.home.latitude_deg));
      query.set('home_longitude_deg', String(kept.home.longitude_deg));
    }
  }
  let text;
  try {
    text = await post(`api/v1/export?${query}`, JSON.stringify(body), 'application/json');
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    // Errors name the request's pointers (the legs, the vehicle, ...) or the rate_hz parameter.
    showProblem(form, banner, { ...e.problem, title: `Export: ${e.problem.title}` }, req.toInput)?.focus();
    said(`Export refused: ${e.problem.detail ?? e.problem.title}`);
    return;
  }
  const name = `heave-mission.${EXTENSION[format]}`;
  download(name, text, TYPE[format]);
  said(`Exported ${plural(legs, 'leg')} as ${name}.`);
}

export function wireMissions() {
  const picker = $('mission-file');
  $('mission-import').addEventListener('click', () => picker.click());
  picker.addEventListener('change', async () => {
    const file = picker.files[0];
    picker.value = ''; // the same file picked again imports again
    await importMission(file);
  });
  $('mission-export').addEventListener('click', () => exportMission($('mission-format').value));
}
