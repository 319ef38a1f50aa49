"""The REST documents through the Python module: the same answers as the C++ handlers (and so as
POST /api/v1/<name>), refusals raised as ProblemError carrying the problem document."""
import json
import os
import pathlib
import subprocess

import pytest

import heave

ROOT = pathlib.Path(__file__).resolve().parents[2]
REMUS = {"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30}}


def test_plan_is_the_readme_example():
    # README.md "Example": the same request gives the same numbers (the CLI prints this document).
    doc = heave.plan({**REMUS, "target_depth_m": 2, "samples": 3})
    assert doc["plan"]["duration_s"] == 5.948291187992135
    assert doc["plan"]["kind"] == "accelerate_brake"
    assert doc["samples"]["count"] == 3
    assert doc["samples"]["depth_m"][-1] == 2
    assert doc["feasibility"]["hover_thrust_n"] == 7


def test_plan_accepts_json_text_and_bytes_alike():
    request = {**REMUS, "target_depth_m": 7.5, "max_speed_m_s": 0.3, "samples": 0}
    as_dict = heave.plan(request)
    assert heave.plan(json.dumps(request)) == as_dict
    assert heave.plan(json.dumps(request).encode()) == as_dict
    assert as_dict["plan"]["kind"] == "accelerate_cruise_brake"


def test_refusal_raises_the_problem_document():
    with pytest.raises(heave.ProblemError) as e:
        heave.plan({**REMUS, "thrust": {"min_n": 8, "max_n": 30}, "target_depth_m": 2})
    assert e.value.status == 422
    assert e.value.problem["type"] == "urn:heave:problem:invalid-request"
    assert e.value.errors[0]["field"] == "/thrust/min_n"
    assert e.value.errors[0]["code"] == "hover_impossible"


def test_unknown_fields_and_malformed_json_are_refused():
    with pytest.raises(heave.ProblemError) as e:
        heave.plan({**REMUS, "target_depth_m": 2, "max_speed": 1})
    assert e.value.errors[0]["field"] == "/max_speed"
    with pytest.raises(heave.ProblemError) as e:
        heave.plan('{"vehicle": ')
    assert e.value.status == 400


def test_schedule_legs_follow_each_other():
    doc = heave.schedule({**REMUS, "legs": [{"target_depth_m": 5, "dwell_s": 2}, {"target_depth_m": 1, "dwell_s": 0}],
                          "samples": 0})
    legs = doc["schedule"]["legs"]
    assert len(legs) == 2
    assert legs[1]["start_s"] == pytest.approx(legs[0]["plan"]["duration_s"] + 2, rel=1e-15)


SIM = {"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -20, "max_n": 20}, "target_depth_m": 3,
       "actuator": {"min_n": -40, "max_n": 40}, "series_points": 0}


def test_simulate_compare_and_montecarlo_answer_their_documents():
    sim = heave.simulate(SIM)
    assert sim["metrics"]["arrived"] is True
    assert sim["metrics"]["max_error_m"] <= sim["sliding_mode"]["error_bound_m"]
    durations = heave.compare(SIM)["durations"]
    assert durations["time_optimal_s"] < durations["quintic_s"] < durations["filtered_step_s"]
    mc = heave.montecarlo({**SIM, "monte_carlo": {"runs": 8, "seed": 3}})
    assert mc["runs"] == 8
    # Deterministic: the same seed gives the same statistics.
    assert heave.montecarlo({**SIM, "monte_carlo": {"runs": 8, "seed": 3}})["summary"] == mc["summary"]
    assert heave.montecarlo({**SIM, "monte_carlo": {"runs": 8, "seed": 4}})["summary"] != mc["summary"]


CLI = os.environ.get("HEAVE_BINARY")


@pytest.mark.skipif(not CLI, reason="HEAVE_BINARY (build/server/heave) not given")
@pytest.mark.parametrize("name, request_doc", [
    ("plan", {**REMUS, "target_depth_m": 4, "max_speed_m_s": 0.35, "samples": 7}),
    ("schedule", {**REMUS, "legs": [{"target_depth_m": 3, "dwell_s": 1}, {"target_depth_m": 0.5}], "samples": 5}),
    ("simulate", {**SIM, "series_points": 9}),
    ("compare", {**SIM, "series_points": 0}),
    ("montecarlo", {**SIM, "monte_carlo": {"runs": 6, "seed": 11}}),
])
def test_documents_are_the_cli_and_rest_answers(name, request_doc):
    # The CLI answers with the same handlers as POST /api/v1/<name>: the dicts are its documents.
    cli = subprocess.run([CLI, name, "-"], input=json.dumps(request_doc), capture_output=True, text=True, check=True)
    got = getattr(heave, name)(request_doc)
    if name == "montecarlo":  # the number of threads the machine gave the runs, not part of the answer
        got.pop("threads")
        cli_doc = json.loads(cli.stdout)
        cli_doc.pop("threads")
        assert got == cli_doc
    else:
        assert got == json.loads(cli.stdout)


@pytest.mark.skipif(not CLI, reason="HEAVE_BINARY (build/server/heave) not given")
def test_refusals_are_the_cli_problem_documents():
    bad = {**REMUS, "thrust": {"min_n": -30, "max_n": "lots"}, "target_depth_m": -5, "samples": 1}
    cli = subprocess.run([CLI, "plan", "-"], input=json.dumps(bad), capture_output=True, text=True, check=False)
    assert cli.returncode == 2
    with pytest.raises(heave.ProblemError) as e:
        heave.plan(bad)
    assert e.value.problem == json.loads(cli.stderr)
    assert len(e.value.errors) >= 2  # every field at fault, as over HTTP


def test_cost_limits_are_refused_with_the_field():
    with pytest.raises(heave.ProblemError) as e:
        heave.montecarlo({**SIM, "monte_carlo": {"runs": 10**9}})
    assert e.value.errors[0]["field"] == "/monte_carlo/runs"


def test_vehicles_and_openapi():
    ids = [v["id"] for v in heave.vehicles()["vehicles"]]
    assert "remus-like" in ids
    assert heave.openapi()["openapi"].startswith("3.1")


@pytest.mark.parametrize("case", json.loads((ROOT / "tests/data/pathological_plans.json").read_text())["cases"],
                         ids=lambda c: c["name"])
def test_pathological_cases_through_the_documents(case):
    # tests/data/pathological_plans.json: expected minimum times from mpmath (make_pathological.py).
    expect = case["expect"]
    if "error" in expect:
        with pytest.raises(heave.ProblemError) as e:
            heave.plan({**case["request"], "samples": 0})
        # The field at fault (the request reader may name a range before the core's code would).
        assert e.value.errors[0]["field"] == expect["error"]["field"]
        return
    doc = heave.plan({**case["request"], "samples": 0})
    assert doc["plan"]["duration_s"] == pytest.approx(expect["duration_s"], rel=1e-12)
    if "kind" in expect:
        assert doc["plan"]["kind"] == expect["kind"]
