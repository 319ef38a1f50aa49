// Time plots linked in time: one cursor across all (uPlot cursor sync), and zooming one zooms all
// (the x scale is copied in a setScale hook). A plot is described by a spec (below), independent of
// where its data came from; the spec builders at the end turn API results into specs. Later plots
// (tracking error with its bound, sliding variable, comparison overlays, Monte-Carlo percentile
// bands) are more specs: `series` overlay several curves, `fills` shade between two series.
//
// spec = {
//   key, title, symbol, unit,            caption "Depth z (m)", y axis "z (m)"
//   x: number[],                          time (s), shared by the series
//   series: [{ label, values, color, width?, dash? }],
//   fills: [{ between: [i, j], color }]   area between series i and j (0-based among `series`)
//   invert?: bool,                        y increases downwards (depth)
//   hlines: [{ y, color, dash?, label? }],  horizontal reference lines (limits)
//   hbands: [{ from, to, color, label? }],  shaded horizontal bands (e.g. the design margin)
//   vlines: [{ x, kind: 'switch'|'leg' }],  vertical markers
//   strips: [{ from, to, kind }],          phase strip along the top (stripLabels: names in it)
//   include: number[],                     y values the range must show (limits, targets)
// }
import uPlot from '../vendor/uplot.js';
import { fmt } from './format.js';

export const COLORS = {
  depth: '#1b5fb4', velocity: '#1d7f3f', acceleration: '#8a3ab9', thrust: '#c2410c',
  limit: '#3a3f47', actuator: '#b91c1c', margin: 'rgba(185, 28, 28, 0.09)', hover: '#6b7280',
  target: '#1b5fb4', speedLimit: '#3a3f47', terminal: '#9ca3af',
  switch: 'rgba(55, 65, 81, 0.75)', leg: 'rgba(107, 114, 128, 0.45)',
};
export const PHASE_COLORS = {
  stop: '#e76f51', slow_down: '#e9c46a', accelerate: '#f4a261', cruise: '#2a9d8f', brake: '#457b9d',
  dwell: '#c7ccd3', hover: '#c7ccd3',
};

const SYNCED_EVENTS = new Set(['mousemove', 'mouseenter', 'mouseleave']);
const FONT = '11px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

// `height`: canvas height in CSS pixels, or a function giving it (evaluated at each render/resize).
export function createPlotGroup(container, { syncKey = 'heave-time', height: heightOpt = 200 } = {}) {
  const charts = [];
  let height = 200;
  let syncing = false;
  let observer = null;

  function linkX(u, key) {
    if (key !== 'x' || syncing) return;
    const { min, max } = u.scales.x;
    syncing = true;
    try {
      for (const o of charts) {
        if (o !== u && (o.scales.x.min !== min || o.scales.x.max !== max)) o.setScale('x', { min, max });
      }
    } finally {
      syncing = false;
    }
  }

  function destroy() {
    observer?.disconnect();
    observer = null;
    for (const u of charts) u.destroy();
    charts.length = 0;
    container.replaceChildren();
  }

  function render(specs) {
    destroy();
    height = typeof heightOpt === 'function' ? heightOpt() : heightOpt;
    const figures = specs.map((spec) => {
      const fig = document.createElement('figure');
      fig.className = 'plot';
      fig.dataset.key = spec.key;
      const cap = document.createElement('figcaption');
      cap.innerHTML = `<span class="plot-title"></span> <span class="unit"></span>`;
      cap.firstElementChild.textContent = `${spec.title}${spec.symbol ? ` ${spec.symbol}` : ''}`;
      cap.lastElementChild.textContent = spec.unit;
      const box = document.createElement('div');
      box.className = 'plot-box';
      box.setAttribute('role', 'img');
      const n = spec.x.length;
      box.setAttribute('aria-label', `${spec.title} (${spec.unit}) against time, ${fmt(spec.x[0])} to ${fmt(spec.x[n - 1])} s`);
      fig.append(cap, box);
      container.append(fig);
      return { fig, box, spec };
    });
    // Widths are known once the figures are laid out.
    for (const { fig, box, spec } of figures) {
      const u = new uPlot(options(spec, box.clientWidth || 400, height, linkX, fig, syncKey), data(spec), box);
      charts.push(u);
    }
    observer = new ResizeObserver(() => {
      figures.forEach(({ box }, i) => {
        const w = Math.floor(box.clientWidth);
        if (w > 0 && charts[i] && w !== charts[i].width) charts[i].setSize({ width: w, height });
      });
    });
    for (const { box } of figures) observer.observe(box);
  }

  return {
    charts,
    render,
    destroy,
    zoomX(min, max) {
      if (charts.length > 0) charts[0].setScale('x', { min, max });
    },
    resetZoom() {
      const u = charts[0];
      if (!u) return;
      const x = u.data[0];
      u.setScale('x', { min: x[0], max: x[x.length - 1] });
    },
  };
}

function data(spec) {
  return [spec.x, ...spec.series.map((s) => s.values)];
}

function options(spec, width, height, linkX, fig, syncKey) {
  const include = (spec.include ?? []).filter(Number.isFinite);
  const axis = {
    font: FONT, labelFont: FONT, stroke: '#4b5563', labelSize: 16,
    grid: { stroke: 'rgba(0,0,0,0.07)', width: 1 },
    ticks: { stroke: 'rgba(0,0,0,0.18)', width: 1, size: 4 },
  };
  return {
    width, height,
    padding: [spec.strips?.length ? 14 : 8, 10, 0, 0],
    scales: {
      x: { time: false },
      y: {
        dir: spec.invert ? -1 : 1,
        range: (u, dmin, dmax) => {
          let lo = Math.min(dmin, ...include), hi = Math.max(dmax, ...include);
          if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
          const span = hi - lo;
          const pad = span > 0 ? span * 0.06 : Math.max(Math.abs(hi) * 0.05, 1e-3);
          return [lo - pad, hi + pad];
        },
      },
    },
    axes: [
      { ...axis, label: 'time t (s)', size: 34 },
      { ...axis, label: `${spec.symbol || spec.title} (${spec.unit})`, size: 58, values: (u, splits) => splits.map((v) => fmt(v, 4)) },
    ],
    series: [
      { label: 't (s)', value: (u, v) => (v == null ? '—' : fmt(v, 5)) },
      ...spec.series.map((s) => ({
        label: s.label, stroke: s.color, width: s.width ?? 1.75, dash: s.dash, points: { show: false },
        value: (u, v) => (v == null ? '—' : `${fmt(v, 4)} ${spec.unit}`),
      })),
    ],
    bands: (spec.fills ?? []).map((f) => ({ series: [f.between[0] + 1, f.between[1] + 1], fill: f.color })),
    cursor: {
      sync: { key: syncKey, filters: { pub: (type) => SYNCED_EVENTS.has(type) } },
      drag: { x: true, y: false, setScale: true },
      points: { size: 6 },
    },
    // The live legend (values under the cursor) sits in the caption, right of the title.
    legend: { live: true, mount: (u, el) => fig.querySelector('figcaption').append(el) },
    hooks: {
      drawAxes: [(u) => drawUnder(u, spec)],
      draw: [
        (u) => {
          drawOver(u, spec);
          if (!fig.dataset.drawn) {
            fig.dataset.drawn = '1';
            if (performance.getEntriesByName('heave:first-plot').length === 0) performance.mark('heave:first-plot');
          }
        },
      ],
      setScale: [linkX],
    },
  };
}

const px = (v) => v * uPlot.pxRatio;

function clipToPlot(u, fn) {
  const { ctx, bbox } = u;
  ctx.save();
  ctx.beginPath();
  ctx.rect(bbox.left, bbox.top, bbox.width, bbox.height);
  ctx.clip();
  try {
    fn(ctx, bbox);
  } finally {
    ctx.restore();
  }
}

function drawUnder(u, spec) {
  clipToPlot(u, (ctx, bbox) => {
    for (const b of spec.hbands ?? []) {
      if (!Number.isFinite(b.from) || !Number.isFinite(b.to)) continue;
      const y0 = u.valToPos(b.from, 'y', true), y1 = u.valToPos(b.to, 'y', true);
      ctx.fillStyle = b.color;
      ctx.fillRect(bbox.left, Math.min(y0, y1), bbox.width, Math.abs(y1 - y0));
    }
    for (const m of spec.vlines ?? []) {
      const x = Math.round(u.valToPos(m.x, 'x', true)) + 0.5;
      ctx.strokeStyle = m.kind === 'switch' ? COLORS.switch : COLORS.leg;
      ctx.lineWidth = px(1);
      ctx.setLineDash(m.kind === 'switch' ? [px(4), px(3)] : []);
      ctx.beginPath();
      ctx.moveTo(x, bbox.top);
      ctx.lineTo(x, bbox.top + bbox.height);
      ctx.stroke();
    }
  });
}

function drawOver(u, spec) {
  clipToPlot(u, (ctx, bbox) => {
    ctx.font = `${px(10)}px system-ui, sans-serif`;
    ctx.textBaseline = 'bottom';
    for (const h of spec.hlines ?? []) {
      if (!Number.isFinite(h.y)) continue;
      const y = Math.round(u.valToPos(h.y, 'y', true)) + 0.5;
      if (y < bbox.top || y > bbox.top + bbox.height) continue; // outside the shown range
      ctx.strokeStyle = h.color;
      ctx.lineWidth = px(h.width ?? 1);
      ctx.setLineDash(h.dash ? h.dash.map(px) : []);
      ctx.beginPath();
      ctx.moveTo(bbox.left, y);
      ctx.lineTo(bbox.left + bbox.width, y);
      ctx.stroke();
      if (h.label) {
        ctx.fillStyle = h.color;
        ctx.textAlign = h.align ?? 'right';
        // Above the line, unless asked (lower limits) or too close to the top.
        const below = h.labelBelow ? y + px(12) < bbox.top + bbox.height : y - px(12) < bbox.top;
        const lx = h.align === 'left' ? bbox.left + px(4) : bbox.left + bbox.width - px(4);
        ctx.fillText(h.label, lx, below ? y + px(12) : y - px(2));
      }
    }
  });
  // The phase strip sits in the top padding, above the plot area.
  const strips = spec.strips ?? [];
  if (strips.length === 0) return;
  const { ctx, bbox } = u;
  ctx.save();
  const h = px(spec.stripLabels ? 11 : 5), top = bbox.top - h - px(1);
  ctx.font = `${px(9)}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'center';
  const xmin = u.scales.x.min, xmax = u.scales.x.max;
  for (const s of strips) {
    const a = Math.max(s.from, xmin), b = Math.min(s.to, xmax);
    if (!(b > a)) continue;
    const x0 = u.valToPos(a, 'x', true), x1 = u.valToPos(b, 'x', true);
    ctx.fillStyle = PHASE_COLORS[s.kind] ?? '#d1d5db';
    ctx.fillRect(x0, top, Math.max(x1 - x0, px(1)), h);
    if (spec.stripLabels) {
      const name = s.kind.replace('_', ' ');
      if (ctx.measureText(name).width + px(6) < x1 - x0) {
        ctx.fillStyle = '#111827';
        ctx.fillText(name, (x0 + x1) / 2, top + h / 2 + px(0.5));
      }
    }
  }
  ctx.restore();
}

// ---- spec builders -------------------------------------------------------------------------

// The planned trajectory of a plan or schedule (results.js normalises both): depth, velocity,
// acceleration and thrust, with the limits and markers. `ctx` = { actuator: {min, max} | null }.
export function trajectoryCharts(r, ctx = {}) {
  const s = r.samples;
  if (!s || !(s.count >= 2)) return [];
  const x = s.time_s;
  const vlines = [
    ...r.switchTimes.map((t) => ({ x: t, kind: 'switch' })),
    ...r.legs.flatMap((l, i) => [
      ...(r.legs.length > 1 ? [{ x: l.arrival, kind: 'leg' }] : []),
      ...(l.dwell > 0 && i < r.legs.length - 1 ? [{ x: l.end, kind: 'leg' }] : []),
    ]),
  ];
  const strips = [
    ...r.phases.map((p) => ({ from: p.start_s, to: p.end_s, kind: p.kind })),
    ...r.legs.filter((l) => l.dwell > 0).map((l) => ({ from: l.arrival, to: l.end, kind: 'dwell' })),
  ];
  const common = { x, vlines, strips };
  const f = r.feasibility;
  const targets = [...new Set(r.legs.map((l) => l.target))];
  const vlim = r.speedLimit;
  const designed = { min: f.designed_thrust.min_n, max: f.designed_thrust.max_n };
  const act = ctx.actuator && Number.isFinite(ctx.actuator.min) && Number.isFinite(ctx.actuator.max) ? ctx.actuator : null;

  const thrustLines = [
    { y: designed.max, color: COLORS.limit, dash: [5, 3], label: `designed max ${fmt(designed.max)} N`, align: 'left' },
    { y: designed.min, color: COLORS.limit, dash: [5, 3], label: `designed min ${fmt(designed.min)} N`, labelBelow: true, align: 'left' },
    { y: f.hover_thrust_n, color: COLORS.hover, dash: [1, 3], label: `hover N = ${fmt(f.hover_thrust_n)} N` },
  ];
  const thrustBands = [];
  if (act) {
    thrustLines.push(
      { y: act.max, color: COLORS.actuator, label: `actuator max ${fmt(act.max)} N` },
      { y: act.min, color: COLORS.actuator, label: `actuator min ${fmt(act.min)} N`, labelBelow: true },
    );
    thrustBands.push({ from: designed.max, to: act.max, color: COLORS.margin }, { from: act.min, to: designed.min, color: COLORS.margin });
  }

  const velocityLines = [
    { y: f.descent.terminal_speed_m_s, color: COLORS.terminal, dash: [2, 3], label: `terminal ↓ ${fmt(f.descent.terminal_speed_m_s)} m/s`, align: 'left' },
    { y: -f.ascent.terminal_speed_m_s, color: COLORS.terminal, dash: [2, 3], label: `terminal ↑ ${fmt(f.ascent.terminal_speed_m_s)} m/s`, labelBelow: true, align: 'left' },
  ];
  if (Number.isFinite(vlim)) {
    velocityLines.push(
      { y: vlim, color: COLORS.speedLimit, dash: [5, 3], label: `limit ${fmt(vlim)} m/s` },
      { y: -vlim, color: COLORS.speedLimit, dash: [5, 3], label: `limit -${fmt(vlim)} m/s`, labelBelow: true },
    );
  }

  return [
    {
      ...common, key: 'depth', title: 'Depth', symbol: 'z', unit: 'm', invert: true, stripLabels: true,
      series: [{ label: 'z', values: s.depth_m, color: COLORS.depth, width: 2 }],
      hlines: targets.map((t) => ({ y: t, color: COLORS.target, dash: [1, 3], label: `target ${fmt(t)} m` })),
      include: [...targets, r.start.depth_m],
    },
    {
      ...common, key: 'velocity', title: 'Velocity', symbol: 'ż', unit: 'm/s',
      series: [{ label: 'ż', values: s.velocity_m_s, color: COLORS.velocity }],
      hlines: velocityLines, include: [0, ...(Number.isFinite(vlim) ? [vlim, -vlim] : [])],
    },
    {
      ...common, key: 'acceleration', title: 'Acceleration', symbol: 'z̈', unit: 'm/s²',
      series: [{ label: 'z̈', values: s.acceleration_m_s2, color: COLORS.acceleration }],
      hlines: [{ y: 0, color: 'rgba(0,0,0,0.25)' }], include: [0],
    },
    {
      ...common, key: 'thrust', title: 'Thrust', symbol: 'u', unit: 'N',
      series: [{ label: 'u', values: s.thrust_n, color: COLORS.thrust, width: 2 }],
      hlines: thrustLines, hbands: thrustBands,
      include: act ? [act.min, act.max] : [designed.min, designed.max],
    },
  ];
}
