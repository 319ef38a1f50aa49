// A plan drawn exactly: the API's uniform samples plus the instants where the thrust switches (every
// phase's start and end, and a dwell's end), each as two points, the value just before and just
// after, so that a phase shorter than the sample spacing is still drawn, the thrust is the step
// function it is and the acceleration jumps where it does. The phases give the depth, velocity and
// thrust at their ends exactly; the acceleration there follows from the model,
//   a z'' = u - N - b z'|z'|,
// with N the hover thrust, b = (net descent force) / (descent terminal speed)^2 (at the terminal
// speed drag balances the net force) and a = (length scale a/b) * b, all from the feasibility report.
// Between the instants the curves are the API's samples (linear between them, as before).

// r: the normalised result (results.js): phases with absolute times, legs, feasibility, samples.
export function exactSamples(r) {
  const s = r.samples;
  if (!s || !(s.count >= 2)) return s;
  const f = r.feasibility;
  const hover = f.hover_thrust_n;
  const b = f.descent.net_force_n / f.descent.terminal_speed_m_s ** 2;
  const a = f.length_scale_m * b;
  const accel = (u, v) => (Number.isFinite(a) && a > 0 ? (u - hover - b * v * Math.abs(v)) / a : NaN);

  // instant t -> { before: {z, v, u}, after: {z, v, u} }: the phase that ends there gives `before`,
  // the one that starts there `after`; with no phase after it, the vehicle holds (v = 0, u = N).
  const events = new Map();
  const at = (t) => {
    if (!events.has(t)) events.set(t, {});
    return events.get(t);
  };
  for (const p of r.phases) {
    at(p.start_s).after = { z: p.start_depth_m, v: p.start_velocity_m_s, u: p.thrust_n };
    at(p.end_s).before = { z: p.end_depth_m, v: p.end_velocity_m_s, u: p.thrust_n };
  }
  for (const l of r.legs) {
    if (l.dwell > 0) {
      const hold = { z: l.target, v: 0, u: hover };
      at(l.arrival).after ??= hold;
      at(l.end).before ??= hold;
    }
  }
  const times = [...events.keys()].sort((x, y) => x - y);
  const out = { time_s: [], depth_m: [], velocity_m_s: [], acceleration_m_s2: [], thrust_n: [] };
  const push = (t, z, v, u, acc) => {
    out.time_s.push(t);
    out.depth_m.push(z);
    out.velocity_m_s.push(v);
    out.thrust_n.push(u);
    out.acceleration_m_s2.push(acc);
  };
  const pushState = (t, st) => push(t, st.z, st.v, st.u, st.v === 0 && st.u === hover ? 0 : accel(st.u, st.v));
  const close = (x, y) => Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(y));
  let k = 0;
  for (let i = 0; i < s.count; i++) {
    const t = s.time_s[i];
    while (k < times.length && times[k] < t && !close(times[k], t)) pushEvent(times[k++]);
    if (k < times.length && close(times[k], t)) continue; // an instant replaces the sample at it
    push(t, s.depth_m[i], s.velocity_m_s[i], s.thrust_n[i], s.acceleration_m_s2[i]);
  }
  while (k < times.length) pushEvent(times[k++]);
  out.count = out.time_s.length;
  return out;

  function pushEvent(t) {
    const e = events.get(t);
    const before = e.before ?? e.after;
    const after = e.after ?? { z: before.z, v: 0, u: hover }; // the end: holding at the target
    pushState(t, before);
    pushState(t, after);
  }
}
