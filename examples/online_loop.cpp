// The online planner in a 1 kHz control loop: a REMUS-like AUV (integrated here with RK4 on the
// true model) is asked for 10 m, then 4 m at t = 12 s (before it has arrived), then 15 m at t = 25 s
// (arriving at about 53 s); the loop runs for 60 s.
// Every tick the planner gets the vehicle's state and the target and answers the set-point; the
// controller holds feedforward + PD on the set-point over the tick. Prints a line every second and
// exits 1 unless the vehicle ends within 1 mm of 15 m.
//
//   build/examples/heave_example_online_loop
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "heave/online_planner.hpp"
#include "heave/presets.hpp"

namespace {

// z'' = (u - N - b z'|z'|)/a
heave::State rk4(const heave::HeaveModel& m, heave::State x, double u, double h) {
  const auto acc = [&](double v) { return (u - m.net_buoyancy - m.drag * v * std::abs(v)) / m.inertia; };
  const double k1 = acc(x.velocity), v2 = x.velocity + 0.5 * h * k1;
  const double k2 = acc(v2), v3 = x.velocity + 0.5 * h * k2;
  const double k3 = acc(v3), v4 = x.velocity + h * k3;
  const double k4 = acc(v4);
  return {x.depth + h / 6.0 * (x.velocity + 2 * v2 + 2 * v3 + v4), x.velocity + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)};
}

}  // namespace

int main() {
  const heave::HeaveModel model = heave::find_preset("remus-like")->model();
  heave::Constraints constraints;
  constraints.thrust = {-30.0, 30.0};  // designed; the actuator has +-40 N, 10 N left to feedback
  constraints.max_speed = 0.4;

  const double period = 1e-3;  // 1 kHz
  heave::OnlinePlanner planner(model, constraints, {period, heave::OnlinePlanner::ReplanFrom::Measured});
  if (planner.status() != heave::ReturnCode::Ok) {
    std::fprintf(stderr, "refused: %s\n", heave::message(planner.status()).c_str());
    return 1;
  }
  const double kp = model.inertia * 64.0, kd = model.inertia * 16.0;  // a double pole at -8 rad/s

  heave::State vehicle{0.0, 0.0};
  std::printf("%7s %8s %9s %9s %9s %s\n", "time_s", "target_m", "depth_m", "setpt_m", "thrust_n", "");
  for (int k = 0; k <= 60'000; ++k) {
    const double t = k * period;
    const double target = t < 12.0 ? 10.0 : t < 25.0 ? 4.0 : 15.0;
    const heave::OnlinePlanner::Output out = planner.update(vehicle, target);
    if (!out.ok()) {
      std::fprintf(stderr, "t = %.3f s: %s\n", t, heave::message(out.code).c_str());
      return 1;
    }
    const heave::Sample& ref = out.current;  // the plan at this tick
    const double u =
        std::clamp(ref.thrust + kp * (ref.depth - vehicle.depth) + kd * (ref.velocity - vehicle.velocity), -40.0, 40.0);
    if (k % 1000 == 0 || out.replanned) {
      std::printf("%7.3f %8.2f %9.4f %9.4f %9.3f %s\n", t, target, vehicle.depth, ref.depth, u,
                  out.replanned ? "re-planned" : "");
    }
    vehicle = rk4(model, vehicle, u, period);
  }
  return std::abs(vehicle.depth - 15.0) < 1e-3 ? 0 : 1;
}
