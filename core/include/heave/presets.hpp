#pragma once
// Vehicle parameter sets users can start from, with where their numbers come from.
#include <span>
#include <string_view>

#include "heave/model.hpp"

namespace heave {

struct VehiclePreset {
  std::string_view id;           // stable identifier, e.g. "remus-like"
  std::string_view name;
  std::string_view source;       // where the numbers come from
  PhysicalParameters physical;   // m, -Z_wdot, -Z_w|w|, W, B
  double actuator_min = 0;       // suggested vertical thrust range [N]
  double actuator_max = 0;
  double design_margin = 0;      // suggested margin left to the tracking controller [N]

  HeaveModel model() const { return HeaveModel::from_physical(physical); }
};

std::span<const VehiclePreset> vehicle_presets();
const VehiclePreset* find_preset(std::string_view id);  // nullptr when unknown

}  // namespace heave
