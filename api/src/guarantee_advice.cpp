// The guarantee's needs (core: guarantee_needs) as request changes a client can apply: each item names
// the failed condition, says in words what would make it hold, with the number, and lists the request
// fields (JSON pointers of the same request) and the values to give them.
#include "heave/api/guarantee_advice.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "heave/guarantee_advice.hpp"

namespace heave::api {
namespace {

using Value = std::variant<double, bool, std::string_view>;
struct Change {
  std::string_view field;
  Value value;
};
struct Item {
  std::string_view condition;
  std::string message;
  std::vector<Change> changes;
};

// Numbers in messages: the shortest text of the (already rounded) value, as in the JSON.
std::string num(double x) { return fmt::format("{}", x); }
// A sum of a setting and a rounded need, without the last-digit residue of the addition (-24.6, not
// -24.599999999999998): a micro-newton is far below anything the advice sizes.
double tidy(double x) { return std::round(x * 1e6) / 1e6; }

constexpr std::string_view kUncertainty = "/controller/sliding_mode/uncertainty/";

std::vector<Item> items(const SimulationRequest& req, const SlidingModeReport& report, const GuaranteeNeeds& n) {
  std::vector<Item> out;
  const SimulationConfig& cfg = req.config;
  if (n.fixed_gain_min) {
    out.push_back({"gain_covers_bounds",
                   "raise the fixed gain K to at least " + num(*n.fixed_gain_min) +
                       " N, what the uncertainty bounds need at the reference (or leave gain_n out: K from the bounds at every tick)",
                   {{"/controller/sliding_mode/gain_n", *n.fixed_gain_min}}});
  }
  {
    Item it{"bounds_cover_truth", "widen the uncertainty bounds to cover the true vehicle:", {}};
    const auto add = [&](const std::optional<double>& v, std::string_view field, std::string_view what, std::string_view unit) {
      if (!v) return;
      it.message += fmt::format("{} {} to at least {} {}", it.changes.empty() ? "" : ",", what, num(*v), unit);
      it.changes.push_back({field, *v});
    };
    static const std::string inertia = std::string(kUncertainty) + "inertia_kg", drag = std::string(kUncertainty) + "drag_kg_per_m",
                             buoyancy = std::string(kUncertainty) + "net_buoyancy_n", amax = std::string(kUncertainty) + "inertia_max_kg",
                             dist = std::string(kUncertainty) + "disturbance_n";
    add(n.inertia_bound_min, inertia, "the inertia bound", "kg");
    add(n.drag_bound_min, drag, "the drag bound", "kg/m");
    add(n.net_buoyancy_bound_min, buoyancy, "the net-buoyancy bound", "N");
    add(n.inertia_max_min, amax, "the largest inertia", "kg");
    add(n.disturbance_bound_min, dist, "the disturbance bound", "N (the disturbance's sure bound)");
    if (!it.changes.empty()) out.push_back(std::move(it));
  }
  if (n.use_boundary_layer) {
    out.push_back({report.sampling_fast_enough ? "starts_in_layer" : "sampling_fast_enough",
                   "use the boundary layer sat(s/phi): sign switching has no layer for the run to start in, and no sampled "
                   "controller keeps s = 0",
                   {{"/controller/sliding_mode/switching", std::string_view("boundary_layer")}}});
  }
  if (n.boundary_layer_min) {
    out.push_back({"starts_in_layer",
                   "widen the boundary layer phi to at least " + num(*n.boundary_layer_min) +
                       " m/s, so that the first tick's |s| and |e| are inside it (the error bound widens with it)",
                   {{"/controller/sliding_mode/boundary_layer_m_s", *n.boundary_layer_min}}});
  }
  if (n.controller_rate_min) {
    out.push_back({"sampling_fast_enough", "raise the controller rate to at least " + num(*n.controller_rate_min) + " Hz",
                   {{"/simulation/controller_rate_hz", *n.controller_rate_min}}});
  }
  if (n.controller_rate_min_synced) {
    Item it{"sampling_fast_enough", "or tick at the reference's thrust switches (sync_to_reference)", {{"/simulation/sync_to_reference", true}}};
    if (*n.controller_rate_min_synced > cfg.controller_rate) {
      it.message += " with the controller at " + num(*n.controller_rate_min_synced) + " Hz or more";
      it.changes.push_back({"/simulation/controller_rate_hz", *n.controller_rate_min_synced});
    }
    out.push_back(std::move(it));
  }
  if (n.remove_noise) out.push_back({"sensing_exact", "measure the depth without noise (the guarantee assumes exact depth)", {{"/sensor/noise_m", 0.0}}});
  if (n.remove_bias) out.push_back({"sensing_exact", "remove the depth sensor's bias", {{"/sensor/bias_m", 0.0}}});
  if (n.sample_every_tick) out.push_back({"sensing_exact", "sample the depth at every controller tick", {{"/sensor/rate_hz", 0.0}}});
  if (n.use_true_velocity) {
    out.push_back({"sensing_exact", "use true velocity (the estimator's lag is not in the bounds)",
                   {{"/estimator/kind", std::string_view("true_velocity")}}});
  }
  if (n.remove_lag) out.push_back({"actuator_ideal", "use a thruster without lag (time constant 0)", {{"/actuator/time_constant_s", 0.0}}});
  if (n.remove_rate_limit) out.push_back({"actuator_ideal", "use a thruster without a rate limit", {{"/actuator/rate_limit_n_per_s", 0.0}}});
  if (n.margin_increase) {
    const double d = *n.margin_increase;
    const ThrustLimits& u = req.mission.constraints.thrust;
    const ThrustForm& t = req.mission.thrust_form;
    if (t.actuator) {
      const double margin = round_up_significant(u.min - t.actuator_min + d);
      out.push_back({"command_within_actuator",
                     "leave " + num(margin) + " N of thrust margin (now " + num(u.min - t.actuator_min) +
                         " N): the command needs K beyond the feedforward; the plan gets slower",
                     {{"/thrust/margin_n", margin}}});
    } else {
      const double lo = tidy(u.min + d), hi = tidy(u.max - d);
      Item it{"command_within_actuator",
              "plan within designed bounds " + num(lo) + " .. " + num(hi) + " N, " + num(d) +
                  " N inside the actuator's range on each side: the command needs K beyond the feedforward; the plan gets slower",
              {{"/thrust/min_n", lo}, {"/thrust/max_n", hi}}};
      // Without actuator limits of its own the actuator is the designed range: the present bounds become it.
      if (!req.form.actuator_min) it.changes.push_back({"/actuator/min_n", u.min});
      if (!req.form.actuator_max) it.changes.push_back({"/actuator/max_n", u.max});
      out.push_back(std::move(it));
    }
  }
  if (n.margin_cannot_cover) {
    out.push_back({"command_within_actuator",
                   "no thrust margin covers the gain: even designed bounds closed around the hover thrust leave less margin than "
                   "K; narrow the uncertainty bounds (K is mostly da |z''| + db z'^2) or use a stronger thruster",
                   {}});
  }
  return out;
}

}  // namespace

void write_guarantee_advice(JsonWriter& w, const SimulationRequest& req, ReferenceChoice kind, const Reference& ref,
                            const SimulationResult& result) {
  // The same mission planned within other designed bounds (for the margin that covers the gain).
  const Redesign redesign = [&req, kind](const ThrustLimits& designed) -> std::optional<Reference> {
    SimulationRequest copy = req;
    copy.mission.reference = kind;
    copy.mission.constraints.thrust = designed;
    auto made = make_reference(copy);
    if (auto* r = std::get_if<Reference>(&made)) return std::move(*r);
    return std::nullopt;
  };
  const GuaranteeNeeds needs = guarantee_needs(ref, req.config, result, req.mission.constraints.thrust, redesign);
  w.key("advice").begin_array();
  for (const Item& it : items(req, result.sliding_mode, needs)) {
    w.begin_object().field("condition", it.condition).field("message", std::string_view(it.message));
    w.key("changes").begin_array();
    for (const Change& c : it.changes) {
      w.begin_object().field("field", c.field).key("value");
      std::visit([&](const auto& v) { w.value(v); }, c.value);
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array();
}

}  // namespace heave::api
