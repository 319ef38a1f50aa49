// Exports: the samples as CSV (one header row with units, then one row per sample, full precision)
// and the API response as JSON, exactly as the service sent it.

// [API column, CSV header]; later exports (simulated state, tracking error) add columns here.
export const SAMPLE_COLUMNS = [
  ['time_s', 'time [s]'],
  ['depth_m', 'depth [m]'],
  ['velocity_m_s', 'velocity [m/s]'],
  ['acceleration_m_s2', 'acceleration [m/s^2]'],
  ['thrust_n', 'thrust [N]'],
];

// String(x) is the shortest text that reads back as the same double: no precision is lost.
export function samplesToCsv(samples, columns = SAMPLE_COLUMNS) {
  const lines = [columns.map(([, h]) => h).join(',')];
  const n = samples.count;
  for (let i = 0; i < n; i++) lines.push(columns.map(([k]) => String(samples[k][i])).join(','));
  return `${lines.join('\n')}\n`;
}

export function download(filename, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// The time series of /simulate (every column, units in the header).
export const SERIES_COLUMNS = [
  ['time_s', 'time [s]'],
  ['depth_m', 'depth [m]'],
  ['reference_depth_m', 'reference depth [m]'],
  ['velocity_m_s', 'velocity [m/s]'],
  ['reference_velocity_m_s', 'reference velocity [m/s]'],
  ['thrust_command_n', 'thrust command [N]'],
  ['thrust_applied_n', 'thrust applied [N]'],
  ['error_m', 'error [m]'],
  ['sliding_m_s', 'sliding variable [m/s]'],
  ['measured_depth_m', 'measured depth [m]'],
  ['estimated_velocity_m_s', 'estimated velocity [m/s]'],
];

// /compare: the three runs' series one after the other, with the reference named in each row.
export function compareToCsv(cmp) {
  const lines = [['reference', ...SERIES_COLUMNS.map(([, h]) => h)].join(',')];
  for (const k of ['time_optimal', 'quintic', 'filtered_step']) {
    const s = cmp.runs[k]?.series;
    if (!s) continue;
    for (let i = 0; i < s.count; i++) lines.push([k, ...SERIES_COLUMNS.map(([c]) => String(s[c][i]))].join(','));
  }
  return `${lines.join('\n')}\n`;
}

// /montecarlo: the P5/P50/P95 bands at their times.
export function bandsToCsv(b) {
  const cols = [['time [s]', b.time_s]];
  for (const [key, name, unit] of [['depth_m', 'depth', 'm'], ['error_m', 'error', 'm'], ['thrust_applied_n', 'thrust applied', 'N']]) {
    for (const q of ['p5', 'p50', 'p95']) cols.push([`${name} ${q.toUpperCase()} [${unit}]`, b[key][q]]);
  }
  const lines = [cols.map(([h]) => h).join(',')];
  for (let i = 0; i < b.count; i++) lines.push(cols.map(([, v]) => String(v[i])).join(','));
  return `${lines.join('\n')}\n`;
}
