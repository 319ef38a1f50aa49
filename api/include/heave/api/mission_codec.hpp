#pragma once
// The parts every request shares: the vehicle, its thrust and the start state, read with
// field-level validation, and the mapping of core ReturnCodes back to the request field they concern.
#include <optional>
#include <string>

#include "heave/api/reader.hpp"
#include "heave/model.hpp"
#include "heave/planner.hpp"
#include "heave/result.hpp"
#include "heave/state.hpp"

namespace heave::api {

// How a request gave its vehicle and thrust, to point errors at the fields the user wrote.
struct VehicleForm {
  enum class Kind { Coefficients, Physical, Preset } kind = Kind::Coefficients;
  std::string pointer = "/vehicle";
};
struct ThrustForm {
  bool actuator = false;  // actuator_min_n/actuator_max_n/margin_n rather than min_n/max_n
  std::string pointer = "/thrust";
  double actuator_min = 0, actuator_max = 0;  // [N], when given (else the designed bounds)
};

std::optional<HeaveModel> read_vehicle(ObjectReader& parent, VehicleForm& form);
std::optional<ThrustLimits> read_thrust(ObjectReader& parent, ThrustForm& form);
State read_start(ObjectReader& parent);                        // optional; at rest at 0 m when absent
std::optional<double> read_speed_limit(ObjectReader& parent);  // "max_speed_m_s"

// The field a core ReturnCode refers to, and a message with the request's own numbers.
FieldError field_error(ReturnCode code, const VehicleForm& vehicle, const ThrustForm& thrust, const HeaveModel& model,
                       const Constraints& constraints, const std::string& request_field = "");

}  // namespace heave::api
