#include "heave/api/envelope_codec.hpp"

#include <algorithm>
#include <cmath>

#include "heave/limits.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;
const ValidRange& R = kValidRange;

std::string metres(double v) { return format_number(v) + " m"; }

// The limit's name as the request gives it.
std::string deep_limit_name(const Envelope& e) {
  return e.seabed_binds() ? (e.min_altitude > 0 ? "seabed_depth_m less min_altitude_m" : "seabed_depth_m")
                          : "max_depth_m";
}

FieldError violated(const Envelope& env, const EnvelopeBreach& b, std::string field, const std::string& what) {
  const std::string side =
      b.deep ? "deeper than the envelope's deepest allowed depth " + metres(b.limit) + " (" + deep_limit_name(env) + ")"
             : "shallower than the envelope's min_depth_m " + metres(b.limit);
  FieldError e{std::move(field), what + " " + metres(b.depth) + ", " + side, ReturnCode::EnvelopeViolated};
  e.depth_m = b.depth;
  e.limit_m = b.limit;
  return e;
}

std::optional<FieldError> start_outside(const Envelope& env, double depth) {
  if (env.contains(depth)) return std::nullopt;
  const bool deep = depth > env.deepest();
  return violated(env, {deep, depth, deep ? env.deepest() : env.min_depth}, "/start/depth_m",
                  "the start depth lies outside the envelope:");
}

void write_bounds(JsonWriter& w, const Envelope& e) {
  if (std::isfinite(e.min_depth)) w.field("min_depth_m", e.min_depth);
  if (std::isfinite(e.max_depth)) w.field("max_depth_m", e.max_depth);
  if (std::isfinite(e.seabed_depth)) w.field("seabed_depth_m", e.seabed_depth).field("min_altitude_m", e.min_altitude);
}

void write_extremes(JsonWriter& w, const Envelope& e, const DepthExtremes& x) {
  if (std::isfinite(e.deepest())) w.field("deepest_allowed_m", e.deepest());
  w.field("shallowest_m", x.shallowest).field("deepest_m", x.deepest);
}

void write_percentiles(JsonWriter& w, const DepthPercentiles& p) {
  w.begin_object()
      .field("min", p.min)
      .field("p5", p.p5)
      .field("p50", p.p50)
      .field("p95", p.p95)
      .field("max", p.max)
      .end_object();
}

}  // namespace

std::optional<EnvelopeRequest> read_envelope(ObjectReader& root, bool monte_carlo) {
  std::optional<ObjectReader> r = root.object("envelope", Need::Optional);
  if (!r) return std::nullopt;
  EnvelopeRequest out;
  Envelope& e = out.envelope;
  const std::size_t before = r->errors().size();
  const auto lo = r->number("min_depth_m", Need::Optional, {-R.depth}, {R.depth}, "m");
  const auto hi = r->number("max_depth_m", Need::Optional, {-R.depth}, {R.depth}, "m");
  const auto seabed = r->number("seabed_depth_m", Need::Optional, {-R.depth}, {R.depth}, "m");
  std::optional<double> altitude;
  if (r->has("seabed_depth_m")) {
    altitude = r->number("min_altitude_m", Need::Optional, {0}, {2 * R.depth}, "m");
  } else {
    r->not_applicable("min_altitude_m", "needs seabed_depth_m, the depth the altitude is measured from");
  }
  if (monte_carlo) {
    out.max_breach_probability = r->number("max_breach_probability", Need::Optional, Bound::above(0), {1}, "");
  } else {
    r->not_applicable("max_breach_probability", "applies to a Monte-Carlo (POST /api/v1/montecarlo) only");
  }
  r->no_other_fields();
  if (r->errors().size() != before) return std::nullopt;
  if (!lo && !hi && !seabed) {
    r->error("", "give at least one of min_depth_m, max_depth_m and seabed_depth_m", InputCode::Required);
    return std::nullopt;
  }
  e.min_depth = lo.value_or(-kInfinity);
  e.max_depth = hi.value_or(kInfinity);
  e.seabed_depth = seabed.value_or(kInfinity);
  e.min_altitude = altitude.value_or(0.0);
  const ErrorCode code = ReturnCode::EnvelopeInvalid;
  if (lo && hi && !(*hi > *lo)) {
    r->error("max_depth_m", "must be deeper than min_depth_m " + metres(*lo) + " (got " + metres(*hi) + ")", code);
    return std::nullopt;
  }
  if (seabed && !(e.seabed_depth - e.min_altitude > e.min_depth)) {
    r->error(altitude && *altitude > 0 ? "min_altitude_m" : "seabed_depth_m",
             "the seabed at " + metres(*seabed) + " less the altitude " + metres(e.min_altitude) +
                 " leaves no depth below min_depth_m " + metres(e.min_depth),
             code);
    return std::nullopt;
  }
  if (e.validate() != ReturnCode::Ok) {  // not reached: the reads above check every part of it
    r->error("", message(e.validate()), code);
    return std::nullopt;
  }
  return out;
}

std::optional<FieldError> envelope_error(const Envelope& env, const Plan& plan, const std::string& target_field) {
  if (auto e = start_outside(env, plan.start().depth)) return e;
  const auto b = breach(env, depth_extremes(plan));
  if (!b) return std::nullopt;
  // The breach is the target's when the target itself lies beyond the bound passed (the deep side is
  // reported first, so a deep overshoot on the way to a target above min_depth is the start's).
  const double target = plan.target_depth();
  const bool target_beyond = b->deep ? target > b->limit : target < b->limit;
  if (target_beyond)
    return violated(env, *b, target_field, "the target lies outside the envelope: the plan would reach");
  // The target is inside that bound: the start's motion carries the vehicle out before any thrust
  // within the designed bounds can stop it.
  return violated(env, *b, "/start/velocity_m_s",
                  "moving at " + format_number(plan.start().velocity) +
                      " m/s, the vehicle cannot stop within the designed thrust before it reaches");
}

std::optional<FieldError> envelope_error(const Envelope& env, const Schedule& schedule) {
  const auto legs = schedule.legs();
  if (legs.empty()) return std::nullopt;
  if (auto e = start_outside(env, legs.front().plan.start().depth)) return e;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string field = json_pointer("/legs", i) + "/target_depth_m";
    if (auto e = envelope_error(env, legs[i].plan, field)) {
      e->leg = i;
      e->message = "leg " + std::to_string(i) + ": " + e->message;
      return e;
    }
  }
  return std::nullopt;
}

std::optional<FieldError> envelope_error(const Envelope& env, double start_depth, double target_depth) {
  if (auto e = start_outside(env, start_depth)) return e;
  const DepthExtremes x{std::min(start_depth, target_depth), std::max(start_depth, target_depth)};
  if (const auto b = breach(env, x)) {
    return violated(env, *b, "/target_depth_m", "the target lies outside the envelope: the move would reach");
  }
  return std::nullopt;
}

void write_envelope_fields(JsonWriter& w, const EnvelopeRequest& e) {
  w.key("envelope").begin_object();
  write_bounds(w, e.envelope);
  w.end_object();
}

void write_planned_envelope(JsonWriter& w, const EnvelopeRequest& e, const DepthExtremes& x) {
  w.begin_object();
  write_bounds(w, e.envelope);
  write_extremes(w, e.envelope, x);
  w.end_object();
}

void write_simulated_envelope(JsonWriter& w, const EnvelopeRequest& e, const DepthExtremes& x) {
  w.begin_object();
  write_bounds(w, e.envelope);
  write_extremes(w, e.envelope, x);
  const auto b = breach(e.envelope, x);
  w.field("breached", b.has_value());
  if (b) {
    w.key("breach").begin_object();
    w.field("side", b->deep ? "deep" : "shallow").field("depth_m", b->depth).field("limit_m", b->limit);
    w.end_object();
  }
  w.end_object();
}

void write_run_envelope(JsonWriter& w, const std::optional<EnvelopeRequest>& e, const Metrics& m) {
  if (!e) return;
  w.key("envelope");
  write_simulated_envelope(w, *e, {m.shallowest_depth, m.deepest_depth});
}

void write_monte_carlo_envelope(JsonWriter& w, const EnvelopeRequest& e, const EnvelopeStatistics& s) {
  w.begin_object();
  write_bounds(w, e.envelope);
  if (std::isfinite(e.envelope.deepest())) w.field("deepest_allowed_m", e.envelope.deepest());
  w.field("runs", static_cast<long long>(s.runs)).field("breached_runs", static_cast<long long>(s.breached));
  w.key("breach_probability").begin_object();
  w.field("estimate", s.breach_probability.estimate);
  w.field("lower", s.breach_probability.lower).field("upper", s.breach_probability.upper);
  w.field("confidence", 0.95).field("method", "wilson");
  w.end_object();
  if (e.max_breach_probability && s.below_max) {
    w.field("max_breach_probability", *e.max_breach_probability);
    w.field("below_max", name(*s.below_max));
    w.field("runs_for_yes_without_breach",
            static_cast<long long>(runs_for_yes_without_breach(*e.max_breach_probability)));
  }
  w.key("deepest_m");
  write_percentiles(w, s.deepest);
  w.key("shallowest_m");
  write_percentiles(w, s.shallowest);
  w.end_object();
}

}  // namespace heave::api
