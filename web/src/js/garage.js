// The saved vehicles' controls in the Vehicle group (vehicles.js keeps them): save the vehicle and
// thrust shown under a name, use one (its inputs are written into the form and the plan is redone),
// delete one.
import { loadSaved, saveVehicle, deleteVehicle, vehicleOf, withVehicle } from './vehicles.js';
import { $, app } from './page.js';
import { readForm, writeForm, persist } from './form.js';
import { run } from './panels.js';

export function listSaved(selected = $('savedVehicle').value) {
  const list = loadSaved(localStorage);
  const select = $('savedVehicle');
  select.replaceChildren(...(list.length ? list.map((v) => new Option(v.name, v.name)) : [new Option('none saved', '')]));
  if (list.some((v) => v.name === selected)) select.value = selected;
  $('use-vehicle').disabled = list.length === 0;
  $('delete-vehicle').disabled = list.length === 0;
}

function nameError(message) {
  const slot = $('vehicleName-err');
  slot.hidden = !message;
  slot.textContent = message ?? '';
  if (message) $('vehicleName').setAttribute('aria-invalid', 'true');
  else $('vehicleName').removeAttribute('aria-invalid');
}

export function saveShown() {
  const { state: s } = readForm();
  const r = vehicleOf(s, $('vehicleName').value, app.vehicles);
  nameError(r.error ?? null);
  if (r.error) {
    $('vehicleName').focus();
    return;
  }
  saveVehicle(r.vehicle, localStorage);
  listSaved(r.vehicle.name);
  $('saved-info').textContent = `Saved "${r.vehicle.name}": ${describe(r.vehicle)}.`;
}

export function useSelected() {
  const v = loadSaved(localStorage).find((x) => x.name === $('savedVehicle').value);
  if (!v) return;
  const { state: s } = readForm();
  app.state = withVehicle(s, v);
  writeForm(app.state);
  persist();
  $('saved-info').textContent = `Using "${v.name}": ${describe(v)}.`;
  run('plan', { focus: false });
}

export function deleteSelected() {
  const name = $('savedVehicle').value;
  if (!name) return;
  deleteVehicle(name, localStorage);
  listSaved();
  $('saved-info').textContent = `Deleted "${name}".`;
}

function describe(v) {
  const f = v.fields;
  const veh = v.vehicleMode === 'coefficients' ? `a ${f.a} kg, b ${f.b} kg/m, N ${f.n} N`
    : `m ${f.mass} kg, added ${f.addedMass} kg, b ${f.dragPhys} kg/m, W ${f.weight} N, B ${f.buoyancy} N`;
  const thr = v.thrustMode === 'actuator' ? `actuator ${f.actMin} … ${f.actMax} N, margin ${f.margin || 0} N` : `designed ${f.uMin} … ${f.uMax} N`;
  return `${veh}; ${thr}`;
}
