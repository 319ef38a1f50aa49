// The form's derived notes: the one-line summary of each collapsed group, the true vehicle the %
// errors stand for, the uncertainty defaults the API will resolve, the preset's numbers and the
// designed thrust. Nothing here changes the state.
import { designedThrust, actuatorLimits, nominalVehicle, truthFromErrors } from './state.js';
import { fmt } from './format.js';
import { REQUEST_FIELDS, parseNumber, truthRangeError } from './fields.js';
import { $, form, app } from './page.js';

const FOLD_INFO = {
  controller: (s) => ({
    sliding_mode: `sliding mode · λ ${s.smLambda || '1'} 1/s · ${s.smSwitching === 'sign' ? 'sign' : `φ ${s.smPhi || '0.02'} m/s`}${s.smGain ? ` · K ${s.smGain} N` : ''}`,
    pid: `PID · ${s.pidKp || s.pidKi || s.pidKd ? 'gains' : `${s.pidBw || '1'} rad/s`} · ${s.pidAw.replace('_', '-')}`,
    feedforward: 'feedforward, open loop',
  }[s.ctrl]),
  truth: (s) => `a ${signed(s.truthA)} %, b ${signed(s.truthB)} %, N ${signed(s.truthN)} N`,
  actuator: (s) => `${s.simActMin || s.simActMax ? `${s.simActMin || '·'} … ${s.simActMax || '·'} N` : 'limits as thrust'}${Number(s.actLag) > 0 ? ` · τ ${s.actLag} s` : ''}${Number(s.actRate) > 0 ? ` · ${s.actRate} N/s` : ''}`,
  disturbance: (s) => [Number(s.dConst) ? `${s.dConst} N` : '', Number(s.dLoss) ? `loss ${s.dLoss} N` : '',
    Number(s.sineAmp) ? `sine ${s.sineAmp} N ${s.sineFreq} Hz` : '', Number(s.rndRms) ? `random ${s.rndRms} N rms` : ''].filter(Boolean).join(' · ') || 'none',
  sensor: (s) => `${Number(s.senNoise) ? `σ ${s.senNoise} m` : 'exact depth'} · ${{ observer: 'observer', difference_filter: 'difference filter', true_velocity: 'true velocity' }[s.estKind]}`,
  simulation: (s) => `${s.simRate} Hz · step ${s.simStep} s · ${s.seriesPts} points`,
  montecarlo: (s) => `${s.mcRuns} runs · seed ${s.mcSeed} · ±${s.mcSpreadA} % a, ±${s.mcSpreadB} % b`,
};
const signed = (t) => {
  const v = Number(String(t).trim() || 0);
  return Number.isFinite(v) ? `${v > 0 ? '+' : ''}${fmt(v)}` : String(t);
};

function updateSimNotes(s) {
  for (const [id, f] of Object.entries(FOLD_INFO)) $(`${id}-sum`).textContent = f(s);
  const nominal = nominalVehicle(s, app.vehicles);
  let truth;
  try {
    truth = truthFromErrors(s, nominal);
  } catch {
    truth = undefined;
  }
  const info = $('truth-info');
  if (truth === null) info.textContent = 'The true vehicle is the nominal one (no error).';
  else if (!truth || !Object.values(truth).every(Number.isFinite)) info.textContent = 'True vehicle: needs the nominal vehicle and numbers.';
  else {
    // (A truth outside the API's bounds is refused at its input, request.js: not "sent".)
    const outside = REQUEST_FIELDS.some((row) => row.truth && truthRangeError(row, parseNumber(s[row.key]).value ?? 0, nominal));
    info.textContent = `True a = ${fmt(truth.inertia_kg, 5)} kg · b = ${fmt(truth.drag_kg_per_m, 5)} kg/m · N = ${fmt(truth.net_buoyancy_n, 5)} N (${outside ? 'outside the API\'s range: not sent' : 'sent as truth'})`;
  }
  // The uncertainty bounds' defaults, as the API will resolve them.
  const ph = (id, v, unit) => { form.elements[id].placeholder = Number.isFinite(v) ? `${fmt(v)} ${unit}`.trim() : '30 %'; };
  if (nominal) {
    ph('unA', 0.3 * nominal.a, '');
    ph('unB', 0.3 * nominal.b, '');
    ph('unN', 0.3 * Math.abs(nominal.n), '');
    ph('unAmax', nominal.a + (Number(s.unA) || 0.3 * nominal.a), '');
    form.elements.mcSpreadN.placeholder = `${fmt(0.3 * Math.abs(nominal.n))} (30 %)`;
  }
  form.elements.unD.placeholder = 'sure bound';
  const act = actuatorLimits(s), d = designedThrust(s);
  const lim = act ?? d;
  form.elements.simActMin.placeholder = Number.isFinite(lim.min) ? String(lim.min) : '';
  form.elements.simActMax.placeholder = Number.isFinite(lim.max) ? String(lim.max) : '';
}

export function updateNotes(s) {
  updateSimNotes(s);
  const v = app.vehicles.find((p) => p.id === s.preset);
  const info = $('preset-info');
  info.replaceChildren();
  if (v) {
    const m = v.vehicle, t = v.thrust;
    info.append(`a = ${fmt(m.inertia_kg)} kg · b = ${fmt(m.drag_kg_per_m)} kg/m · N = ${fmt(m.net_buoyancy_n)} N; `
      + `suggested actuator ${fmt(t.actuator_min_n)} … ${fmt(t.actuator_max_n)} N, margin ${fmt(t.margin_n)} N`);
    const src = document.createElement('span');
    src.className = 'source';
    src.textContent = v.source;
    src.title = v.source;
    info.append(src);
  }
  const a = Number(s.mass) + Number(s.addedMass), n = Number(s.buoyancy) - Number(s.weight);
  $('physical-info').textContent = `a = m + added mass = ${fmt(a)} kg · N = B − W = ${fmt(n)} N`;
  const d = designedThrust(s);
  $('thrust-info').textContent = Number.isFinite(d.min) && Number.isFinite(d.max)
    ? `designed u₁ … u₂ = ${fmt(d.min)} … ${fmt(d.max)} N (actuator limits less the margin)`
    : 'designed bounds: actuator limits less the margin';
}