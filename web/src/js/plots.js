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
//   vlines: [{ x, kind: 'switch'|'leg', color?, dash? }],  vertical markers
//   strips: [{ from, to, kind }],          phase strip along the top (stripLabels: names in it)
//   include: number[],                     y values the range must show (limits, targets)
// }
import uPlot from '../vendor/uplot.js';
import { fmt, fmtNear } from './format.js';
import { exactSamples } from './exact.js';
import { mmss } from './units.js';

export const COLORS = {
  depth: '#1b5fb4', velocity: '#1d7f3f', acceleration: '#8a3ab9', thrust: '#c2410c',
  limit: '#3a3f47', actuator: '#b91c1c', margin: 'rgba(185, 28, 28, 0.09)', hover: '#6b7280',
  target: '#1b5fb4', speedLimit: '#3a3f47', terminal: '#9ca3af', surface: '#0e7490', air: 'rgba(185, 28, 28, 0.08)',
  switch: 'rgba(55, 65, 81, 0.75)', leg: 'rgba(107, 114, 128, 0.45)',
};
export const PHASE_COLORS = {
  stop: '#e76f51', slow_down: '#e9c46a', accelerate: '#f4a261', cruise: '#2a9d8f', coast: '#8ab17d', brake: '#457b9d',
  dwell: '#c7ccd3', hover: '#c7ccd3',
};

const SYNCED_EVENTS = new Set(['mousemove', 'mouseenter', 'mouseleave']);
const FONT = '11px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

// `height`: canvas height in CSS pixels, or a function giving it (evaluated at each render/resize).
export function createPlotGroup(container, { syncKey = 'heave-time', height: heightOpt = 200 } = {}) {
  const charts = [];
  const holders = new WeakMap(); // chart -> { spec }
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
      const holder = { spec };
      const u = new uPlot(options(holder, box.clientWidth || 400, height, linkX, fig, syncKey), data(spec), box);
      holders.set(u, holder);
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

  // New data and decorations for the same plots (same keys and series, as while a profile is being
  // edited): the plots are kept and redrawn, which is much cheaper than making them again.
  function update(specs) {
    const same = charts.length === specs.length && specs.every((sp, i) => {
      const old = holders.get(charts[i])?.spec;
      return old && old.key === sp.key && old.series.length === sp.series.length && old.unit === sp.unit && old.invert === sp.invert
        && old.timeUnit === sp.timeUnit
        && Boolean(old.strips?.length) === Boolean(sp.strips?.length);
    });
    if (!same) return render(specs);
    specs.forEach((sp, i) => {
      holders.get(charts[i]).spec = sp;
      charts[i].setData(data(sp));
      const n = sp.x.length;
      charts[i].root.parentElement?.setAttribute('aria-label', `${sp.title} (${sp.unit}) against time, ${fmt(sp.x[0])} to ${fmt(sp.x[n - 1])} s`);
    });
    return undefined;
  }

  return {
    charts,
    render,
    update,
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

// `holder.spec` is the plot's current spec: update() swaps it (with the data) without a new plot.
function options(holder, width, height, linkX, fig, syncKey) {
  const spec = holder.spec;
  const include = () => (holder.spec.include ?? []).filter(Number.isFinite);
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
          let lo = Math.min(dmin, ...include()), hi = Math.max(dmax, ...include());
          if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
          const span = hi - lo;
          const pad = span > 0 ? span * 0.06 : Math.max(Math.abs(hi) * 0.05, 1e-3);
          return [lo - pad, hi + pad];
        },
      },
    },
    axes: [
      // (x stays seconds; in mm:ss, plotunits.js, the ticks and the cursor read it so)
      spec.timeUnit === 'mmss'
        ? { ...axis, label: 'time t (mm:ss)', size: 34, values: (u, splits) => splits.map((v) => mmss(v, splitDecimals(splits))) }
        : { ...axis, label: 'time t (s)', size: 34 },
      { ...axis, label: `${spec.symbol || spec.title} (${spec.unit})`, size: 58, values: (u, splits) => {
        const scale = Math.max(...splits.map(Math.abs));
        return splits.map((v) => fmtNear(v, scale, 4));
      } },
    ],
    series: [
      spec.timeUnit === 'mmss'
        ? { label: 't (mm:ss)', value: (u, v) => (v == null ? '—' : mmss(v, 1)) }
        : { label: 't (s)', value: (u, v) => (v == null ? '—' : fmt(v, 5)) },
      ...spec.series.map((s) => ({
        label: s.label, stroke: s.color, width: s.width ?? 1.75, dash: s.dash, points: { show: false }, spanGaps: s.spanGaps ?? false,
        value: (u, v) => (v == null ? '—' : `${fmtNear(v, Math.max(Math.abs(u.scales.y.min ?? 0), Math.abs(u.scales.y.max ?? 0)), 4)} ${spec.unit}`),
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
      drawAxes: [(u) => drawUnder(u, holder.spec)],
      draw: [
        (u) => {
          drawOver(u, holder.spec);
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
// Decimals of the seconds in mm:ss ticks: as many as the tick spacing needs (0.5 s apart: one).
function splitDecimals(splits) {
  const step = splits.length > 1 ? Math.abs(splits[1] - splits[0]) : 1;
  return step >= 1 ? 0 : step >= 0.1 ? 1 : 2;
}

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
      ctx.strokeStyle = m.color ?? (m.kind === 'switch' ? COLORS.switch : COLORS.leg);
      ctx.lineWidth = px(1);
      ctx.setLineDash(m.kind === 'switch' || m.dash ? [px(4), px(3)] : []);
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
// The curves go through every thrust switch and phase end exactly (exact.js), not only the samples.
export function trajectoryCharts(r, ctx = {}) {
  const s = exactSamples(r);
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
      // The surface (depth 0) always; a target above it is labelled as such in red.
      hlines: [
        { y: 0, color: COLORS.surface, label: 'surface 0 m', align: 'left' },
        ...targets.map((t) => (t < 0
          ? { y: t, color: COLORS.actuator, dash: [4, 3], label: `target ${fmt(t)} m: above the surface` }
          : { y: t, color: COLORS.target, dash: [1, 3], label: `target ${fmt(t)} m` })),
      ],
      hbands: targets.some((t) => t < 0) || r.start.depth_m < 0 ? [{ from: Math.min(...targets, r.start.depth_m), to: 0, color: COLORS.air }] : [],
      include: [...targets, r.start.depth_m, 0],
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

// ---- closed-loop simulation ----------------------------------------------------------------

export const SIM_COLORS = {
  truth: '#1b5fb4', reference: '#6b7280', error: '#b45309', bound: '#15803d', boundFill: 'rgba(21, 128, 61, 0.10)',
  sliding: '#8a3ab9', layer: '#8a3ab9', command: 'rgba(194, 65, 12, 0.55)', applied: '#c2410c', velocity: '#1d7f3f',
  estimate: 'rgba(29, 127, 63, 0.5)',
  time_optimal: '#1b5fb4', quintic: '#c2410c', filtered_step: '#1d7f3f',
  p50: '#1b5fb4', band: 'rgba(27, 95, 180, 0.20)', bandEdge: 'rgba(27, 95, 180, 0.45)',
};
const MM = 1000; // errors are plotted in mm (the API's metres x 1000)

// Thrust switches and phases of a reference that is a plan or a schedule; its end as a grey line.
export function referenceMarks(ref) {
  const vlines = [], strips = [];
  if (ref.plan) {
    for (const t of ref.plan.switch_times_s) vlines.push({ x: t, kind: 'switch' });
    for (const p of ref.plan.phases) strips.push({ from: p.start_s, to: p.end_s, kind: p.kind });
  } else if (ref.schedule) {
    for (const l of ref.schedule.legs) {
      for (const t of l.plan.switch_times_s) vlines.push({ x: l.start_s + t, kind: 'switch' });
      for (const p of l.plan.phases) strips.push({ from: l.start_s + p.start_s, to: l.start_s + p.end_s, kind: p.kind });
      if (l.dwell_s > 0) strips.push({ from: l.arrival_s, to: l.end_s, kind: 'dwell' });
      vlines.push({ x: l.arrival_s, kind: 'leg' });
    }
  }
  if (ref.duration_s > 0) vlines.push({ x: ref.duration_s, kind: 'leg' });
  return { vlines, strips };
}

function limitLines(actuator, designed) {
  const lines = [], bands = [];
  if (designed) {
    lines.push(
      { y: designed.max_n, color: COLORS.limit, dash: [5, 3], label: `designed max ${fmt(designed.max_n)} N`, align: 'left' },
      { y: designed.min_n, color: COLORS.limit, dash: [5, 3], label: `designed min ${fmt(designed.min_n)} N`, labelBelow: true, align: 'left' },
    );
  }
  if (actuator) {
    lines.push(
      { y: actuator.max_n, color: COLORS.actuator, label: `actuator max ${fmt(actuator.max_n)} N` },
      { y: actuator.min_n, color: COLORS.actuator, label: `actuator min ${fmt(actuator.min_n)} N`, labelBelow: true },
    );
    if (designed) {
      bands.push({ from: designed.max_n, to: actuator.max_n, color: COLORS.margin }, { from: actuator.min_n, to: designed.min_n, color: COLORS.margin });
    }
  }
  return { lines, bands, include: actuator ? [actuator.min_n, actuator.max_n] : designed ? [designed.min_n, designed.max_n] : [] };
}

function boundDecor(bound, guaranteed) {
  if (!(bound > 0)) return { hlines: [{ y: 0, color: 'rgba(0,0,0,0.25)' }], hbands: [], include: [0] };
  const b = bound * MM;
  const what = guaranteed ? 'guaranteed bound' : 'bound (not guaranteed)';
  return {
    hlines: [
      { y: b, color: SIM_COLORS.bound, dash: [5, 3], label: `${what} +${fmt(b)} mm`, align: 'left' },
      { y: -b, color: SIM_COLORS.bound, dash: [5, 3], label: `−${fmt(b)} mm`, labelBelow: true, align: 'left' },
      { y: 0, color: 'rgba(0,0,0,0.25)' },
    ],
    hbands: [{ from: -b, to: b, color: SIM_COLORS.boundFill }],
    include: [-b, b],
  };
}

const scale = (values, k) => values.map((v) => (v == null ? v : v * k));

// One /simulate answer: depth (true and reference), tracking error with the guaranteed bound, the
// sliding variable with the boundary layer (sliding mode; velocity otherwise), thrust commanded and
// applied with the actuator limits. `ctx.actuator` = the saturation used ({min_n, max_n}).
export function trackingCharts(sim) {
  const s = sim.series;
  if (!s || !(s.count >= 2)) return [];
  const x = s.time_s;
  const ref = sim.reference;
  const { vlines, strips } = referenceMarks(ref);
  const common = { x, vlines, strips };
  const smc = sim.sliding_mode;
  const settings = sim.settings ?? {};
  const sm = settings.controller?.sliding_mode;
  const phi = sm && sm.switching === 'boundary_layer' ? sm.boundary_layer_m_s : null;
  const thr = limitLines(settings.actuator, ref.designed_thrust);
  const err = boundDecor(smc?.error_bound_m, smc?.guarantee_applies);
  const specs = [
    {
      ...common, key: 'depth', title: 'Depth', symbol: 'z', unit: 'm', invert: true, stripLabels: true,
      series: [
        { label: 'z true', values: s.depth_m, color: SIM_COLORS.truth, width: 2 },
        { label: 'z_d ref', values: s.reference_depth_m, color: SIM_COLORS.reference, width: 1.25, dash: [5, 3] },
      ],
      hlines: [{ y: ref.target_depth_m, color: COLORS.target, dash: [1, 3], label: `target ${fmt(ref.target_depth_m)} m` }],
      include: [ref.start_depth_m, ref.target_depth_m],
    },
    {
      ...common, key: 'error', title: 'Tracking error', symbol: 'e = z − z_d', unit: 'mm',
      series: [{ label: 'e', values: scale(s.error_m, MM), color: SIM_COLORS.error, width: 1.75 }],
      ...err,
    },
  ];
  if (smc) {
    const layer = phi ? [
      { y: phi, color: SIM_COLORS.layer, dash: [5, 3], label: `layer +φ = ${fmt(phi)} m/s`, align: 'left' },
      { y: -phi, color: SIM_COLORS.layer, dash: [5, 3], label: `−φ`, labelBelow: true, align: 'left' },
    ] : [];
    specs.push({
      ...common, key: 'sliding', title: 'Sliding variable', symbol: 's', unit: 'm/s',
      series: [{ label: 's', values: s.sliding_m_s, color: SIM_COLORS.sliding, width: 1.5 }],
      hlines: [...layer, { y: 0, color: 'rgba(0,0,0,0.25)' }],
      hbands: phi ? [{ from: -phi, to: phi, color: 'rgba(138, 58, 185, 0.07)' }] : [],
      include: phi ? [-phi, phi] : [0],
    });
  } else {
    specs.push({
      ...common, key: 'velocity', title: 'Velocity', symbol: 'ż', unit: 'm/s',
      series: [
        { label: 'ż true', values: s.velocity_m_s, color: SIM_COLORS.velocity, width: 1.75 },
        { label: 'ż_d ref', values: s.reference_velocity_m_s, color: SIM_COLORS.reference, width: 1.25, dash: [5, 3] },
        { label: 'v̂ est', values: s.estimated_velocity_m_s, color: SIM_COLORS.estimate, width: 1 },
      ],
      hlines: [{ y: 0, color: 'rgba(0,0,0,0.25)' }], include: [0],
    });
  }
  specs.push({
    ...common, key: 'thrust', title: 'Thrust', symbol: 'u', unit: 'N',
    series: [
      { label: 'applied', values: s.thrust_applied_n, color: SIM_COLORS.applied, width: 2 },
      { label: 'command', values: s.thrust_command_n, color: SIM_COLORS.command, width: 1, dash: [3, 2] },
    ],
    hlines: thr.lines, hbands: thr.bands, include: thr.include,
  });
  return specs;
}

// Linear interpolation of (xs, ys) at the sorted times `at`; null outside [xs[0], xs[n-1]].
function resample(xs, ys, at) {
  const out = new Array(at.length);
  let j = 0;
  const n = xs.length;
  for (let i = 0; i < at.length; i++) {
    const t = at[i];
    if (t < xs[0] || t > xs[n - 1]) { out[i] = null; continue; }
    while (j < n - 2 && xs[j + 1] < t) j++;
    const x0 = xs[j], x1 = xs[j + 1];
    out[i] = t <= x0 ? ys[j] : t >= x1 ? ys[j + 1] : ys[j] + (ys[j + 1] - ys[j]) * ((t - x0) / (x1 - x0));
  }
  return out;
}

export const COMPARE_RUNS = [['time_optimal', 'time-optimal'], ['quintic', 'quintic'], ['filtered_step', 'filtered step']];

// One /compare answer: the three runs' series have their own times; they are drawn on the union of
// those times (each run's own samples exact, linear in between, none after its horizon).
export function comparisonCharts(cmp) {
  const runs = COMPARE_RUNS.filter(([k]) => cmp.runs[k]?.series?.count >= 2);
  if (runs.length === 0) return [];
  const times = [...new Set(runs.flatMap(([k]) => cmp.runs[k].series.time_s))].sort((a, b) => a - b);
  const col = (k, c, f = 1) => {
    const s = cmp.runs[k].series;
    const v = resample(s.time_s, s[c], times);
    return f === 1 ? v : scale(v, f);
  };
  const vlines = runs.map(([k]) => ({ x: cmp.runs[k].reference.duration_s, kind: 'leg', color: SIM_COLORS[k], dash: true }));
  const first = cmp.runs[runs[0][0]];
  const ref = first.reference;
  const common = { x: times, vlines };
  const smc = first.sliding_mode;
  const err = boundDecor(smc?.error_bound_m, runs.every(([k]) => cmp.runs[k].sliding_mode?.guarantee_applies));
  const thr = limitLines(cmp.settings?.actuator, ref.designed_thrust);
  return [
    {
      ...common, key: 'depth', title: 'Reference depth', symbol: 'z_d', unit: 'm', invert: true,
      series: runs.map(([k, name]) => ({ label: name, values: col(k, 'reference_depth_m'), color: SIM_COLORS[k], width: 2 })),
      hlines: [{ y: ref.target_depth_m, color: COLORS.target, dash: [1, 3], label: `target ${fmt(ref.target_depth_m)} m` }],
      include: [ref.start_depth_m, ref.target_depth_m],
    },
    {
      ...common, key: 'error', title: 'Tracking error', symbol: 'e', unit: 'mm',
      series: runs.map(([k, name]) => ({ label: name, values: col(k, 'error_m', MM), color: SIM_COLORS[k], width: 1.5 })),
      ...err,
    },
    {
      ...common, key: 'velocity', title: 'Velocity', symbol: 'ż', unit: 'm/s',
      series: runs.map(([k, name]) => ({ label: name, values: col(k, 'velocity_m_s'), color: SIM_COLORS[k], width: 1.5 })),
      hlines: [{ y: 0, color: 'rgba(0,0,0,0.25)' }], include: [0],
    },
    {
      ...common, key: 'thrust', title: 'Thrust applied', symbol: 'u', unit: 'N',
      series: runs.map(([k, name]) => ({ label: name, values: col(k, 'thrust_applied_n'), color: SIM_COLORS[k], width: 1.5 })),
      hlines: thr.lines, hbands: thr.bands, include: thr.include,
    },
  ];
}

// One /montecarlo answer: P5..P95 shaded and P50 drawn for depth, error and thrust.
export function monteCarloCharts(mc) {
  const b = mc.bands;
  if (!b || !(b.count >= 2)) return [];
  const x = b.time_s;
  const { vlines } = referenceMarks(mc.reference);
  const band = (q, f = 1) => [
    { label: 'P95', values: scale(q.p95, f), color: SIM_COLORS.bandEdge, width: 0.75 },
    { label: 'P50', values: scale(q.p50, f), color: SIM_COLORS.p50, width: 2 },
    { label: 'P5', values: scale(q.p5, f), color: SIM_COLORS.bandEdge, width: 0.75 },
  ];
  const fills = [{ between: [0, 2], color: SIM_COLORS.band }];
  const ref = mc.reference;
  const bound = mc.worst?.sliding_mode?.error_bound_m;
  const err = boundDecor(bound, false);
  err.hlines[0].label = `bound φ/λ +${fmt(bound * MM)} mm`;
  const thr = limitLines(mc.settings?.actuator, ref.designed_thrust);
  return [
    {
      x, vlines, key: 'depth', title: 'Depth', symbol: 'z', unit: 'm', invert: true, series: band(b.depth_m), fills,
      hlines: [{ y: ref.target_depth_m, color: COLORS.target, dash: [1, 3], label: `target ${fmt(ref.target_depth_m)} m` }],
      include: [ref.start_depth_m, ref.target_depth_m],
    },
    { x, vlines, key: 'error', title: 'Tracking error', symbol: 'e', unit: 'mm', series: band(b.error_m, MM), fills, ...(bound > 0 ? err : boundDecor(0)) },
    {
      x, vlines, key: 'thrust', title: 'Thrust applied', symbol: 'u', unit: 'N', series: band(b.thrust_applied_n), fills,
      hlines: thr.lines, hbands: thr.bands, include: thr.include,
    },
  ];
}
