"""The typed classes: the planner and the online planner from Python, checked against an independent
RK4 integration of the plant written here (plain Python), against the documents, and against the
pathological cases' high-precision minimum times (tests/data/pathological_plans.json)."""
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

import heave

ROOT = pathlib.Path(__file__).resolve().parents[2]
REMUS = heave.HeaveModel.preset("remus-like")  # a = 65.979 kg, b = 131 kg/m, N = 7 N


def rk4(model, z, v, u, h):
    def acc(w):
        return (u - model.net_buoyancy_n - model.drag_kg_per_m * w * abs(w)) / model.inertia_kg

    k1 = acc(v)
    v2 = v + 0.5 * h * k1
    k2 = acc(v2)
    v3 = v + 0.5 * h * k2
    k3 = acc(v3)
    v4 = v + h * k3
    k4 = acc(v4)
    return z + h / 6 * (v + 2 * v2 + 2 * v3 + v4), v + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def planner(max_speed=math.inf):
    return heave.TimeOptimalPlanner(REMUS, heave.Constraints(heave.ThrustLimits(-30, 30), max_speed))


def test_model_and_presets():
    assert REMUS.inertia_kg == pytest.approx(30.479 + 35.5)
    assert REMUS.net_buoyancy_n == pytest.approx(7.0)
    with pytest.raises(KeyError):
        heave.HeaveModel.preset("no-such-vehicle")


def test_plan_matches_the_document_and_replays_on_the_plant():
    plan = planner().plan(heave.State(0, 0), 2.0)
    doc = heave.plan({"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30},
                      "target_depth_m": 2, "samples": 0})
    assert plan.duration_s == doc["plan"]["duration_s"]
    assert plan.kind == doc["plan"]["kind"] == "accelerate_brake"
    assert [p.kind for p in plan.phases] == [p["kind"] for p in doc["plan"]["phases"]]
    # Replaying the phase thrusts on an RK4 plant lands at rest at the target.
    z, v = 0.0, 0.0
    for phase in plan.phases:
        n = 4000
        h = (phase.end_s - phase.start_s) / n
        for _ in range(n):
            z, v = rk4(REMUS, z, v, phase.thrust_n, h)
    assert z == pytest.approx(2.0, abs=1e-9)
    assert v == pytest.approx(0.0, abs=1e-9)


def test_samples_are_numpy_columns():
    np = pytest.importorskip("numpy")
    plan = planner(0.3).plan(heave.State(1.0, 0.0), 8.0)
    s = plan.samples(101)
    assert isinstance(s["depth_m"], np.ndarray) and s["depth_m"].shape == (101,)
    assert s["time_s"][0] == 0 and s["time_s"][-1] == plan.duration_s
    assert s["depth_m"][-1] == 8.0
    assert np.all(np.abs(s["velocity_m_s"]) <= 0.3 + 1e-12)
    # The thrust the model needs for the sampled motion is the feedforward column.
    needed = (REMUS.inertia_kg * s["acceleration_m_s2"]
              + REMUS.drag_kg_per_m * s["velocity_m_s"] * np.abs(s["velocity_m_s"]) + REMUS.net_buoyancy_n)
    assert np.allclose(needed, s["thrust_n"], atol=1e-9)
    t = np.array([0.5, 1.5, 100.0])
    at = plan.at_times(t)
    assert at["depth_m"][1] == plan.at(1.5).depth_m
    assert at["depth_m"][2] == 8.0  # hovering after the arrival
    assert at["thrust_n"][2] == REMUS.net_buoyancy_n
    # The samples are the document's: same times, same values.
    doc = heave.plan({"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30},
                      "max_speed_m_s": 0.3, "start": {"depth_m": 1, "velocity_m_s": 0}, "target_depth_m": 8,
                      "samples": 101})["samples"]
    for key in ("time_s", "depth_m", "velocity_m_s", "acceleration_m_s2", "thrust_n"):
        assert s[key].tolist() == doc[key], key
    with pytest.raises(ValueError):
        plan.at_times([0.0, math.nan])
    with pytest.raises(ValueError):
        plan.samples(0)


def test_without_numpy_the_columns_are_lists():
    # numpy is optional: with its import blocked the same columns come as lists of floats.
    code = (
        "import sys; sys.modules['numpy'] = None\n"
        "import heave\n"
        "p = heave.TimeOptimalPlanner(heave.HeaveModel.preset('remus-like'),"
        " heave.Constraints(heave.ThrustLimits(-30, 30))).plan(heave.State(0, 0), 2.0)\n"
        "s = p.samples(3)\n"
        "assert type(s['depth_m']) is list and s['depth_m'][-1] == 2.0, s\n"
        "assert p.at_times([1.0])['time_s'] == [1.0]\n"
        "print('lists')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=os.environ, check=False)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "lists"


def test_refusals_raise_planning_error_with_the_code():
    with pytest.raises(heave.PlanningError) as e:
        heave.TimeOptimalPlanner(REMUS, heave.Constraints(heave.ThrustLimits(8, 30)))
    assert e.value.code == "hover_impossible"
    with pytest.raises(heave.PlanningError) as e:
        planner().plan(heave.State(0, 0), 1e9)
    assert e.value.code == "depth_out_of_range"
    with pytest.raises(heave.PlanningError) as e:
        planner().plan(heave.State(0, 0), math.nan)
    assert e.value.code == "non_finite_input"
    with pytest.raises(heave.PlanningError) as e:
        planner().plan_arrive_by(heave.State(0, 0), 10.0, 1.0)
    assert e.value.code == "deadline_too_short"
    assert "minimum time" in str(e.value) or "deadline" in str(e.value)


def test_arrive_by_finds_a_slower_plan():
    fastest = planner().plan(heave.State(0, 0), 10.0)
    slower = planner().plan_arrive_by(heave.State(0, 0), 10.0, fastest.duration_s * 1.5)
    assert slower.duration_s == pytest.approx(fastest.duration_s * 1.5, rel=1e-9)
    assert slower.kind == "accelerate_cruise_brake"


@pytest.mark.parametrize("case", json.loads((ROOT / "tests/data/pathological_plans.json").read_text())["cases"],
                         ids=lambda c: c["name"])
def test_pathological_cases_through_the_typed_planner(case):
    req = case["request"]
    v = req["vehicle"]
    if "inertia_kg" not in v:
        pytest.skip("physical parameters: covered by the document test")
    model = heave.HeaveModel(v["inertia_kg"], v["drag_kg_per_m"], v["net_buoyancy_n"])
    constraints = heave.Constraints(heave.ThrustLimits(req["thrust"]["min_n"], req["thrust"]["max_n"]),
                                    req.get("max_speed_m_s", math.inf))
    start = heave.State(req.get("start", {}).get("depth_m", 0.0), req.get("start", {}).get("velocity_m_s", 0.0))
    expect = case["expect"]
    if "error" in expect:
        with pytest.raises(heave.PlanningError) as e:
            heave.TimeOptimalPlanner(model, constraints).plan(start, req["target_depth_m"])
        assert e.value.code == expect["error"]["code"]
        return
    plan = heave.TimeOptimalPlanner(model, constraints).plan(start, req["target_depth_m"])
    assert plan.duration_s == pytest.approx(expect["duration_s"], rel=1e-12)
    if "kind" in expect:
        assert plan.kind == expect["kind"]
    if "phases" in expect:
        assert [p.kind for p in plan.phases] == expect["phases"]
    # The plan ends at rest at its target, whatever the case.
    end = plan.at(plan.duration_s)
    assert end.depth_m == req["target_depth_m"] and end.velocity_m_s == 0.0


def test_online_planner_closed_loop_with_target_jumps():
    # A 1 kHz loop: feedforward + PD on the set-point, RK4 plant; the target jumps at 0, 6 and 11 s.
    period = 1e-3
    online = heave.OnlinePlanner(REMUS, heave.Constraints(heave.ThrustLimits(-30, 30), 0.4), period)
    kp, kd = REMUS.inertia_kg * 64, REMUS.inertia_kg * 16
    z, v = 0.0, 0.0
    replans = []
    for k in range(20000):
        t = k * period
        target = 3.0 if t < 6 else 1.0 if t < 11 else 4.0
        out = online.update(heave.State(z, v), target)
        assert out.ok
        if out.replanned:
            replans.append((t, out.time_to_go_s + period))
        c = out.current
        u = max(-40.0, min(40.0, c.thrust_n + kp * (c.depth_m - z) + kd * (c.velocity_m_s - v)))
        z, v = rk4(REMUS, z, v, u, period)
    assert [round(t, 6) for t, _ in replans] == [0.0, 6.0, 11.0]
    # The last move arrives when the closed form from the state at 11 s says.
    assert replans[-1][1] == pytest.approx(online.plan.duration_s, rel=1e-15)
    assert z == pytest.approx(4.0, abs=1e-4)
    assert abs(v) < 1e-4


def test_online_planner_refusals():
    online = heave.OnlinePlanner(REMUS, heave.Constraints(heave.ThrustLimits(-30, 30)))
    assert online.update(heave.State(0, 0), 2.0).ok
    out = online.update(heave.State(0, 0), math.nan)
    assert not out.ok and out.code == heave.ReturnCode.non_finite_input
    assert online.plan.target_depth_m == 2.0
    with pytest.raises(heave.PlanningError):
        online.set_constraints(heave.Constraints(heave.ThrustLimits(30, -30)))
    with pytest.raises(heave.PlanningError):
        heave.OnlinePlanner(REMUS, heave.Constraints(heave.ThrustLimits(-30, 30)), 0.0)
    with pytest.raises(ValueError):
        heave.OnlinePlanner(REMUS, heave.Constraints(heave.ThrustLimits(-30, 30)), 1e-3, "sometimes")
