// "controller" of a simulation request: the sliding-mode controller (with its uncertainty bounds) or the
// PID regulator or open-loop feedforward, read, resolved to the core's configs, and echoed in request form.
#include <cmath>
#include <string>

#include "heave/api/simulation_codec.hpp"
#include "heave/limits.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;
const ValidRange& R = kValidRange;
// kp [N/m], ki [N/(m s)], kd [N s/m]: above any gain a bandwidth of kMaxPidBandwidth derives on the
// heaviest vehicle (ki = a w^3 <= 1e5 kg x 1e9), so the echoed settings of every run replay it.
constexpr double kMaxPidGain = 1e15;
constexpr double kMaxPidBandwidth = 1e3;   // [rad/s]

void read_uncertainty(ObjectReader& smc, SettingsForm::UncertaintyGiven& u) {
  std::optional<ObjectReader> r = smc.object("uncertainty", Need::Optional);
  if (!r) return;
  u.inertia = r->number("inertia_kg", Need::Optional, {0}, {R.inertia_max}, "kg");
  u.drag = r->number("drag_kg_per_m", Need::Optional, {0}, {R.drag_max}, "kg/m");
  u.net_buoyancy = r->number("net_buoyancy_n", Need::Optional, {0}, {R.force}, "N");
  u.disturbance = r->number("disturbance_n", Need::Optional, {0}, {R.force}, "N");
  u.inertia_max = r->number("inertia_max_kg", Need::Optional, {R.inertia_min}, {2.0 * R.inertia_max}, "kg");
  u.eta = r->number("eta_m_s2", Need::Optional, {0}, {1e3}, "m/s^2");
  r->no_other_fields();
}

void read_sliding_mode(ObjectReader& r, SimulationRequest& req) {
  using S = SlidingModeController;
  S::Config& s = req.config.sliding_mode;
  s.lambda = r.number("lambda_per_s", Need::Optional, Bound::above(0), {1e6}, "1/s").value_or(s.lambda);
  if (const auto sw = r.choice("switching", Need::Optional, {"boundary_layer", "sign"})) {
    s.switching = *sw == "sign" ? S::Switching::Sign : S::Switching::BoundaryLayer;
  }
  if (s.switching == S::Switching::Sign) {
    r.not_applicable("boundary_layer_m_s", "applies to switching boundary_layer only");
  } else {
    s.boundary_layer =
        r.number("boundary_layer_m_s", Need::Optional, Bound::above(0), {R.velocity}, "m/s").value_or(s.boundary_layer);
  }
  if (const auto surface = r.choice("surface", Need::Optional, {"proportional", "integral"})) {
    s.surface = *surface == "integral" ? S::Surface::Integral : S::Surface::Proportional;
  }
  if (const auto gain = r.number("gain_n", Need::Optional, {0}, {R.force}, "N")) {
    s.gain_mode = S::GainMode::Fixed;
    s.gain = *gain;
  }
  read_uncertainty(r, req.form.uncertainty);
  r.no_other_fields();
}

void read_pid(ObjectReader& r, SimulationRequest& req) {
  PidController::Config& p = req.config.pid;
  SettingsForm& f = req.form;
  f.pid_bandwidth = r.number("bandwidth_rad_s", Need::Optional, Bound::above(0), {kMaxPidBandwidth}, "rad/s");
  f.pid_kp = r.number("kp_n_per_m", Need::Optional, {0}, {kMaxPidGain}, "N/m");
  f.pid_ki = r.number("ki_n_per_m_s", Need::Optional, {0}, {kMaxPidGain}, "N/(m s)");
  f.pid_kd = r.number("kd_n_s_per_m", Need::Optional, {0}, {kMaxPidGain}, "N s/m");
  if (r.has("bandwidth_rad_s") && (r.has("kp_n_per_m") || r.has("ki_n_per_m_s") || r.has("kd_n_s_per_m"))) {
    r.error("bandwidth_rad_s", "give either bandwidth_rad_s (a triple pole on the nominal model) or the gains "
                               "kp_n_per_m, ki_n_per_m_s, kd_n_s_per_m, not both", InputCode::NotApplicable);
  }
  using A = PidController::AntiWindup;
  if (const auto aw = r.choice("anti_windup", Need::Optional, {"none", "clamping", "back_calculation"})) {
    p.anti_windup = *aw == "none" ? A::None : *aw == "back_calculation" ? A::BackCalculation : A::Clamping;
  }
  if (p.anti_windup == A::BackCalculation) {
    f.tracking_gain = r.has("tracking_gain_per_s");
    p.tracking_gain = r.number("tracking_gain_per_s", Need::Optional, Bound::above(0), {1e6}, "1/s").value_or(0.0);
  } else {
    r.not_applicable("tracking_gain_per_s", "applies to anti_windup back_calculation only");
  }
  p.hover_feedforward = r.boolean("hover_feedforward", Need::Optional).value_or(p.hover_feedforward);
  p.trajectory_feedforward = r.boolean("trajectory_feedforward", Need::Optional).value_or(p.trajectory_feedforward);
  r.no_other_fields();
}

}  // namespace

void read_controller(ObjectReader& root, SimulationRequest& req) {
  std::optional<ObjectReader> r = root.object("controller", Need::Optional);
  if (!r) return;
  const auto kind = r->choice("kind", Need::Optional, {"sliding_mode", "pid", "feedforward"});
  if (kind) {
    req.config.controller = *kind == "pid" ? ControllerKind::Pid
                            : *kind == "feedforward" ? ControllerKind::Feedforward
                                                     : ControllerKind::SlidingMode;
  }
  const ControllerKind k = req.config.controller;
  if (k == ControllerKind::SlidingMode) {
    if (std::optional<ObjectReader> s = r->object("sliding_mode", Need::Optional)) read_sliding_mode(*s, req);
  } else {
    r->not_applicable("sliding_mode", "applies to kind sliding_mode only");
  }
  if (k == ControllerKind::Pid) {
    if (std::optional<ObjectReader> p = r->object("pid", Need::Optional)) read_pid(*p, req);
  } else {
    r->not_applicable("pid", "applies to kind pid only");
  }
  r->no_other_fields();
}

void resolve_controller(SimulationRequest& req) {
  SimulationConfig& c = req.config;
  const HeaveModel& m = c.nominal;
  const SettingsForm& f = req.form;
  const SettingsForm::UncertaintyGiven& g = f.uncertainty;
  Uncertainty& u = c.sliding_mode.uncertainty;
  u.inertia = g.inertia.value_or(kDefaultUncertaintyFraction * m.inertia);
  u.drag = g.drag.value_or(kDefaultUncertaintyFraction * m.drag);
  u.net_buoyancy = g.net_buoyancy.value_or(kDefaultUncertaintyFraction * std::abs(m.net_buoyancy));
  u.disturbance = g.disturbance.value_or(DisturbanceModel(c.disturbance).bound());
  u.inertia_max = g.inertia_max.value_or(m.inertia + u.inertia);  // the controller's own default, made explicit
  u.eta = g.eta.value_or(Uncertainty{}.eta);
  if (c.controller == ControllerKind::Pid) {
    PidController::Config& p = c.pid;
    if (f.pid_kp || f.pid_ki || f.pid_kd) {
      p.kp = f.pid_kp.value_or(0.0);
      p.ki = f.pid_ki.value_or(0.0);
      p.kd = f.pid_kd.value_or(0.0);
    } else {
      const PidController::Config tuned = PidController::Config::tuned(m, f.pid_bandwidth.value_or(kDefaultPidBandwidth));
      p.kp = tuned.kp;
      p.ki = tuned.ki;
      p.kd = tuned.kd;
    }
  }
}

void write_controller(JsonWriter& w, const SimulationConfig& c, const SettingsForm& /*form*/) {
  using S = SlidingModeController;
  w.begin_object();
  w.field("kind", name(c.controller));
  if (c.controller == ControllerKind::SlidingMode) {
    const S::Config& s = c.sliding_mode;
    const Uncertainty& u = s.uncertainty;
    w.key("sliding_mode").begin_object();
    w.field("lambda_per_s", s.lambda);
    w.field("switching", name(s.switching));
    if (s.switching == S::Switching::BoundaryLayer) w.field("boundary_layer_m_s", s.boundary_layer);
    w.field("surface", name(s.surface));
    if (s.gain_mode == S::GainMode::Fixed) w.field("gain_n", s.gain);
    w.key("uncertainty").begin_object();
    w.field("inertia_kg", u.inertia).field("drag_kg_per_m", u.drag).field("net_buoyancy_n", u.net_buoyancy);
    w.field("disturbance_n", u.disturbance).field("inertia_max_kg", u.inertia_max).field("eta_m_s2", u.eta);
    w.end_object();
    w.end_object();
  } else if (c.controller == ControllerKind::Pid) {
    const PidController::Config& p = c.pid;
    w.key("pid").begin_object();
    w.field("kp_n_per_m", p.kp).field("ki_n_per_m_s", p.ki).field("kd_n_s_per_m", p.kd);
    w.field("anti_windup", name(p.anti_windup));
    // With back-calculation, the tracking gain the controller uses, given or defaulted as PidController's
    // constructor does (core/src/pid.cpp): sqrt(ki/kd), else ki/kp. Omitted when it is 0 or above the
    // request's 1e6 1/s: the replay's default is then the same value again.
    if (p.anti_windup == PidController::AntiWindup::BackCalculation) {
      const double kt = p.tracking_gain > 0      ? p.tracking_gain
                        : p.kd > 0 && p.ki > 0   ? std::sqrt(p.ki / p.kd)
                        : p.kp > 0               ? p.ki / p.kp
                                                 : 0.0;
      if (kt > 0 && kt <= 1e6) w.field("tracking_gain_per_s", kt);
    }
    w.field("hover_feedforward", p.hover_feedforward).field("trajectory_feedforward", p.trajectory_feedforward);
    w.end_object();
  }
  w.end_object();
}

}  // namespace heave::api
