// Prints the measured tables of docs/simulation.md (Markdown), so that they can be regenerated:
//     build/bench/heave_simulation_figures
// Everything here is deterministic; only the benchmark figures of the document come from
// heave_bench_simulation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "heave/monte_carlo.hpp"
#include "heave/planner.hpp"
#include "heave/simulation.hpp"
#include "section6.hpp"

namespace {

using namespace heave;

const HeaveModel& kRemus = test::kRemusModel;
const HeaveModel kGeneric{150.0, 120.0, 10.0};
HeaveModel corner(int c, double f) { return test::corner(kRemus, c, f); }

SimulationConfig section6(const HeaveModel& truth, double lambda, double phi) {
  return test::section6_config(truth, lambda, phi);
}

void durations(const char* title, const HeaveModel& m, const ThrustLimits& t) {
  std::printf("\n%s, u in [%g, %g] N, filtered step arriving at a 1 cm band:\n\n", title, t.min, t.max);
  std::printf("| depth change | time-optimal [s] | quintic [s] | longer by | filtered step [s] | longer by |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (double d : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
    const BaselineComparison b = compare_baselines(m, t, 0.0, d, 0.01);
    std::printf("| %g m | %.4f | %.4f | %.1f %% | %.4f | %.1f %% |\n", d, b.time_optimal, b.quintic,
                100 * b.quintic_excess(), b.filtered_step, 100 * b.filtered_step_excess());
  }
}

void tracking(double design) {
  std::printf("\nDesigned at +-%g N inside the +-40 N actuator, lambda = 2/s, phi = 0.01 m/s, worst of the 8 "
              "corners of +-30 %%:\n\n", design);
  std::printf("| dive | reference | its duration [s] | worst arrival [s] | worst max abs(e) [mm] | worst "
              "overshoot [mm] | guarantee applies | max integral u^2 [kN^2 s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (double depth : {2.0, 10.0}) {
    TrackingComparison worst;
    double arrival[3] = {0, 0, 0}, error[3] = {0, 0, 0}, over[3] = {0, 0, 0}, energy[3] = {0, 0, 0};
    int held[3] = {0, 0, 0};
    for (int k = 0; k < 8; ++k) {
      const TrackingComparison t = compare_tracking({-design, design}, 0.0, depth, section6(corner(k, 0.3), 2.0, 0.01));
      const SimulationResult* r[3] = {&t.time_optimal, &t.quintic, &t.filtered_step};
      for (int i = 0; i < 3; ++i) {
        arrival[i] = std::max(arrival[i], r[i]->metrics.arrival_time);
        error[i] = std::max(error[i], r[i]->metrics.max_error);
        over[i] = std::max(over[i], r[i]->metrics.overshoot);
        energy[i] = std::max(energy[i], r[i]->metrics.thrust_squared);
        held[i] += r[i]->sliding_mode.guarantee_applies ? 1 : 0;
      }
      worst = t;
    }
    const char* names[3] = {"time-optimal", "quintic", "filtered step"};
    const double own[3] = {worst.durations.time_optimal, worst.durations.quintic, worst.durations.filtered_step};
    for (int i = 0; i < 3; ++i) {
      std::printf("| %g m | %s | %.2f | %.2f | %.2f | %.2f | %d/8 | %.1f |\n", depth, names[i], own[i], arrival[i],
                  1e3 * error[i], 1e3 * over[i], held[i], energy[i] / 1e3);
    }
  }
}

void section6_table() {
  std::printf("\nSection 6 reproduced (worst max abs(e) over the 8 corners):\n\n");
  std::printf("| designed | lambda, phi | 2 m dive | 10 m dive | guarantee applies |\n|---|---|---|---|---|\n");
  for (double design : {20.0, 40.0}) {
    for (const auto& [lambda, phi] : {std::pair{1.0, 0.02}, std::pair{2.0, 0.01}}) {
      double worst[2] = {0, 0};
      int held = 0;
      for (int d = 0; d < 2; ++d) {
        const double depth = d == 0 ? 2.0 : 10.0;
        const Reference ref(TimeOptimalPlanner(kRemus, Constraints{{-design, design}}).plan({0, 0}, depth).plan);
        for (int k = 0; k < 8; ++k) {
          const SimulationResult r = simulate(ref, section6(corner(k, 0.3), lambda, phi));
          worst[d] = std::max(worst[d], r.metrics.max_error);
          held += r.sliding_mode.guarantee_applies ? 1 : 0;
        }
      }
      std::printf("| +-%g N | %g/s, %g m/s (bound %.1f mm) | %.2f mm | %.2f mm | %d/16 |\n", design, lambda, phi,
                  1e3 * phi / lambda, 1e3 * worst[0], 1e3 * worst[1], held);
    }
  }
  // Without margin, the spread over the disturbance's phase and sign.
  double lo[2] = {kInfinity, kInfinity}, hi[2] = {0, 0};
  for (int d = 0; d < 2; ++d) {
    const double depth = d == 0 ? 2.0 : 10.0;
    const Reference ref(TimeOptimalPlanner(kRemus, Constraints{{-40, 40}}).plan({0, 0}, depth).plan);
    for (int variant = 0; variant < 6; ++variant) {
      double worst = 0;
      for (int k = 0; k < 8; ++k) {
        SimulationConfig c = section6(corner(k, 0.3), 1.0, 0.02);
        if (variant < 4) {
          c.disturbance.sine.phase = variant * 3.141592653589793 / 2;
        } else {
          c.disturbance.sine = {};
          c.disturbance.constant = variant == 4 ? 2.0 : -2.0;
        }
        worst = std::max(worst, simulate(ref, c).metrics.max_error);
      }
      lo[d] = std::min(lo[d], worst);
      hi[d] = std::max(hi[d], worst);
    }
  }
  std::printf("\nWithout margin (+-40 N designed), over four wave phases and +-2 N constant forces: "
              "%.2f-%.2f m (2 m dive), %.2f-%.2f m (10 m dive).\n", lo[0], hi[0], lo[1], hi[1]);
}

// The fair comparison on one actuator: each reference designed at the widest symmetric bounds (1 N steps)
// for which the guarantee still applies at all 8 corners, and the worst arrival it then achieves.
void same_actuator_table() {
  std::printf("\nSame +-40 N actuator and the same guarantee: each reference at the widest designed bounds "
              "(+-b, 1 N steps) keeping it at all 8 corners:\n\n");
  std::printf("| dive | reference | widest b [N] | worst arrival [s] | worst max abs(e) [mm] |\n|---|---|---|---|---|\n");
  for (double depth : {2.0, 10.0}) {
    int best[3] = {0, 0, 0};
    double arrival[3] = {0, 0, 0}, error[3] = {0, 0, 0};
    for (int b = 10; b <= 39; ++b) {
      int held[3] = {0, 0, 0};
      double arr[3] = {0, 0, 0}, err[3] = {0, 0, 0};
      for (int k = 0; k < 8; ++k) {
        const TrackingComparison t = compare_tracking({-double(b), double(b)}, 0.0, depth, section6(corner(k, 0.3), 2.0, 0.01));
        const SimulationResult* r[3] = {&t.time_optimal, &t.quintic, &t.filtered_step};
        for (int i = 0; i < 3; ++i) {
          held[i] += r[i]->sliding_mode.guarantee_applies ? 1 : 0;
          arr[i] = std::max(arr[i], r[i]->metrics.arrival_time);
          err[i] = std::max(err[i], r[i]->metrics.max_error);
        }
      }
      for (int i = 0; i < 3; ++i) {
        if (held[i] == 8) {
          best[i] = b;
          arrival[i] = arr[i];
          error[i] = err[i];
        }
      }
    }
    const char* names[3] = {"time-optimal", "quintic", "filtered step"};
    for (int i = 0; i < 3; ++i) {
      std::printf("| %g m | %s | %d | %.2f | %.2f |\n", depth, names[i], best[i], arrival[i], 1e3 * error[i]);
    }
  }
}

void pid_table() {
  std::printf("\n2 m step on the nominal REMUS-like vehicle, +-40 N actuator, exact sensing at 1 kHz:\n\n");
  std::printf("| controller | arrival [s] | overshoot [m] | time saturated [s] | integral u^2 [kN^2 s] |\n");
  std::printf("|---|---|---|---|---|\n");
  for (auto aw : {PidController::AntiWindup::None, PidController::AntiWindup::Clamping,
                  PidController::AntiWindup::BackCalculation}) {
    SimulationConfig c = section6(kRemus, 1.0, 0.02);
    c.disturbance = {};
    c.controller = ControllerKind::Pid;
    c.pid = PidController::Config::tuned(kRemus, 1.0);
    c.pid.anti_windup = aw;
    c.horizon = 20;
    const SimulationResult r = simulate(Reference(StepReference{0.0, 2.0}), c);
    std::printf("| PID (triple pole at -1/s), anti-windup %s | %.2f | %.3f | %.2f | %.1f |\n",
                std::string(name(aw)).c_str(), r.metrics.arrival_time, r.metrics.overshoot, r.metrics.time_saturated,
                r.metrics.thrust_squared / 1e3);
  }
  SimulationConfig c = section6(kRemus, 2.0, 0.01);
  c.disturbance = {};
  c.horizon = 20;
  for (double design : {20.0, 40.0}) {
    const SimulationResult r =
        simulate(Reference(TimeOptimalPlanner(kRemus, Constraints{{-design, design}}).plan({0, 0}, 2.0).plan), c);
    std::printf("| sliding mode on the time-optimal plan (+-%g N) | %.2f | %.3f | %.2f | %.1f |\n", design,
                r.metrics.arrival_time, r.metrics.overshoot, r.metrics.time_saturated, r.metrics.thrust_squared / 1e3);
  }
  c.controller = ControllerKind::Feedforward;
  c.plant = corner(7, 0.3);
  const SimulationResult ff =
      simulate(Reference(TimeOptimalPlanner(kRemus, Constraints{{-20, 20}}).plan({0, 0}, 2.0).plan), c);
  std::printf("\nOpen-loop feedforward of the +-20 N plan on the +30 %% corner: max abs(e) %.3f m, %s.\n",
              ff.metrics.max_error, ff.metrics.arrived ? "arrives" : "never arrives within 1 cm");
}

void monte_carlo_table() {
  MonteCarloConfig mc;
  mc.base = section6(kRemus, 2.0, 0.01);
  mc.base.controller_rate = 100;
  mc.base.estimator = {VelocityEstimator::Kind::Observer, 8.0};
  mc.base.sensor.noise = 0.002;
  mc.base.disturbance.random.rms = 0.5;
  mc.runs = 1000;
  mc.seed = 1;
  mc.spread = ParameterSpread::relative(kRemus, 0.3);
  const Reference ref(TimeOptimalPlanner(kRemus, Constraints{{-20, 20}}).plan({0, 0}, 10.0).plan);
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  std::printf("\nMonte-Carlo, 1000 runs (seed 1), 10 m dive at +-20 N, uniform +-30 %%, 100 Hz controller, observer "
              "at 8 rad/s, 2 mm depth noise, 2 N wave with random phase plus 0.5 N rms band noise:\n\n");
  std::printf("| metric | P50 | P95 | max |\n|---|---|---|---|\n");
  for (const MetricSummary& s : r.summary) {
    std::printf("| %s | %.4g | %.4g | %.4g |\n", std::string(name(s.metric)).c_str(), s.p50, s.p95, s.max);
  }
  std::printf("\nArrived %lld/1000, command clipped in %lld runs; worst run %lld: a = %.3f, b = %.3f, N = %.3f.\n",
              static_cast<long long>(r.arrived), static_cast<long long>(r.saturated),
              static_cast<long long>(r.worst.index), r.worst.inputs.plant.inertia, r.worst.inputs.plant.drag,
              r.worst.inputs.plant.net_buoyancy);
}

}  // namespace

int main() {
  durations("REMUS-like (65.979 kg, 131 kg/m, 7 N)", kRemus, {-30, 30});
  durations("Generic (150 kg, 120 kg/m, 10 N)", kGeneric, {-70, 110});
  section6_table();
  tracking(20.0);
  tracking(30.0);
  same_actuator_table();
  pid_table();
  monte_carlo_table();
  return 0;
}
