// The panels' Export buttons: each result as the API's JSON, byte for byte, and its CSV (export.js).
import { samplesToCsv, download, SERIES_COLUMNS, compareToCsv, bandsToCsv } from './export.js';
import { $, app } from './page.js';

export function wireDownloads() {
  for (const id of ['simulate', 'compare', 'montecarlo']) {
    $(`${id}-export-json`).addEventListener('click', () => {
      const res = app.results[id];
      if (res) download(`heave-${id}.json`, res.text, 'application/json');
    });
  }
  $('simulate-export-csv').addEventListener('click', () => {
    const r = app.results.simulate?.response;
    if (r?.series) download('heave-simulation.csv', samplesToCsv(r.series, SERIES_COLUMNS), 'text/csv');
  });
  $('compare-export-csv').addEventListener('click', () => {
    const r = app.results.compare?.response;
    if (r) download('heave-compare.csv', compareToCsv(r), 'text/csv');
  });
  $('montecarlo-export-csv').addEventListener('click', () => {
    const r = app.results.montecarlo?.response;
    if (r?.bands) download('heave-montecarlo-bands.csv', bandsToCsv(r.bands), 'text/csv');
  });
  $('export-csv').addEventListener('click', () => {
    const res = app.results.plan;
    if (res?.response.samples) download(`heave-${res.result.kind}.csv`, samplesToCsv(res.response.samples), 'text/csv');
  });
  $('export-json').addEventListener('click', () => {
    const res = app.results.plan;
    if (res) download(`heave-${res.result.kind}.json`, res.text, 'application/json');
  });
}
