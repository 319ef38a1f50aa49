#pragma once
// JSON mapping of the energy fields (heave-model.md section 12): "power" {hotel_w, thrusters: {table} or
// {disk_area_m2, efficiency, water_density_kg_m3}}, "battery_wh" with "battery_reserve_fraction", and
// "objective" ("time" or "energy"); the battery report of the feasibility answer.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "heave/api/json_writer.hpp"
#include "heave/api/reader.hpp"
#include "heave/power.hpp"

namespace heave::api {

enum class Objective : unsigned char { Time, Energy };

struct EnergyRequest {
  std::optional<PowerModel> power{};
  std::optional<double> battery_wh{};  // [Wh]
  double reserve_fraction = 0;         // of battery_wh kept in reserve
  Objective objective = Objective::Time;
};

// Reads the fields into `out`. `objective`: whether the request takes "objective" (plans and the
// references of simulations), else it is not_applicable with `why`; `battery`: whether it takes
// battery_wh (plans and schedules).
void read_energy(ObjectReader& root, EnergyRequest& out, bool objective, bool battery, const std::string& why = "");
// "power" and "objective" as a request gives them: for echoes and replays.
void write_power_request(JsonWriter& w, const EnergyRequest& e);
// The power table must cover `range` [N], named `what` ("the designed thrust range", "the actuator
// range"); the problem at /power/thrusters/table.
void check_power_range(const EnergyRequest& e, const ThrustLimits& range, const std::string& what,
                       std::vector<FieldError>& errors);

// {capacity_wh, reserve_fraction, reserve_wh, usable_wh, required_wh, fits, remaining_wh,
//  remaining_after_legs_wh}: `legs_wh` the energy of each leg in order (one for a plan).
void write_battery(JsonWriter& w, double capacity_wh, double reserve_fraction, std::span<const double> legs_wh);

}  // namespace heave::api
