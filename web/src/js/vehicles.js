// Saved vehicles: a name, the vehicle's coefficients (or physical parameters) and its thrust, as
// typed, kept in localStorage (`heave.vehicles.v1`) next to the API's presets. Saving takes the
// vehicle and thrust inputs shown; using one writes them back (the vehicle then goes to the API as
// coefficients or physical parameters: the API knows only its own presets).
import { parseNumber } from './fields.js';

export const VEHICLES_KEY = 'heave.vehicles.v1';
export const MAX_SAVED = 50;
const VEHICLE_KEYS = { coefficients: ['a', 'b', 'n'], physical: ['mass', 'addedMass', 'dragPhys', 'weight', 'buoyancy'] };
const THRUST_KEYS = { actuator: ['actMin', 'actMax', 'margin'], designed: ['uMin', 'uMax'] };

export function loadSaved(storage) {
  try {
    const list = JSON.parse(storage?.getItem(VEHICLES_KEY) ?? '[]');
    return Array.isArray(list) ? list.filter(valid).slice(0, MAX_SAVED) : [];
  } catch {
    return [];
  }
}

function valid(v) {
  return v && typeof v.name === 'string' && VEHICLE_KEYS[v.vehicleMode] && THRUST_KEYS[v.thrustMode]
    && typeof v.fields === 'object' && v.fields !== null;
}

function store(list, storage) {
  try {
    storage?.setItem(VEHICLES_KEY, JSON.stringify(list));
    return true;
  } catch {
    return false;
  }
}

// The saved form of the state's vehicle and thrust; a preset is saved as its coefficients (from the
// loaded presets). Returns { vehicle } or { error } for the name field.
export function vehicleOf(s, name, presets = []) {
  const n = String(name ?? '').trim();
  if (n === '') return { error: 'give the vehicle a name' };
  if (n.length > 64) return { error: 'a name has at most 64 characters' };
  let vehicleMode = s.vehicleMode;
  const fields = {};
  if (vehicleMode === 'preset') {
    const p = presets.find((v) => v.id === s.preset);
    if (!p) return { error: 'the preset\'s numbers are not loaded yet' };
    vehicleMode = 'coefficients';
    Object.assign(fields, { a: String(p.vehicle.inertia_kg), b: String(p.vehicle.drag_kg_per_m), n: String(p.vehicle.net_buoyancy_n) });
  } else {
    for (const k of VEHICLE_KEYS[vehicleMode]) fields[k] = s[k];
  }
  for (const k of THRUST_KEYS[s.thrustMode]) fields[k] = s[k];
  const bad = Object.entries(fields).filter(([k, t]) => parseNumber(t).message || (parseNumber(t).empty && k !== 'margin'));
  if (bad.length > 0) return { error: `the vehicle's and thrust's inputs must be numbers first (${bad.map(([k]) => k).join(', ')})` };
  return { vehicle: { name: n, vehicleMode, thrustMode: s.thrustMode, fields } };
}

// Saves (replacing one of the same name); returns the list.
export function saveVehicle(vehicle, storage) {
  const list = loadSaved(storage).filter((v) => v.name !== vehicle.name);
  list.unshift(vehicle);
  store(list.slice(0, MAX_SAVED), storage);
  return loadSaved(storage);
}

export function deleteVehicle(name, storage) {
  const list = loadSaved(storage).filter((v) => v.name !== name);
  store(list, storage);
  return list;
}

// The state with a saved vehicle's inputs written in.
export function withVehicle(s, vehicle) {
  return { ...s, vehicleMode: vehicle.vehicleMode, thrustMode: vehicle.thrustMode, ...vehicle.fields };
}
