// The checks between reading a simulation request and answering it: the core's validate() with the cost
// bounds of limits.hpp (messages with the request's own cost), and the refusal of a result that is not
// finite.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "heave/api/limits.hpp"
#include "heave/api/simulation_codec.hpp"

namespace heave::api {
namespace {

// A count for a message: 3 significant digits, "3.2e8" rather than "3.2e+08".
std::string count_text(double v, int digits = 3) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s(buf);
  if (const auto e = s.find("e+"); e != std::string::npos) s.erase(e + 1, s[e + 2] == '0' ? 2 : 1);
  return s;
}

// Digits enough that a need just over its limit does not read as equal to it ("2.001e7", not "2e7").
int digits_apart(double need, double limit) {
  int d = 3;
  while (d < 17 && count_text(need, d) == count_text(limit, d)) ++d;
  return d;
}

}  // namespace

double step_weight(const SimulationConfig& c) {
  const int sinusoids = (c.disturbance.sine.amplitude != 0 ? 1 : 0) +
                        (c.disturbance.random.rms != 0 ? c.disturbance.random.components : 0);
  return 1.0 + kSinusoidStepCost * sinusoids;
}

double weighted_steps(const SimulationConfig& c, const Reference& ref) {
  return static_cast<double>(grid(ref, c).plant_steps) * step_weight(c);
}

FieldError cost_error(const SimulationRequest& req, const Reference& ref, std::int64_t runs, std::int64_t limit,
                      const std::string& run) {
  const SimulationConfig& c = req.config;
  const SimulationGrid g = grid(ref, c);
  const double weight = step_weight(c);
  const double total = static_cast<double>(g.plant_steps) * weight * static_cast<double>(runs);
  std::string why = "horizon " + format_number(g.horizon) + " s";
  if (!req.form.horizon) {
    why += ": the reference's " + format_number(ref.duration()) + " s plus settle_time_s " + format_number(c.settle_time) + " s";
  }
  why += " / plant step " + format_number(g.plant_step) + " s";
  if (weight != 1.0) {
    why += ", each step weighted x" + format_number(weight) + " for the disturbance's " +
           format_number((weight - 1.0) / kSinusoidStepCost) + " sinusoids";
  }
  std::string text = run.empty() ? "this request" : run;
  const int digits = digits_apart(total, static_cast<double>(limit));
  if (runs > 1) {
    text += " needs " + count_text(total, digits) + " plant steps (runs x horizon / plant step: " + std::to_string(runs) +
            " runs x " + count_text(static_cast<double>(g.plant_steps)) + " steps, " + why + "); the limit is " +
            count_text(static_cast<double>(limit)) + ": fewer runs, a shorter horizon, a longer plant_step_s or "
            "fewer random components";
    return {"/monte_carlo/runs", text, ReturnCode::MonteCarloTooExpensive};
  }
  text += " needs " + count_text(total, digits) + " plant steps (" + why + "); the limit is " +
          count_text(static_cast<double>(limit)) + " per simulation: a shorter horizon, a longer plant_step_s, a "
          "lower controller_rate_hz or fewer random components";
  return {req.form.horizon ? "/simulation/horizon_s" : "/simulation/plant_step_s", text,
          ReturnCode::TooManyPlantSteps};
}

std::optional<FieldError> check_run(const SimulationRequest& req, const Reference& ref, const std::string& run) {
  if (const ConfigCheck k = validate(ref, req.config); !k.ok()) {
    FieldError e = k.code == ReturnCode::TooManyPlantSteps
                       ? cost_error(req, ref, 1, kSimulationLimits.max_plant_steps, run)
                       : config_error(k.field, k.code, req, ref);
    if (!run.empty() && k.code != ReturnCode::TooManyPlantSteps) e.message = run + ": " + e.message;
    return e;
  }
  if (weighted_steps(req.config, ref) > static_cast<double>(kMaxPlantStepsPerRun)) {
    return cost_error(req, ref, 1, kMaxPlantStepsPerRun, run);
  }
  return std::nullopt;
}

FieldError diverged_error(const SimulationRequest& req) {
  const SimulationConfig& c = req.config;
  const HeaveModel& p = c.plant;
  const double force = std::max(std::abs(c.actuator.max - p.net_buoyancy), std::abs(c.actuator.min - p.net_buoyancy)) +
                       DisturbanceModel(c.disturbance).bound();
  const double speed = std::sqrt(force / p.drag);  // terminal speed under the largest net force
  const double rate = p.drag * speed / p.inertia;  // the drag's linearised rate there [1/s]
  return {"/simulation/plant_step_s",
          "the simulation diverged (its state became non-finite): drag over inertia b v/a reaches " +
              format_number(rate) + " 1/s at the terminal speed " + format_number(speed) +
              " m/s under the actuator's largest net force, and the explicit integration needs plant_step_s well "
              "below 1.4 a/(b v) = " + format_number(1.4 / rate) + " s (the observer's prediction likewise needs "
              "the controller period below it): shorten plant_step_s, raise controller_rate_hz, or choose another "
              "estimator",
          InputCode::SimulationDiverged};
}

}  // namespace heave::api
