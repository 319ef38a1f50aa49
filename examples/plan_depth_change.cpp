// Plans the fastest depth change of a REMUS-like AUV from rest at 5 m to rest at 25 m, under a 0.35 m/s
// speed limit, and prints its phases and a set-point every 5 s (time, depth, velocity, acceleration,
// feedforward thrust). Exits 1 if the plan is refused or does not end at rest at the target.
//
//   build/examples/heave_example_plan_depth_change
#include <cmath>
#include <cstdio>
#include <string>

#include "heave/planner.hpp"
#include "heave/presets.hpp"

int main() {
  const heave::VehiclePreset& remus = *heave::find_preset("remus-like");
  const heave::HeaveModel model = remus.model();  // a = 65.979 kg, b = 131 kg/m, N = 7 N
  heave::Constraints constraints;
  constraints.thrust = heave::ThrustLimits::inside_actuator(remus.actuator_min, remus.actuator_max,
                                                            remus.design_margin);  // -30..30 N
  constraints.max_speed = 0.35;                                                    // [m/s]

  const heave::TimeOptimalPlanner planner(model, constraints);
  const heave::PlanResult result = planner.plan(heave::State{5.0, 0.0}, 25.0);
  if (!result.ok()) {
    std::fprintf(stderr, "refused: %s\n", heave::message(result.code).c_str());
    return 1;
  }
  const heave::Plan& plan = result.plan;
  std::printf("%s in %.3f s\n", std::string(heave::name(plan.kind())).c_str(), plan.duration());
  for (const heave::Phase& p : plan.phases()) {
    std::printf("  %-10s %8.3f .. %8.3f s  thrust %7.3f N\n", std::string(heave::name(p.kind)).c_str(), p.start_time,
                p.end_time, p.thrust);
  }
  std::printf("%8s %9s %9s %9s %9s\n", "time_s", "depth_m", "vel_m_s", "acc_m_s2", "thrust_n");
  for (double t = 0; t < plan.duration() + 5.0; t += 5.0) {
    const heave::Sample s = plan.at(t);
    std::printf("%8.3f %9.4f %9.5f %9.5f %9.4f\n", s.time, s.depth, s.velocity, s.acceleration, s.thrust);
  }
  const heave::Sample end = plan.at(plan.duration());
  return end.depth == 25.0 && end.velocity == 0.0 ? 0 : 1;
}
