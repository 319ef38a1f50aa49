// The schedule's times as a mission planner reads them: each leg's arrive-by time and its slack, and
// the clock times of its start, arrival and end from the mission start (units.js), as extra columns
// of the legs table (results.js renderLegs) and rows of the brief.
import { unitsOf, readClock, clockText, showTime } from './units.js';
import { el } from './results.js';

// [{ head, cell(leg) }] for the legs table of a plan made with the state `s`.
export function legColumns(s) {
  const u = unitsOf(s);
  const start = readClock(u.start).value;
  const cols = [];
  const td = (text, value, col) => el('td', { class: 'text', 'data-col': col, 'data-value': value === undefined ? undefined : JSON.stringify(value) }, text);
  cols.push({
    head: 'Arrive by',
    cell: (l) => (l.by === null || l.by === undefined ? td('—', null, 'by')
      : td(`${showTime(l.by, u.time)} (slack ${showTime(l.by - l.arrival, u.time)})`, l.by, 'by')),
  });
  if (start !== undefined) {
    cols.push({ head: `Clock (from ${u.start})`, cell: (l) => td(`${clockText(start, l.start)} → ${clockText(start, l.arrival)} → ${clockText(start, l.end)}`, [clockText(start, l.start), clockText(start, l.arrival), clockText(start, l.end)], 'clock') });
  }
  return cols;
}
