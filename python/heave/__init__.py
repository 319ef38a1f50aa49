"""heave in Python: the REST documents as functions, and typed classes over the C++ core.

Documents (the same fields, defaults, limits and errors as POST /api/v1/<name>):

    >>> import heave
    >>> heave.plan({"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30},
    ...             "target_depth_m": 2})["plan"]["duration_s"]
    5.948291187992135

A refused request raises ProblemError; its ``problem`` is the problem document (RFC 9457) the API
answers, with ``errors[i]["field"]`` a JSON pointer into the request.

Typed classes (heave.HeaveModel, Constraints, State, TimeOptimalPlanner, Plan, OnlinePlanner): a refused
plan raises PlanningError, whose ``code`` is the ReturnCode's name (e.g. "hover_impossible").
Plan.samples(n) and Plan.at_times(times) answer columns as numpy arrays (lists of floats without numpy).
"""
import json as _json

from . import _heave
from ._heave import (  # noqa: F401  (re-exported)
    Constraints,
    HeaveModel,
    OnlineOutput,
    OnlinePlanner,
    Phase,
    Plan,
    ReturnCode,
    Sample,
    State,
    ThrustLimits,
    TimeOptimalPlanner,
    message,
)

__all__ = [
    "plan", "schedule", "simulate", "compare", "montecarlo", "vehicles", "openapi",
    "ProblemError", "PlanningError", "HeaveModel", "ThrustLimits", "Constraints", "State", "Sample",
    "Phase", "Plan", "TimeOptimalPlanner", "OnlinePlanner", "OnlineOutput", "ReturnCode", "message",
]


class ProblemError(ValueError):
    """A request the API refuses: ``status`` (HTTP status), ``problem`` (the problem document)."""

    def __init__(self, status, problem):
        self.status = status
        self.problem = problem
        super().__init__(problem.get("detail") or problem.get("title") or str(problem))

    @property
    def errors(self):
        """The problem's field errors: [{"field": JSON pointer, "message": ..., "code": ...}]."""
        return self.problem.get("errors", [])


class PlanningError(ValueError):
    """The core refused a plan: ``code`` is the ReturnCode's name, the message says why."""

    def __init__(self, code, text):
        self.code = code
        super().__init__(text)


_heave._set_planning_error(PlanningError)


def _call(endpoint, request):
    if isinstance(request, (bytes, bytearray)):
        body = bytes(request)
    elif isinstance(request, str):
        body = request.encode()
    else:
        body = _json.dumps(request, allow_nan=True).encode()
    status, _content_type, answer = _heave._handle(endpoint, body)
    doc = _json.loads(answer)
    if status != 200:
        raise ProblemError(status, doc)
    return doc


def plan(request):
    """POST /api/v1/plan: the time-optimal plan of a depth change (request and answer as dicts)."""
    return _call("plan", request)


def schedule(request):
    """POST /api/v1/schedule: a multi-leg schedule with dwells."""
    return _call("schedule", request)


def simulate(request):
    """POST /api/v1/simulate: one closed-loop run of the tracking controller."""
    return _call("simulate", request)


def compare(request):
    """POST /api/v1/compare: time-optimal, quintic and filtered-step references flown by one loop."""
    return _call("compare", request)


def montecarlo(request):
    """POST /api/v1/montecarlo: runs over uncertain vehicles, with statistics and the worst run."""
    return _call("montecarlo", request)


def vehicles():
    """GET /api/v1/vehicles: the vehicle presets."""
    status, _content_type, answer = _heave._handle("vehicles", b"")
    return _json.loads(answer)


def openapi():
    """GET /api/v1/openapi.json: the OpenAPI 3.1 document of these requests and answers."""
    return _json.loads(_heave._openapi())
