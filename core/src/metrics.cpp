#include "heave/metrics.hpp"

#include <cmath>

namespace heave {

std::string_view name(Metric m) {
  switch (m) {
    case Metric::ArrivalTime: return "arrival_time";
    case Metric::Overshoot: return "overshoot";
    case Metric::MaxError: return "max_error";
    case Metric::RmsError: return "rms_error";
    case Metric::SteadyStateError: return "steady_state_error";
    case Metric::MaxSliding: return "max_sliding";
    case Metric::TimeSaturated: return "time_saturated";
    case Metric::Chattering: return "chattering";
    case Metric::ThrustImpulse: return "thrust_impulse";
    case Metric::ThrustSquared: return "thrust_squared";
    case Metric::VelocityEstimateError: return "velocity_estimate_error";
  }
  return "unknown";
}

double value(const Metrics& x, Metric m) {
  switch (m) {
    case Metric::ArrivalTime: return x.arrival_time;
    case Metric::Overshoot: return x.overshoot;
    case Metric::MaxError: return x.max_error;
    case Metric::RmsError: return x.rms_error;
    case Metric::SteadyStateError: return std::abs(x.steady_state_error);
    case Metric::MaxSliding: return x.max_sliding;
    case Metric::TimeSaturated: return x.time_saturated;
    case Metric::Chattering: return x.chattering;
    case Metric::ThrustImpulse: return x.thrust_impulse;
    case Metric::ThrustSquared: return x.thrust_squared;
    case Metric::VelocityEstimateError: return x.max_velocity_estimate_error;
  }
  return 0.0;
}

}  // namespace heave
