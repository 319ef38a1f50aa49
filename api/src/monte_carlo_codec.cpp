// "monte_carlo" of POST /api/v1/montecarlo and its response.
#include "heave/api/monte_carlo_codec.hpp"

#include <array>
#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/limits.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;

// In Metric order; the unit is part of the name. The steady-state error's statistics are of its
// magnitude (Metric::SteadyStateError is |e_ss|), hence "abs_".
constexpr std::array<std::string_view, kMetricCount> kSummaryKeys{
    "arrival_time_s",   "overshoot_m",        "max_error_m",        "rms_error_m",
    "abs_steady_state_error_m", "max_sliding_m_s", "time_saturated_s", "chattering_n_per_s",
    "thrust_impulse_n_s", "thrust_squared_n2_s", "max_velocity_estimate_error_m_s"};

void write_band(JsonWriter& w, const PercentileBand& b) {
  w.begin_object();
  w.key("p5").numbers(b.p5);
  w.key("p50").numbers(b.p50);
  w.key("p95").numbers(b.p95);
  w.end_object();
}

void write_monte_carlo_settings(JsonWriter& w, const MonteCarloConfig& mc) {
  w.begin_object();
  w.field("runs", static_cast<long long>(mc.runs)).field("seed", mc.seed).field("sampling", name(mc.sampling));
  w.key("spread").begin_object();
  w.field("inertia_fraction", mc.spread.inertia).field("drag_fraction", mc.spread.drag);
  w.field("net_buoyancy_n", mc.spread.net_buoyancy);
  w.end_object();
  w.field("vary_disturbance", mc.vary_disturbance).field("vary_noise", mc.vary_noise);
  w.field("worst_by", summary_key(mc.worst_by)).field("band_points", static_cast<long long>(mc.band_points));
  w.end_object();
}

void write_worst(JsonWriter& w, const MonteCarloRequest& req, const MonteCarloResult& r) {
  const MonteCarloResult::Worst& worst = r.worst;
  const RunInputs& in = worst.inputs;
  w.begin_object();
  w.field("index", static_cast<long long>(worst.index)).field("by", summary_key(req.config.worst_by));
  w.key("inputs").begin_object();
  w.field("seed", in.seed);
  w.key("plant");
  write_model(w, in.plant);
  w.field("sine_phase_rad", in.sine_phase).field("disturbance_seed", in.disturbance_seed).field("noise_seed", in.noise_seed);
  w.end_object();
  w.key("metrics");
  write_metrics(w, worst.metrics);
  if (worst.sliding_mode.valid) {
    w.key("sliding_mode");
    write_sliding_mode(w, worst.sliding_mode);
  }
  // A complete /simulate request: POSTed there it gives this run's metrics, bit for bit.
  w.key("replay").begin_object();
  write_mission_fields(w, req.simulation.mission, true);
  write_settings_fields(w, worst.config, req.simulation.form, true);
  w.end_object();
  w.end_object();
}

}  // namespace

std::string_view summary_key(Metric m) {
  const auto i = static_cast<std::size_t>(m);
  return i < kSummaryKeys.size() ? kSummaryKeys[i] : "unknown";
}

void read_monte_carlo(ObjectReader& root, MonteCarloRequest& req) {
  MonteCarloConfig& mc = req.config;
  mc.runs = kDefaultMonteCarloRuns;
  mc.band_points = kDefaultBandPoints;
  mc.spread = ParameterSpread::relative(req.simulation.mission.model, kDefaultUncertaintyFraction);
  mc.threads = 0;  // every core: the numbers do not depend on it
  std::optional<ObjectReader> r = root.object("monte_carlo", Need::Optional);
  if (!r) return;
  mc.runs = r->integer("runs", Need::Optional, 1, kMaxMonteCarloRuns).value_or(mc.runs);
  mc.seed = r->seed("seed", Need::Optional).value_or(mc.seed);
  if (const auto s = r->choice("sampling", Need::Optional, {"uniform", "corners"})) {
    mc.sampling = *s == "corners" ? Sampling::Corners : Sampling::Uniform;
  }
  if (std::optional<ObjectReader> s = r->object("spread", Need::Optional)) {
    const Bound below_one{1.0, false};
    mc.spread.inertia = s->number("inertia_fraction", Need::Optional, {0}, below_one, "").value_or(mc.spread.inertia);
    mc.spread.drag = s->number("drag_fraction", Need::Optional, {0}, below_one, "").value_or(mc.spread.drag);
    mc.spread.net_buoyancy =
        s->number("net_buoyancy_n", Need::Optional, {0}, {kValidRange.force}, "N").value_or(mc.spread.net_buoyancy);
    s->no_other_fields();
  }
  mc.vary_disturbance = r->boolean("vary_disturbance", Need::Optional).value_or(mc.vary_disturbance);
  mc.vary_noise = r->boolean("vary_noise", Need::Optional).value_or(mc.vary_noise);
  if (const auto by = r->choice("worst_by", Need::Optional, kSummaryKeys)) {
    for (std::size_t m = 0; m < kMetricCount; ++m) {
      if (kSummaryKeys[m] == *by) mc.worst_by = static_cast<Metric>(m);
    }
  }
  mc.band_points = read_point_count(*r, "band_points", mc.band_points, kMaxBandPoints,
                                    "the bands include the start and the end");
  if (std::optional<ObjectReader> s = r->object("shard", Need::Optional)) {
    // Shard index of count: the runs floor(index runs / count) .. floor((index + 1) runs / count) - 1.
    const auto count = s->integer("count", Need::Required, 1, kMaxMonteCarloRuns);
    const auto index = s->integer("index", Need::Required, 0, kMaxMonteCarloRuns - 1);
    if (count && *count > mc.runs) {
      s->error("count", "a campaign of " + std::to_string(mc.runs) + " runs has at most " + std::to_string(mc.runs) +
                            " shards; " + std::to_string(*count) + " given");
    } else if (count && index && *index >= *count) {
      s->error("index", "the shards of " + std::to_string(*count) + " are 0 to " + std::to_string(*count - 1) + "; " +
                            std::to_string(*index) + " given");
    } else if (count && index) {
      mc.shard = {*index, *count};
    }
    req.sharded = true;
    s->no_other_fields();
  }
  if (static_cast<double>(mc.runs) * static_cast<double>(mc.band_points) > static_cast<double>(kMaxBandSamples)) {
    r->error("band_points", "runs x band_points = " + std::to_string(mc.runs) + " x " + std::to_string(mc.band_points) +
                                " = " + std::to_string(mc.runs * mc.band_points) + " band samples; the limit is " +
                                std::to_string(kMaxBandSamples) + ": fewer band points or fewer runs",
             InputCode::TooExpensive);
  }
  r->no_other_fields();
}

std::optional<FieldError> check_monte_carlo(const MonteCarloRequest& req, const Reference& ref) {
  // A shard costs its own runs.
  const MonteCarloShard& shard = req.config.shard;
  const std::int64_t runs = shard.end_run(req.config.runs) - shard.first_run(req.config.runs);
  if (weighted_steps(req.config.base, ref) * static_cast<double>(runs) > static_cast<double>(kMaxMonteCarloPlantSteps)) {
    return cost_error(req.simulation, ref, runs, kMaxMonteCarloPlantSteps);
  }
  if (const ConfigCheck k = validate(ref, req.config); !k.ok()) return config_error(k.field, k.code, req.simulation, ref);
  return std::nullopt;
}

std::string monte_carlo_response(const MonteCarloRequest& req, const Reference& ref, const MonteCarloResult& r) {
  const bool smc = req.config.base.controller == ControllerKind::SlidingMode;
  JsonWriter w;
  w.begin_object();
  w.field("runs", r.runs.size()).field("threads", r.threads);
  w.field("arrived", static_cast<long long>(r.arrived)).field("saturated", static_cast<long long>(r.saturated));
  if (smc) {
    w.field("error_bound_m", r.worst.sliding_mode.error_bound);  // phi/lambda: the same for every run
    w.field("bound_held", static_cast<long long>(r.bound_held));
    w.field("guarantee_applies", static_cast<long long>(r.guarantee_applies));
  }
  w.key("reference");
  write_reference(w, req.simulation.mission.reference, ref, req.simulation);
  w.key("summary").begin_object();
  for (const MetricSummary& s : r.summary) {
    w.key(summary_key(s.metric)).begin_object();
    // A run that never arrived makes the arrival-time statistics above it infinite: omitted.
    const std::pair<const char*, double> stats[] = {{"min", s.min}, {"mean", s.mean}, {"p50", s.p50}, {"p95", s.p95}, {"max", s.max}};
    for (const auto& [key, v] : stats) {
      if (std::isfinite(v)) w.field(key, v);
    }
    w.end_object();
  }
  w.end_object();
  w.key("worst");
  write_worst(w, req, r);
  if (r.bands.size() > 0) {
    w.key("bands").begin_object();
    w.field("count", r.bands.size());
    w.key("time_s").numbers(r.bands.time);
    w.key("depth_m");
    write_band(w, r.bands.depth);
    w.key("error_m");
    write_band(w, r.bands.error);
    w.key("thrust_applied_n");
    write_band(w, r.bands.thrust_applied);
    w.end_object();
  }
  if (req.config.base.power) {
    // The energy's percentiles over the runs, with the envelope's rule (rank p (n - 1)).
    std::vector<double> energy;
    for (const MonteCarloRun& run : r.runs) energy.push_back(run.metrics.energy_wh.value_or(0.0));
    const DepthPercentiles e = percentiles(energy);
    w.key("energy_wh").begin_object();
    w.field("min", e.min).field("p5", e.p5).field("p50", e.p50).field("p95", e.p95).field("max", e.max);
    w.end_object();
  }
  if (const auto& env = req.simulation.mission.envelope) {
    w.key("envelope");
    write_monte_carlo_envelope(w, *env, envelope_statistics(env->envelope, r.runs, env->max_breach_probability));
  }
  w.key("settings").begin_object();
  write_settings_fields(w, req.config.base, req.simulation.form, false);
  w.key("monte_carlo");
  write_monte_carlo_settings(w, req.config);
  w.end_object();
  w.end_object();
  return w.take();
}

}  // namespace heave::api
