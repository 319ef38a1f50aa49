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
