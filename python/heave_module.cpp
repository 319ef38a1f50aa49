// heave's Python module (pybind11). Two layers:
//   - the REST documents: _handle(endpoint, body) calls the same api handler as the CLI and
//     POST /api/v1/<endpoint>, and answers (status, content type, body); heave/__init__.py turns
//     that into dicts and raises ProblemError with the problem document;
//   - typed classes over the core: HeaveModel, ThrustLimits, Constraints, State, Sample, Phase, Plan,
//     TimeOptimalPlanner, OnlinePlanner; a refused plan raises PlanningError (heave/__init__.py) with
//     the ReturnCode's name and message.
// Samples of a plan come as numpy arrays (Plan.samples, Plan.at_times) when numpy can be imported, as
// lists of floats otherwise (numpy is optional: the module itself needs only pybind11).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "heave/api/handlers.hpp"
#include "heave/limits.hpp"
#include "heave/online_planner.hpp"
#include "heave/planner.hpp"
#include "heave/presets.hpp"
#include "heave/result.hpp"

namespace py = pybind11;
using namespace heave;

namespace {

// The Python exception class PlanningError, set by heave/__init__.py through _set_planning_error.
py::object& planning_error() {
  static py::object* error = new py::object();  // never destroyed: lives until the interpreter exits
  return *error;
}

[[noreturn]] void raise(ReturnCode code) {
  py::object cls = planning_error();
  if (!cls) throw std::runtime_error(message(code));
  py::object e = cls(std::string(name(code)), message(code));
  PyErr_SetObject(cls.ptr(), e.ptr());
  throw py::error_already_set();
}

py::tuple handle(std::string_view endpoint, std::string_view body) {
  api::Response r;
  {
    py::gil_scoped_release release;  // a Monte-Carlo request runs for a while on its own threads
    if (endpoint == "plan")
      r = api::handle_plan(body);
    else if (endpoint == "schedule")
      r = api::handle_schedule(body);
    else if (endpoint == "simulate")
      r = api::handle_simulate(body);
    else if (endpoint == "compare")
      r = api::handle_compare(body);
    else if (endpoint == "montecarlo")
      r = api::handle_montecarlo(body);
    else if (endpoint == "vehicles")
      r = api::handle_vehicles();
    else
      r = {0, "", ""};
  }
  if (r.status == 0) throw py::value_error("unknown endpoint " + std::string(endpoint));
  return py::make_tuple(r.status, r.content_type, py::bytes(r.body));
}

// Whether numpy can be imported (asked once, at the first columns answered).
bool have_numpy() {
  static const bool have = [] {
    try {
      py::module_::import("numpy");
      return true;
    } catch (const py::error_already_set&) {
      PyErr_Clear();
      return false;
    }
  }();
  return have;
}

// One column: a numpy array of float64 when numpy is there, a list of floats otherwise.
py::object column(const std::vector<double>& values) {
  if (have_numpy()) {
    py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
    std::copy(values.begin(), values.end(), a.mutable_data());
    return std::move(a);
  }
  return py::cast(values);
}

// The plan at each of `times` [s], as columns named as the API's samples.
py::dict columns(const Plan& plan, const std::vector<double>& times) {
  std::vector<Sample> samples(times.size());
  plan.sample(times, samples);
  std::vector<double> z(times.size()), v(times.size()), a(times.size()), u(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    z[i] = samples[i].depth;
    v[i] = samples[i].velocity;
    a[i] = samples[i].acceleration;
    u[i] = samples[i].thrust;
  }
  py::dict d;
  d["time_s"] = column(times);
  d["depth_m"] = column(z);
  d["velocity_m_s"] = column(v);
  d["acceleration_m_s2"] = column(a);
  d["thrust_n"] = column(u);
  return d;
}

// Times from any iterable of numbers (a numpy array, a list); each must be finite.
std::vector<double> times_of(const py::iterable& times) {
  std::vector<double> out;
  for (const py::handle t : times) {
    const double x = py::cast<double>(t);
    if (!std::isfinite(x))
      throw py::value_error("times_s must be finite (got " + py::repr(t).cast<std::string>() + ")");
    out.push_back(x);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_heave, m) {
  m.doc() = "heave's C++ core and REST handlers (use the package `heave`, not this module)";
  m.def("_handle", &handle, py::arg("endpoint"), py::arg("body"));
  m.def("_set_planning_error", [](py::object cls) { planning_error() = std::move(cls); });
  m.def("_openapi", [] { return std::string(api::openapi_document()); });

  py::enum_<ReturnCode> rc(m, "ReturnCode");
  for (int i = 0; i <= static_cast<int>(kLastReturnCode); ++i) {
    const auto c = static_cast<ReturnCode>(i);
    rc.value(std::string(name(c)).c_str(), c);
  }
  m.def(
      "message", [](ReturnCode c) { return message(c); }, "A sentence saying what the code means");

  py::class_<HeaveModel>(m, "HeaveModel", "a z'' + b z'|z'| + N = u: inertia a [kg], drag b [kg/m], net buoyancy N [N]")
      .def(py::init([](double a, double b, double n) {
             return HeaveModel{a, b, n};
           }),
           py::arg("inertia_kg"), py::arg("drag_kg_per_m"), py::arg("net_buoyancy_n"))
      .def_static(
          "preset",
          [](const std::string& id) {
            const VehiclePreset* p = find_preset(id);
            if (!p) throw py::key_error("unknown vehicle preset " + id);
            return p->model();
          },
          py::arg("id"))
      .def_readwrite("inertia_kg", &HeaveModel::inertia)
      .def_readwrite("drag_kg_per_m", &HeaveModel::drag)
      .def_readwrite("net_buoyancy_n", &HeaveModel::net_buoyancy)
      .def("__repr__", [](const HeaveModel& h) {
        return "HeaveModel(inertia_kg=" + py::repr(py::float_(h.inertia)).cast<std::string>() +
               ", drag_kg_per_m=" + py::repr(py::float_(h.drag)).cast<std::string>() +
               ", net_buoyancy_n=" + py::repr(py::float_(h.net_buoyancy)).cast<std::string>() + ")";
      });

  py::class_<ThrustLimits>(m, "ThrustLimits", "designed thrust bounds u1 <= u <= u2 [N]")
      .def(py::init([](double lo, double hi) {
             return ThrustLimits{lo, hi};
           }),
           py::arg("min_n"), py::arg("max_n"))
      .def_readwrite("min_n", &ThrustLimits::min)
      .def_readwrite("max_n", &ThrustLimits::max);

  py::class_<Constraints>(m, "Constraints")
      .def(py::init([](ThrustLimits t, double v) {
             return Constraints{t, v};
           }),
           py::arg("thrust"), py::arg("max_speed_m_s") = kInfinity)
      .def_readwrite("thrust", &Constraints::thrust)
      .def_readwrite("max_speed_m_s", &Constraints::max_speed);

  py::class_<State>(m, "State", "depth [m] (positive down) and velocity [m/s]")
      .def(py::init([](double z, double v) {
             return State{z, v};
           }),
           py::arg("depth_m") = 0.0, py::arg("velocity_m_s") = 0.0)
      .def_readwrite("depth_m", &State::depth)
      .def_readwrite("velocity_m_s", &State::velocity);

  py::class_<Sample>(m, "Sample", "the planned state at one instant with its feedforward thrust")
      .def_readonly("time_s", &Sample::time)
      .def_readonly("depth_m", &Sample::depth)
      .def_readonly("velocity_m_s", &Sample::velocity)
      .def_readonly("acceleration_m_s2", &Sample::acceleration)
      .def_readonly("thrust_n", &Sample::thrust);

  py::class_<Phase>(m, "Phase")
      .def_property_readonly("kind", [](const Phase& p) { return std::string(name(p.kind)); })
      .def_readonly("start_s", &Phase::start_time)
      .def_readonly("end_s", &Phase::end_time)
      .def_readonly("thrust_n", &Phase::thrust)
      .def_readonly("start", &Phase::start)
      .def_readonly("end", &Phase::end);

  py::class_<Plan>(m, "Plan", "a time-optimal depth change, evaluated in closed form at any time")
      .def_property_readonly("duration_s", &Plan::duration)
      .def_property_readonly("kind", [](const Plan& p) { return std::string(name(p.kind())); })
      .def_property_readonly("phases",
                             [](const Plan& p) { return std::vector<Phase>(p.phases().begin(), p.phases().end()); })
      .def_property_readonly(
          "switch_times_s",
          [](const Plan& p) { return std::vector<double>(p.switch_times().begin(), p.switch_times().end()); })
      .def_property_readonly("start", &Plan::start)
      .def_property_readonly("target_depth_m", &Plan::target_depth)
      .def_property_readonly("peak_speed_m_s", &Plan::peak_speed)
      .def("at", &Plan::at, py::arg("time_s"), "the planned state at time_s (hover at the target after the end)")
      .def(
          "at_times", [](const Plan& p, const py::iterable& times) { return columns(p, times_of(times)); },
          py::arg("times_s"),
          "the plan at each time of an array or list: a dict of columns (numpy arrays when numpy is there)")
      .def(
          "samples",
          [](const Plan& p, int count) {
            if (count < 1) throw py::value_error("count must be at least 1");
            // As the API's samples (plan_codec_samples.hpp): one sample for a plan of no duration.
            const int n = p.duration() > 0 ? count : 1;
            std::vector<double> t(static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i) t[i] = n == 1 ? 0.0 : i + 1 == n ? p.duration() : p.duration() * i / (n - 1);
            return columns(p, t);
          },
          py::arg("count") = 200,
          "count uniform samples from 0 to the arrival inclusive (as the API's samples): a dict of columns");

  py::class_<TimeOptimalPlanner>(m, "TimeOptimalPlanner")
      .def(py::init([](const HeaveModel& model, const Constraints& c) {
             TimeOptimalPlanner p(model, c);
             if (p.status() != ReturnCode::Ok) raise(p.status());
             return p;
           }),
           py::arg("model"), py::arg("constraints"))
      .def(
          "plan",
          [](const TimeOptimalPlanner& p, const State& start, double target) {
            PlanResult r = p.plan(start, target);
            if (!r.ok()) raise(r.code);
            return r.plan;
          },
          py::arg("start"), py::arg("target_depth_m"), "the minimum-time plan to rest at target_depth_m")
      .def(
          "plan_arrive_by",
          [](const TimeOptimalPlanner& p, const State& start, double target, double deadline) {
            PlanResult r = p.plan_arrive_by(start, target, deadline);
            if (!r.ok()) raise(r.code);
            return r.plan;
          },
          py::arg("start"), py::arg("target_depth_m"), py::arg("arrive_by_s"));

  py::class_<OnlinePlanner::Output>(m, "OnlineOutput")
      .def_property_readonly("code", [](const OnlinePlanner::Output& o) { return o.code; })
      .def_property_readonly("ok", [](const OnlinePlanner::Output& o) { return o.ok(); })
      .def_readonly("setpoint", &OnlinePlanner::Output::setpoint)
      .def_readonly("current", &OnlinePlanner::Output::current)
      .def_readonly("replanned", &OnlinePlanner::Output::replanned)
      .def_readonly("time_to_go_s", &OnlinePlanner::Output::time_to_go);

  py::class_<OnlinePlanner>(m, "OnlinePlanner", "the time-optimal planner inside a control loop (online_planner.hpp)")
      .def(py::init([](const HeaveModel& model, const Constraints& c, double period, const std::string& from) {
             OnlinePlanner::Config config{period, OnlinePlanner::ReplanFrom::Measured};
             if (from == "setpoint")
               config.replan_from = OnlinePlanner::ReplanFrom::SetPoint;
             else if (from != "measured")
               throw py::value_error("replan_from must be 'measured' or 'setpoint'");
             OnlinePlanner p(model, c, config);
             if (p.status() != ReturnCode::Ok) raise(p.status());
             return p;
           }),
           py::arg("model"), py::arg("constraints"), py::arg("period_s") = 1e-3, py::arg("replan_from") = "measured")
      .def("update", &OnlinePlanner::update, py::arg("measured"), py::arg("target_depth_m"),
           "one tick: the set-point for the next tick (a refused target keeps the old plan; see .code)")
      .def(
          "set_constraints",
          [](OnlinePlanner& p, const Constraints& c) {
            const ReturnCode code = p.set_constraints(c);
            if (code != ReturnCode::Ok) raise(code);
          },
          py::arg("constraints"))
      .def("reset", &OnlinePlanner::reset)
      .def_property_readonly("plan", &OnlinePlanner::plan)
      .def_property_readonly("tick", &OnlinePlanner::tick);
}
