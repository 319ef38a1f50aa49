#include "heave/presets.hpp"

#include <array>

namespace heave {
namespace {

constexpr std::array<VehiclePreset, 4> kPresets{{
    {"remus-like", "REMUS-like AUV",
     "Prestero (2001), REMUS hydrodynamic model: m = 30.479 kg, Z_wdot = -35.5 kg, Z_w|w| = -131 kg/m, "
     "W = 299 N, B = 306 N; thrust range +-30 N assumed (heave-model.md section 8)",
     {30.479, 35.5, 131.0, 299.0, 306.0}, -40.0, 40.0, 10.0},
    {"generic", "Generic vehicle (round numbers)",
     "heave-model.md section 8: a = 150 kg, b = 120 kg/m, N = 10 N, designed thrust -70..110 N",
     {100.0, 50.0, 120.0, 981.0, 991.0}, -90.0, 130.0, 20.0},
    {"small-auv", "20 kg survey AUV (illustrative)",
     "Illustrative round numbers for a 20 kg torpedo AUV, not a specific vehicle",
     {20.0, 14.0, 18.0, 196.2, 198.2}, -20.0, 20.0, 5.0},
    {"work-class-rov", "2 t work-class ROV (illustrative)",
     "Illustrative round numbers for a 2 t work-class ROV, slightly heavy in water; not a specific vehicle",
     {2000.0, 1400.0, 2600.0, 19620.0, 19470.0}, -2500.0, 2000.0, 500.0},
}};

}  // namespace

std::span<const VehiclePreset> vehicle_presets() { return kPresets; }

const VehiclePreset* find_preset(std::string_view id) {
  for (const VehiclePreset& p : kPresets) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

}  // namespace heave
