#include "heave/api/mission_codec.hpp"

#include <cmath>

#include "heave/limits.hpp"
#include "heave/presets.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;
const ValidRange& R = kValidRange;

}  // namespace

std::optional<HeaveModel> read_vehicle(ObjectReader& parent, VehicleForm& form) {
  form.pointer = parent.pointer_of("vehicle");
  std::optional<ObjectReader> v = parent.object("vehicle", Need::Required);
  if (!v) return std::nullopt;
  std::optional<HeaveModel> model;
  if (v->has("preset")) {
    form.kind = VehicleForm::Kind::Preset;
    static const std::vector<std::string_view> ids = [] {
      std::vector<std::string_view> out;
      for (const VehiclePreset& p : vehicle_presets()) out.push_back(p.id);
      return out;
    }();
    std::optional<std::string> id = v->choice("preset", Need::Required, ids);
    if (id) {
      if (const VehiclePreset* p = find_preset(*id)) model = p->model();
    }
  } else if (v->has("mass_kg")) {
    form.kind = VehicleForm::Kind::Physical;
    const auto m = v->number("mass_kg", Need::Required, Bound::above(0), {R.mass}, "kg");
    const auto am = v->number("added_mass_kg", Need::Required, {0}, {R.mass}, "kg");
    const auto b = v->number("drag_kg_per_m", Need::Required, {R.drag_min}, {R.drag_max}, "kg/m");
    const auto w = v->number("weight_n", Need::Required, {0}, {R.force}, "N");
    const auto buoy = v->number("buoyancy_n", Need::Required, {0}, {R.force}, "N");
    if (m && am && b && w && buoy) model = HeaveModel::from_physical({*m, *am, *b, *w, *buoy});
  } else {
    form.kind = VehicleForm::Kind::Coefficients;
    if (!v->has("inertia_kg") && !v->has("drag_kg_per_m") && !v->has("net_buoyancy_n")) {
      v->error("",
               "give inertia_kg, drag_kg_per_m and net_buoyancy_n; or mass_kg, added_mass_kg, "
               "drag_kg_per_m, weight_n and buoyancy_n; or a preset",
               InputCode::Required);
      return std::nullopt;
    }
    const auto a = v->number("inertia_kg", Need::Required, {R.inertia_min}, {R.inertia_max}, "kg");
    const auto b = v->number("drag_kg_per_m", Need::Required, {R.drag_min}, {R.drag_max}, "kg/m");
    const auto n = v->number("net_buoyancy_n", Need::Required, {-R.force}, {R.force}, "N");
    if (a && b && n) model = HeaveModel{*a, *b, *n};
  }
  v->no_other_fields();
  return model;
}

std::optional<ThrustLimits> read_thrust(ObjectReader& parent, ThrustForm& form) {
  form.pointer = parent.pointer_of("thrust");
  std::optional<ObjectReader> t = parent.object("thrust", Need::Required);
  if (!t) return std::nullopt;
  std::optional<ThrustLimits> out;
  if (t->has("actuator_min_n") || t->has("actuator_max_n") || t->has("margin_n")) {
    form.actuator = true;
    const auto lo = t->number("actuator_min_n", Need::Required, {-R.force}, {R.force}, "N");
    const auto hi = t->number("actuator_max_n", Need::Required, {-R.force}, {R.force}, "N");
    const auto margin = t->number("margin_n", Need::Optional, {0}, {R.force}, "N");
    if (lo && hi) {
      form.actuator_min = *lo;
      form.actuator_max = *hi;
      if (!(*lo < *hi)) {  // before the margin: inverted limits are not the margin's fault
        t->error("actuator_min_n",
                 "the actuator's minimum thrust must be below its maximum (got [" + format_number(*lo) + ", " +
                     format_number(*hi) + "] N)",
                 ReturnCode::ThrustBoundsInverted);
      } else if (margin && 2 * *margin >= *hi - *lo) {
        t->error("margin_n", "a margin of " + format_number(*margin) +
                                 " N on each side leaves no thrust range inside "
                                 "the actuator limits [" +
                                 format_number(*lo) + ", " + format_number(*hi) + "] N");
      } else if (!margin || std::isfinite(*margin)) {
        out = ThrustLimits::inside_actuator(*lo, *hi, margin.value_or(0.0));
      }
    }
  } else {
    const auto lo = t->number("min_n", Need::Required, {-R.force}, {R.force}, "N");
    const auto hi = t->number("max_n", Need::Required, {-R.force}, {R.force}, "N");
    if (lo && hi) {
      out = ThrustLimits{*lo, *hi};
      form.actuator_min = *lo;
      form.actuator_max = *hi;
    }
  }
  t->no_other_fields();
  return out;
}

State read_start(ObjectReader& parent) {
  State s;
  if (std::optional<ObjectReader> st = parent.object("start", Need::Optional)) {
    s.depth = st->number("depth_m", Need::Optional, {-R.depth}, {R.depth}, "m").value_or(0.0);
    s.velocity = st->number("velocity_m_s", Need::Optional, {-R.velocity}, {R.velocity}, "m/s").value_or(0.0);
    st->no_other_fields();
  }
  return s;
}

std::optional<double> read_speed_limit(ObjectReader& parent) {
  return parent.number("max_speed_m_s", Need::Optional, Bound::above(0), {R.velocity}, "m/s");
}

FieldError field_error(ReturnCode code, const VehicleForm& vehicle, const ThrustForm& thrust, const HeaveModel& m,
                       const Constraints& c, const std::string& request_field) {
  const auto vfield = [&](const char* coefficient, const char* physical) {
    if (vehicle.kind == VehicleForm::Kind::Preset) return vehicle.pointer + "/preset";
    return vehicle.pointer + "/" + (vehicle.kind == VehicleForm::Kind::Physical ? physical : coefficient);
  };
  const auto tfield = [&](bool low) {
    if (thrust.actuator) return thrust.pointer + (low ? "/actuator_min_n" : "/actuator_max_n");
    return thrust.pointer + (low ? "/min_n" : "/max_n");
  };
  std::string range("[");  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that
  range += format_number(c.thrust.min);
  range += ", ";
  range += format_number(c.thrust.max);
  range += "] N";
  const std::string designed =
      thrust.actuator ? "the designed thrust range (actuator limits less the margin) " : "the thrust range ";
  const ErrorCode id = code;
  switch (code) {
    case ReturnCode::InertiaOutOfRange:
      return {vfield("inertia_kg", "mass_kg"),
              "inertia (mass plus added mass) " + format_number(m.inertia) + " kg must be between " +
                  format_number(kValidRange.inertia_min) + " and " + format_number(kValidRange.inertia_max) + " kg",
              id};
    case ReturnCode::DragOutOfRange: return {vfield("drag_kg_per_m", "drag_kg_per_m"), message(code), id};
    case ReturnCode::ForceOutOfRange: return {vfield("net_buoyancy_n", "buoyancy_n"), message(code), id};
    case ReturnCode::ThrustBoundsInverted:
      return {thrust.actuator ? thrust.pointer + "/actuator_min_n" : thrust.pointer + "/min_n",
              "the minimum thrust must be below the maximum thrust (got " + range + ")", id};
    case ReturnCode::HoverImpossible: {
      const bool low = m.net_buoyancy <= c.thrust.min;
      return {tfield(low),
              "the net buoyancy " + format_number(m.net_buoyancy) + " N must lie strictly inside " + designed + range +
                  ", or the vehicle cannot hold a depth",
              id};
    }
    case ReturnCode::NetForceTooSmall: {
      const bool low = m.net_buoyancy - c.thrust.min < c.thrust.max - m.net_buoyancy;
      return {tfield(low),
              designed + range + " leaves almost no net force " + (low ? "upwards" : "downwards") +
                  " against the net buoyancy " + format_number(m.net_buoyancy) + " N (below " +
                  format_number(kValidRange.min_net_force_ratio) + " of the thrust scale)",
              id};
    }
    default: return {request_field, message(code), code};
  }
}

}  // namespace heave::api
