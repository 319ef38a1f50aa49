#include "heave/api/power_codec.hpp"

#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/limits.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;
const ValidRange& R = kValidRange;

std::optional<PowerModel> read_power(ObjectReader& root) {
  std::optional<ObjectReader> p = root.object("power", Need::Optional);
  if (!p) return std::nullopt;
  const std::size_t before = root.errors().size();
  PowerModel m;
  m.hotel = p->number("hotel_w", Need::Optional, {0}, {R.power}, "W").value_or(m.hotel);
  std::optional<ObjectReader> t = p->object("thrusters", Need::Required);
  if (t && t->is_object()) {
    if (t->has("table")) {
      m.kind = PowerModel::Thrusters::Table;
      t->not_applicable("disk_area_m2", "give a table or momentum theory (disk_area_m2, efficiency), not both");
      t->not_applicable("efficiency", "give a table or momentum theory (disk_area_m2, efficiency), not both");
      t->not_applicable("water_density_kg_m3", "applies to momentum theory, not to a table");
      const std::string at = t->pointer_of("table");
      if (const Json* table = t->array("table", Need::Required, kMaxPowerTablePoints)) {
        if (table->size() < 2) t->error("table", "needs at least two points [thrust_n, electrical_w]", InputCode::Size);
        for (std::size_t i = 0; i < table->size(); ++i) {
          const Json& row = (*table)[i];
          const std::string where = json_pointer(at, i);
          if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number()) {
            root.errors().push_back({where, "must be a pair of numbers [thrust_n, electrical_w]", InputCode::Type});
            continue;
          }
          const double u = row[0].get<double>(), w = row[1].get<double>();
          if (!(std::abs(u) <= R.force)) {
            root.errors().push_back(
                {json_pointer(where, 0), "thrust must be within +-" + format_number(R.force) + " N", InputCode::Range});
          } else if (!(w >= 0 && w <= R.power)) {
            root.errors().push_back({json_pointer(where, 1),
                                     "electrical power must be between 0 and " + format_number(R.power) + " W (got " +
                                         format_number(w) + ")",
                                     InputCode::Range});
          } else if (!m.table.empty() && !(u > m.table.back().thrust)) {
            root.errors().push_back({json_pointer(where, 0),
                                     "thrusts must be strictly increasing (" + format_number(u) + " N after " +
                                         format_number(m.table.back().thrust) + " N)",
                                     ReturnCode::PowerModelInvalid});
          }
          m.table.push_back({u, w});
        }
      }
    } else {
      m.kind = PowerModel::Thrusters::MomentumTheory;
      if (const auto a = t->number("disk_area_m2", Need::Required, Bound::above(0), {R.disk_area}, "m^2"))
        m.disk_area = *a;
      if (const auto e = t->number("efficiency", Need::Required, Bound::above(0), {1}, "")) m.efficiency = *e;
      m.water_density = t->number("water_density_kg_m3", Need::Optional, Bound::above(0), {R.water_density}, "kg/m^3")
                            .value_or(m.water_density);
    }
    t->no_other_fields();
  }
  p->no_other_fields();
  if (root.errors().size() != before) return std::nullopt;
  return m;
}

}  // namespace

void read_energy(ObjectReader& root, EnergyRequest& out, bool objective, bool battery, const std::string& why) {
  const bool had_power = root.has("power");
  out.power = read_power(root);
  if (!battery) {
    const std::string no =
        "applies to /plan and /schedule; a simulation reports the energy it used (metrics.energy_wh)";
    root.not_applicable("battery_wh", no);
    root.not_applicable("battery_reserve_fraction", no);
  } else {
    out.battery_wh = root.number("battery_wh", Need::Optional, Bound::above(0), {R.energy}, "Wh");
  }
  if (!battery) {
  } else if (root.has("battery_wh")) {
    out.reserve_fraction = root.number("battery_reserve_fraction", Need::Optional, {0}, {1.0, false}, "").value_or(0.0);
  } else {
    root.not_applicable("battery_reserve_fraction", "needs battery_wh, the capacity it is a fraction of");
  }
  if (objective) {
    const auto o = root.choice("objective", Need::Optional, {"time", "energy"});
    if (o && *o == "energy") out.objective = Objective::Energy;
  } else {
    root.not_applicable("objective", why);
  }
  if (!had_power) {
    if (battery && root.has("battery_wh"))
      root.error("battery_wh", "needs a power model (power) to estimate the energy", InputCode::Required);
    if (out.objective == Objective::Energy)
      root.error("objective", "energy needs a power model (power)", InputCode::Required);
  }
}

void check_power_range(const EnergyRequest& e, const ThrustLimits& range, const std::string& what,
                       std::vector<FieldError>& errors) {
  if (!e.power) return;
  // The core's rules (PowerModel::validate) decide; the reader above has already named the field of
  // every rule but the coverage, so another code here is a reader that missed a rule.
  const ReturnCode code = e.power->validate(range);
  if (code == ReturnCode::Ok) return;
  if (code != ReturnCode::PowerTableTooNarrow) {
    errors.push_back({"/power", message(code), code});
    return;
  }
  const auto& t = e.power->table;
  errors.push_back({"/power/thrusters/table",
                    "covers thrusts [" + format_number(t.front().thrust) + ", " + format_number(t.back().thrust) +
                        "] N, not " + what + " [" + format_number(range.min) + ", " + format_number(range.max) + "] N",
                    ReturnCode::PowerTableTooNarrow});
}

void write_power_request(JsonWriter& w, const EnergyRequest& e) {
  if (!e.power) return;
  const PowerModel& p = *e.power;
  w.key("power").begin_object().field("hotel_w", p.hotel);
  w.key("thrusters").begin_object();
  if (p.kind == PowerModel::Thrusters::Table) {
    w.key("table").begin_array();
    for (const PowerPoint& q : p.table) w.begin_array().value(q.thrust).value(q.power).end_array();
    w.end_array();
  } else {
    w.field("disk_area_m2", p.disk_area)
        .field("efficiency", p.efficiency)
        .field("water_density_kg_m3", p.water_density);
  }
  w.end_object().end_object();
  if (e.objective == Objective::Energy) w.field("objective", "energy");
}

void write_battery(JsonWriter& w, double capacity, double reserve_fraction, std::span<const double> legs_wh) {
  const double reserve = capacity * reserve_fraction;
  double required = 0;
  for (const double e : legs_wh) required += e;
  w.begin_object();
  w.field("capacity_wh", capacity).field("reserve_fraction", reserve_fraction).field("reserve_wh", reserve);
  w.field("usable_wh", capacity - reserve).field("required_wh", required);
  w.field("fits", required <= capacity - reserve).field("remaining_wh", capacity - required);
  w.key("remaining_after_legs_wh").begin_array();
  double left = capacity;
  for (const double e : legs_wh) w.value(left -= e);
  w.end_array();
  w.end_object();
}

}  // namespace heave::api
