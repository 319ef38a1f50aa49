#!/usr/bin/env python3
"""Writes pathological_plans.json: edge-case plan requests with minimum times computed here, in
Python with mpmath at high precision from the textbook formulas of heave-model.md (sections 4, 5),
independently of the C++ planner. Run it again only to add cases: python3 make_pathological.py
"""
import json
import mpmath as mp

REMUS = {"inertia_kg": 65.979, "drag_kg_per_m": 131.0, "net_buoyancy_n": 7.0}
REMUS_THRUST = {"min_n": -30.0, "max_n": 30.0}


def duration(v, th, z0, v0, ze, vm=None):
    """Minimum time [s] from (z0, v0) to rest at ze; mirrors the case analysis, not the code."""
    a, b, N = (mp.mpf(v[k]) for k in ("inertia_kg", "drag_kg_per_m", "net_buoyancy_n"))
    u1, u2 = mp.mpf(th["min_n"]), mp.mpf(th["max_n"])
    z0, v0, ze = mp.mpf(z0), mp.mpf(v0), mp.mpf(ze)
    vm = None if vm is None else mp.mpf(vm)
    f2, F1 = u2 - N, N - u1

    def forces(s):
        return (f2, F1) if s > 0 else (F1, f2)

    def V(g):
        return mp.sqrt(g / b)

    def k(g):
        return mp.sqrt(b * g) / a

    def approach(gp, gm, D, w0):
        t = mp.mpf(0)
        if vm is not None and w0 > vm:
            t += (mp.atan(w0 / V(gm)) - mp.atan(vm / V(gm))) / k(gm)
            D -= a / (2 * b) * (mp.log(1 + b * w0**2 / gm) - mp.log(1 + b * vm**2 / gm))
            w0 = vm
        if vm is not None and vm < V(gp):
            y1 = a / (2 * b) * mp.log((gp - b * w0**2) / (gp - b * vm**2))
            y3 = a / (2 * b) * mp.log(1 + b * vm**2 / gm)
            if D >= y1 + y3:
                return (t + (mp.atanh(vm / V(gp)) - mp.atanh(w0 / V(gp))) / k(gp) + (D - y1 - y3) / vm
                        + mp.atan(vm / V(gm)) / k(gm))
        L = 2 * b * D / a
        if w0 == 0 and L > 300:  # asymptote of section 4; error O(exp(-L))
            return t + (D / V(gp) + (mp.log(2) + mp.log(gm / (gm + gp)) / 2) / k(gp)
                        + mp.atan(mp.sqrt(gp / gm)) / k(gm))
        with mp.workdps(60 + int(L / 2)):
            E = mp.exp(L)
            S = (gm * E + gp - b * w0**2) / (gp + gm)
            ws = mp.sqrt(gm * (E / S - 1) / b)
            r0, rs = w0 / V(gp), ws / V(gp)
            if r0 < 1:
                ta = (mp.atanh(rs) - mp.atanh(r0)) / k(gp)
            elif r0 > 1:
                ta = (mp.atanh(1 / rs) - mp.atanh(1 / r0)) / k(gp)
            else:
                ta = (a / (2 * b) * mp.log(S)) / V(gp)
            return t + ta + mp.atan(ws / V(gm)) / k(gm)

    if z0 == ze and v0 == 0:
        return mp.mpf(0)
    s = 1 if ze > z0 else -1 if ze < z0 else (1 if v0 > 0 else -1)
    D, w0 = abs(ze - z0), s * v0
    gp, gm = forces(s)
    if w0 < 0:
        t = mp.atan(-w0 / V(gp)) / k(gp)
        y = a / (2 * b) * mp.log(1 + b * w0**2 / gp)
        return t + approach(gp, gm, D + y, mp.mpf(0))
    bd = a / (2 * b) * mp.log(1 + b * w0**2 / gm)
    if bd > D:
        t = mp.atan(w0 / V(gm)) / k(gm)
        gp2, gm2 = forces(-s)
        return t + approach(gp2, gm2, bd - D, mp.mpf(0))
    return approach(gp, gm, D, w0)


def ok(name, vehicle, thrust, target, start=(0.0, 0.0), vm=None, kind=None, phases=None, **extra):
    req = {"vehicle": vehicle, "thrust": thrust, "target_depth_m": target}
    if start != (0.0, 0.0):
        req["start"] = {"depth_m": start[0], "velocity_m_s": start[1]}
    if vm is not None:
        req["max_speed_m_s"] = vm
    req.update(extra)
    expect = {"duration_s": float(mp.nstr(duration(vehicle, thrust, start[0], start[1], target, vm), 20))}
    if kind:
        expect["kind"] = kind
    if phases:
        expect["phases"] = phases
    return {"name": name, "request": req, "expect": expect}


def bad(name, request, field, code):
    return {"name": name, "request": request, "expect": {"error": {"field": field, "code": code}}}


def threshold(vehicle, thrust, vm):
    a, b, N = (mp.mpf(vehicle[k]) for k in ("inertia_kg", "drag_kg_per_m", "net_buoyancy_n"))
    f2, F1 = mp.mpf(thrust["max_n"]) - N, N - mp.mpf(thrust["min_n"])
    vm = mp.mpf(vm)
    return float(a / (2 * b) * (-mp.log(1 - b * vm**2 / f2) + mp.log(1 + b * vm**2 / F1)))


def main():
    mp.mp.dps = 60
    small_auv = {"inertia_kg": 34.0, "drag_kg_per_m": 18.0, "net_buoyancy_n": 2.0}
    work_rov = {"inertia_kg": 3400.0, "drag_kg_per_m": 2600.0, "net_buoyancy_n": -150.0}
    v_down = float(mp.sqrt(mp.mpf(23) / 131))
    cases = [
        ok("micrometre descent", REMUS, REMUS_THRUST, 1e-6, kind="accelerate_brake"),
        ok("micrometre ascent", REMUS, REMUS_THRUST, -1e-6, kind="accelerate_brake"),
        ok("full ocean depth descent", REMUS, REMUS_THRUST, 11000.0, kind="accelerate_brake"),
        ok("full ocean depth ascent", REMUS, REMUS_THRUST, 0.0, start=(11000.0, 0.0)),
        ok("at the target at rest", REMUS, REMUS_THRUST, 5.0, start=(5.0, 0.0), kind="at_target", phases=[]),
        ok("exactly at the Plan I threshold", REMUS, REMUS_THRUST, threshold(REMUS, REMUS_THRUST, 0.3), vm=0.3),
        ok("just beyond the Plan I threshold", REMUS, REMUS_THRUST, threshold(REMUS, REMUS_THRUST, 0.3) * (1 + 1e-9),
           vm=0.3, kind="accelerate_cruise_brake"),
        ok("start at the terminal descent speed", REMUS, REMUS_THRUST, 40.0, start=(0.0, v_down),
           phases=["accelerate", "brake"]),
        ok("start at twice the terminal speed", REMUS, REMUS_THRUST, 40.0, start=(0.0, 2 * v_down)),
        ok("start above the speed limit", REMUS, REMUS_THRUST, 40.0, start=(0.0, 0.4), vm=0.2,
           phases=["slow_down", "cruise", "brake"]),
        ok("start moving away fast", REMUS, REMUS_THRUST, 10.0, start=(0.0, -50.0),
           phases=["stop", "accelerate", "brake"]),
        ok("overshoot unavoidable", REMUS, REMUS_THRUST, 2.0, start=(1.9, 1.2), phases=["stop", "accelerate", "brake"]),
        ok("moving at the target", REMUS, REMUS_THRUST, 3.0, start=(3.0, 0.05)),
        ok("speed limit barely below terminal speed", REMUS, REMUS_THRUST, 100.0, vm=v_down * (1 - 1e-9)),
        ok("20 kg AUV, 1 km", small_auv, {"min_n": -15.0, "max_n": 15.0}, 1000.0),
        ok("2 t work-class ROV, negatively buoyant, 3 km ascent", work_rov, {"min_n": -2000.0, "max_n": 1500.0},
           0.0, start=(3000.0, 0.0)),
        ok("huge length scale, micrometre", {"inertia_kg": 1e5, "drag_kg_per_m": 0.01, "net_buoyancy_n": 0.0},
           {"min_n": -1e6, "max_n": 1e6}, 1e-6),
        ok("tiny length scale, ocean depth", {"inertia_kg": 1.0, "drag_kg_per_m": 1e5, "net_buoyancy_n": 0.0},
           {"min_n": -1.0, "max_n": 1.0}, 11000.0),
        ok("net force at the smallest allowed ratio", REMUS, {"min_n": -30.0, "max_n": 7.0 + 30.0 * 2e-6}, 1.0),
        ok("deepest allowed move", REMUS, REMUS_THRUST, 20000.0, start=(-20000.0, 0.0)),
        # Regressions: after a stop phase the remaining distance was re-derived from depth
        # coordinates, rounded at 11 km to ~2e-12 m: micrometre moves lost six digits.
        ok("regression: micrometre move backing away at 11 km", REMUS, REMUS_THRUST, 11000.000003,
           start=(11000.0, -0.001), phases=["stop", "accelerate", "brake"]),
        ok("regression: micrometre overshoot at 11 km", REMUS, REMUS_THRUST, 11000.0,
           start=(10999.999999, 0.05), phases=["stop", "accelerate", "brake"]),
        bad("hover impossible", {"vehicle": REMUS, "thrust": {"min_n": 8.0, "max_n": 30.0}, "target_depth_m": 1.0},
            "/thrust/min_n", "hover_impossible"),
        bad("thrust bounds inverted", {"vehicle": REMUS, "thrust": {"min_n": 30.0, "max_n": -30.0}, "target_depth_m": 1.0},
            "/thrust/min_n", "thrust_bounds_inverted"),
        bad("negative drag", {"vehicle": dict(REMUS, drag_kg_per_m=-1.0), "thrust": REMUS_THRUST, "target_depth_m": 1.0},
            "/vehicle/drag_kg_per_m", "drag_out_of_range"),
        bad("zero inertia", {"vehicle": dict(REMUS, inertia_kg=0.0), "thrust": REMUS_THRUST, "target_depth_m": 1.0},
            "/vehicle/inertia_kg", "inertia_out_of_range"),
        bad("zero speed limit", {"vehicle": REMUS, "thrust": REMUS_THRUST, "target_depth_m": 1.0, "max_speed_m_s": 0.0},
            "/max_speed_m_s", "speed_limit_out_of_range"),
        bad("deeper than the valid range", {"vehicle": REMUS, "thrust": REMUS_THRUST, "target_depth_m": 20000.5},
            "/target_depth_m", "depth_out_of_range"),
        bad("start faster than the valid range",
            {"vehicle": REMUS, "thrust": REMUS_THRUST, "target_depth_m": 1.0, "start": {"depth_m": 0.0, "velocity_m_s": 51.0}},
            "/start/velocity_m_s", "velocity_out_of_range"),
        bad("net force too small", {"vehicle": REMUS, "thrust": {"min_n": -30.0, "max_n": 7.0 + 1e-6}, "target_depth_m": 1.0},
            "/thrust/max_n", "net_force_too_small"),
        bad("takes longer than the duration limit",
            {"vehicle": REMUS, "thrust": {"min_n": -30.0, "max_n": 7.0 + 1e-4}, "target_depth_m": 20000.0},
            "/target_depth_m", "duration_too_long"),
    ]
    with open("pathological_plans.json", "w") as f:
        json.dump({"about": "Edge-case plan requests; expected minimum times from make_pathological.py (mpmath).",
                   "cases": cases}, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
