// Mission files in and out (docs/missions.md): Import reads a picked file through POST /api/v1/import
// and puts its legs in the legs table; Export plans the form's /plan or /schedule request through
// POST /api/v1/export?format= and downloads the file. The horizontal positions and home of an imported
// QGC file are kept (not shown) and sent back with an export of as many legs.
import { ApiProblem, showBanner, hideBanner } from './api.js';
import { download } from './export.js';
import { buildRequest } from './request.js';
import { $, app, banner } from './page.js';
import { editLegs } from './form.js';
import { run } from './panels.js';

const EXTENSION = { moos: 'bhv', 'qgc-plan': 'plan', 'qgc-wpl': 'waypoints', csv: 'csv' };
const status = () => $('mission-status');
let kept = null; // { horizontal: [...], home: {...} } of the last imported QGC file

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

// The problem of a refused file or export, in the banner (its fields are lines or pointers of the
// file, or query parameters: no input of the form takes them).
function refused(e, what) {
  if (!(e instanceof ApiProblem)) throw e;
  showBanner(banner, { ...e.problem, title: `${what}: ${e.problem.title}` }, e.problem.errors ?? []);
  said(`${what} refused: ${e.problem.detail ?? e.problem.title}`);
}

export async function importMission(file) {
  if (!file) return;
  said(`Reading ${file.name}…`);
  let answer;
  try {
    answer = JSON.parse(await post('api/v1/import', await file.text(), 'text/plain'));
  } catch (e) {
    refused(e, `Import of ${file.name}`);
    return;
  }
  hideBanner(banner);
  kept = answer.horizontal ? { horizontal: answer.horizontal, home: answer.source.home ?? null } : null;
  // The table takes depth and dwell; a leg's own speed limit is not a field of the form.
  editLegs((legs) => {
    legs.splice(0, legs.length, ...answer.legs.map((l) => ({ depth: String(l.target_depth_m), dwell: String(l.dwell_s) })));
  }, 0);
  const speeds = answer.legs.filter((l) => l.max_speed_m_s !== undefined).length;
  const parts = [`Imported ${answer.legs.length} leg${answer.legs.length === 1 ? '' : 's'} from ${file.name} (${answer.source.format})`];
  if (answer.skipped.length) parts.push(`${answer.skipped.length} item${answer.skipped.length === 1 ? '' : 's'} skipped`);
  if (speeds) parts.push(`${speeds} leg speed limit${speeds === 1 ? '' : 's'} not taken (the form has one speed limit)`);
  said(`${parts.join('; ')}.`);
  renderSkipped(answer);
  run('plan');
}

function renderSkipped(answer) {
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

export async function exportMission(format) {
  const req = buildRequest('plan', app.state, { vehicles: app.vehicles });
  if (req.errors.length) {
    showBanner(banner, { title: 'Export: the form has invalid inputs' }, req.errors);
    said('Export refused: fix the inputs first.');
    return;
  }
  const body = { ...req.body };
  const query = new URLSearchParams({ format });
  const legs = body.legs?.length ?? 1;
  if (kept && kept.horizontal.length === legs && format.startsWith('qgc')) {
    body.horizontal = kept.horizontal;
    if (kept.home) {
      query.set('home_latitude_deg', String(kept.home.latitude_deg));
      query.set('home_longitude_deg', String(kept.home.longitude_deg));
    }
  }
  const rate = $('mission-rate').value.trim();
  if (rate !== '' && (format === 'csv' || format === 'moos')) query.set('rate_hz', rate);
  let text;
  try {
    text = await post(`api/v1/export?${query}`, JSON.stringify(body), 'application/json');
  } catch (e) {
    refused(e, 'Export');
    return;
  }
  hideBanner(banner);
  const name = `heave-mission.${EXTENSION[format]}`;
  download(name, text, format === 'qgc-plan' ? 'application/json' : format === 'csv' ? 'text/csv' : 'text/plain');
  said(`Exported ${legs} leg${legs === 1 ? '' : 's'} as ${name}.`);
}

export function wireMissions() {
  const picker = $('mission-file');
  $('mission-import').addEventListener('click', () => picker.click());
  picker.addEventListener('change', async () => {
    await importMission(picker.files[0]);
    picker.value = ''; // the same file picked again imports again
  });
  $('mission-export').addEventListener('click', () => exportMission($('mission-format').value));
}
