#pragma once
// The depth controllers of the simulator. Each runs at the controller's discrete rate on what the sensing
// gives it (sensor.hpp) and the nominal model; the simulator holds its command until the next tick.
//
// SlidingModeController, the seed paper's tracking controller (heave-model.md section 6). With
// e = z - z_d and the surface
//     Proportional:  s = e' + lambda e
//     Integral:      s = e' + 2 lambda e + lambda^2 Int(e)     (double pole at -lambda on the error)
// the control
//     u = a_h zr'' + b_h z'|z'| + N_h - K sw(s),   zr'' = z_d'' - c1 e' - c0 e
// (c1 = lambda, c0 = 0, or c1 = 2 lambda, c0 = lambda^2) makes a s' = (a - a_h) ... - K sw(s) + d, so with
//     K = da |zr''| + db z'^2 + dN + D + a_max eta
// s s' <= -eta |s| outside the boundary layer: |s| <= phi is reached within |s(0)|/eta and then kept.
// sw = sat(s/phi) (boundary layer) or sgn(s) (ideal sliding, chattering). Inside the layer e is s filtered:
//     Proportional: e = s/(p + lambda),        |e| <= phi/lambda       (L1 norm of e^{-lambda t} is 1/lambda)
//     Integral:     e = p s/(p + lambda)^2,    |e| <= 2 phi/(e lambda) (L1 norm of (1 - lambda t) e^{-lambda t})
// from zero initial conditions. The integral surface removes the steady offset a buoyancy error leaves inside
// the layer (there s -> (N - N_h)/K phi, so e -> that/lambda without it). Its integral is frozen while the
// previous command was clipped by the actuator (conditional integration), against wind-up.
// All of it holds only if the command is applied as computed: the actuator range must exceed the
// feedforward by K (simulation.hpp's SlidingModeReport says whether it did).
//
// PidController, the "most basic depth controller" (the regulator the seed argues against):
//     u = [N_h] + [a_h z_d'' + b_h z_d'|z_d'|] + kp ez + I + kd (z_d' - v),   I' = ki ez,   ez = z_d - z
// (optional hover and trajectory feedforward in brackets; derivative on the velocity estimate, so a step
// set-point gives no derivative kick). Anti-windup: clamping (I frozen while the output is saturated and ez
// pushes further into it) or back-calculation (I' += kt (u_sat - u)). Config::tuned places a triple pole at
// -w for the hover linearisation a z'' = u - N (quadratic drag vanishes at rest):
//     a p^3 + kd p^2 + kp p + ki = a (p + w)^3:   kd = 3 a w, kp = 3 a w^2, ki = a w^3,
// whose step response 1 - e^{-x}(1 + x - x^2), x = w t, overshoots by 5 e^-3 = 24.9 % (the zero at -w/3).
//
// FeedforwardController: the open-loop baseline u = a_h z_d'' + b_h z_d'|z_d'| + N_h, no feedback at all.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "heave/model.hpp"
#include "heave/reference.hpp"

namespace heave {

// What a controller sees at one tick.
struct ControlInput {
  double time = 0;             // t_k [s]
  double dt = 0;               // since the previous tick [s]; 0 at the first
  double depth = 0;            // the estimate of z [m]
  double velocity = 0;         // the estimate of z' [m/s]
  ReferencePoint reference;    // z_d, z_d', z_d'' at t_k
  bool saturated = false;      // the previous command was clipped by the actuator (beyond rounding)
};

struct ControlOutput {
  double thrust = 0;   // command [N], before the actuator's saturation
  double sliding = 0;  // s [m/s] (sliding mode only)
  double gain = 0;     // K [N] (sliding mode only)
};

enum class ControllerKind : unsigned char { SlidingMode, Pid, Feedforward };
std::string_view name(ControllerKind kind);  // "sliding_mode", "pid", "feedforward"

// Bounds of what the controller does not know: |a - a_h| <= inertia, |b - b_h| <= drag,
// |N - N_h| <= net_buoyancy, |d(t)| <= disturbance, a <= inertia_max.
struct Uncertainty {
  double inertia = 0;       // da [kg]
  double drag = 0;          // db [kg/m]
  double net_buoyancy = 0;  // dN [N]
  double disturbance = 0;   // D [N]
  double inertia_max = 0;   // a_max [kg]; 0: a_h + da
  double eta = 0.05;        // reaching rate [m/s^2]

  // da = fraction a_h, db = fraction b_h, dN = fraction |N_h|.
  static Uncertainty relative(const HeaveModel& nominal, double fraction, double disturbance, double eta = 0.05) {
    return {fraction * nominal.inertia, fraction * nominal.drag, fraction * std::abs(nominal.net_buoyancy),
            disturbance, 0.0, eta};
  }
};

class SlidingModeController {
 public:
  enum class Surface : unsigned char { Proportional, Integral };
  enum class Switching : unsigned char { BoundaryLayer, Sign };
  enum class GainMode : unsigned char { FromBounds, Fixed };

  struct Config {
    double lambda = 1.0;           // [1/s]
    double boundary_layer = 0.02;  // phi [m/s]
    Switching switching = Switching::BoundaryLayer;
    Surface surface = Surface::Proportional;
    GainMode gain_mode = GainMode::FromBounds;
    double gain = 0;               // K [N] when gain_mode is Fixed
    Uncertainty uncertainty;       // for FromBounds, and for the guarantee check in either mode
  };

  SlidingModeController(const Config& config, const HeaveModel& nominal);

  ControlOutput update(const ControlInput& in);  // inline below: the simulator calls it every tick

  // K from the bounds at the reference acceleration zr'' [m/s^2] and velocity v [m/s] [N].
  double gain_from_bounds(double reference_acceleration, double velocity) const {
    const Uncertainty& u = config_.uncertainty;
    return u.inertia * std::abs(reference_acceleration) + u.drag * velocity * velocity + u.net_buoyancy +
           u.disturbance + inertia_max_ * u.eta;
  }
  // The guaranteed |e| inside the layer [m]: phi/lambda, 2 phi/(e lambda) for the integral surface;
  // 0 for sign switching (ideal sliding; a discrete controller chatters around it).
  double error_bound() const;
  double inertia_max() const { return inertia_max_; }
  const Config& config() const { return config_; }

 private:
  Config config_;
  HeaveModel nominal_;
  double inertia_max_ = 0;
  double inv_layer_ = 0;   // 1/phi [s/m]
  double integral_ = 0;    // Int(e) [m s]
  double last_error_ = 0;  // e at the previous tick [m]
  bool started_ = false;
};

class PidController {
 public:
  enum class AntiWindup : unsigned char { None, Clamping, BackCalculation };

  struct Config {
    double kp = 0;                     // [N/m]
    double ki = 0;                     // [N/(m s)]
    double kd = 0;                     // [N s/m]
    AntiWindup anti_windup = AntiWindup::Clamping;
    double tracking_gain = 0;          // kt [1/s] of back-calculation; 0: 1/sqrt(Ti Td) = sqrt(ki/kd)
                                       // (ki/kp without kd)
    bool hover_feedforward = true;     // add N_h
    bool trajectory_feedforward = false;  // add a_h z_d'' + b_h z_d'|z_d'|

    // Triple pole at -bandwidth [rad/s] on the hover linearisation (see above).
    static Config tuned(const HeaveModel& nominal, double bandwidth) {
      Config c;
      c.kd = 3.0 * nominal.inertia * bandwidth;
      c.kp = 3.0 * nominal.inertia * bandwidth * bandwidth;
      c.ki = nominal.inertia * bandwidth * bandwidth * bandwidth;
      return c;
    }
  };

  // The output limits [N] are the actuator's: anti-windup needs them.
  PidController(const Config& config, const HeaveModel& nominal, double output_min, double output_max);

  ControlOutput update(const ControlInput& in);
  const Config& config() const { return config_; }

 private:
  Config config_;
  HeaveModel nominal_;
  double min_, max_;
  double tracking_gain_ = 0;
  double integral_ = 0;  // I [N]
  double last_error_ = 0, last_raw_ = 0, last_output_ = 0;
  bool started_ = false;
};

class FeedforwardController {
 public:
  explicit FeedforwardController(const HeaveModel& nominal) : nominal_(nominal) {}
  ControlOutput update(const ControlInput& in) const {
    const ReferencePoint& r = in.reference;
    return {nominal_.inertia * r.acceleration + nominal_.drag * r.velocity * std::abs(r.velocity) +
                nominal_.net_buoyancy,
            0.0, 0.0};
  }

 private:
  HeaveModel nominal_;
};

inline ControlOutput SlidingModeController::update(const ControlInput& in) {
  const ReferencePoint& r = in.reference;
  const double lambda = config_.lambda;
  const double e = in.depth - r.depth;
  const double ed = in.velocity - r.velocity;
  double s, zr;  // surface [m/s], reference acceleration [m/s^2]
  if (config_.surface == Surface::Integral) {
    // Trapezoidal integral of e over the last hold; frozen while the actuator clipped the command.
    if (started_ && !in.saturated) integral_ += 0.5 * (e + last_error_) * in.dt;
    s = ed + 2.0 * lambda * e + lambda * lambda * integral_;
    zr = r.acceleration - 2.0 * lambda * ed - lambda * lambda * e;
  } else {
    s = ed + lambda * e;
    zr = r.acceleration - lambda * ed;
  }
  last_error_ = e;
  started_ = true;
  const double k = config_.gain_mode == GainMode::Fixed ? config_.gain : gain_from_bounds(zr, in.velocity);
  double sw;
  if (config_.switching == Switching::Sign) {
    sw = s > 0 ? 1.0 : s < 0 ? -1.0 : 0.0;
  } else {
    sw = std::clamp(s * inv_layer_, -1.0, 1.0);
  }
  const double u = nominal_.inertia * zr + nominal_.drag * in.velocity * std::abs(in.velocity) +
                   nominal_.net_buoyancy - k * sw;
  return {u, s, k};
}

std::string_view name(SlidingModeController::Surface s);    // "proportional", "integral"
std::string_view name(SlidingModeController::Switching s);  // "boundary_layer", "sign"
std::string_view name(SlidingModeController::GainMode g);   // "from_bounds", "fixed"
std::string_view name(PidController::AntiWindup a);         // "none", "clamping", "back_calculation"

}  // namespace heave
