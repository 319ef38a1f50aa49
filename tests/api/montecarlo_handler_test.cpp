// POST /api/v1/montecarlo through its handler: the answer is run_monte_carlo()'s, bit for bit; the
// worst run's replay document, POSTed to /simulate, gives its metrics exactly; infinite statistics are
// omitted; the defaults are the documented ones; every field is checked.
#include <gtest/gtest.h>

#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/api/monte_carlo_codec.hpp"
#include "heave/api/monte_carlo_shards.hpp"
#include "heave/monte_carlo.hpp"
#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::BadField;
using test::json;
using test::kRemus;

json noisy_request() {
  json req = test::simulation_request();
  req["sensor"] = {{"noise_m", 0.001}};
  req["estimator"] = {{"bandwidth_rad_s", 8.0}};
  req["disturbance"] = {{"sine", {{"amplitude_n", 1.5}, {"frequency_hz", 0.1}}}, {"random", {{"rms_n", 0.3}}}};
  req["monte_carlo"] = {{"runs", 24}, {"seed", 7}, {"band_points", 30}, {"worst_by", "rms_error_m"},
                        {"spread", {{"inertia_fraction", 0.2}, {"drag_fraction", 0.25}, {"net_buoyancy_n", 2.0}}}};
  return req;
}

void expect_band(const json& j, const PercentileBand& b) {
  test::expect_column(j["p5"], b.p5, "p5");
  test::expect_column(j["p50"], b.p50, "p50");
  test::expect_column(j["p95"], b.p95, "p95");
}

// POST /montecarlo with "shard" answers a partial; merge_montecarlo() of the K partials (any order) is
// the unsharded answer except "threads", for K = 1, 2, 5 and 24 (one run each), envelope statistics
// and energy percentiles included (breaches, depth and energy percentiles come from every run's
// metrics); the shard's cost is its own runs; bad shards are refused at their field.
TEST(MonteCarloHandler, ShardsMergeIntoTheUnshardedAnswer) {
  json campaign = noisy_request();
  campaign["envelope"] = {{"max_depth_m", 2.004}, {"max_breach_probability", 0.5}};
  // A power model: every run's energy_wh goes through the partials and its percentiles through the merge.
  campaign["power"] = {{"hotel_w", 40},
                       {"thrusters", {{"disk_area_m2", 0.005}, {"efficiency", 0.5}}}};
  json whole = test::answer(handle_montecarlo, campaign);
  whole.erase("threads");
  ASSERT_TRUE(whole.contains("envelope"));
  ASSERT_TRUE(whole.contains("energy_wh"));
  EXPECT_LT(whole["energy_wh"]["min"].get<double>(), whole["energy_wh"]["max"].get<double>());
  const json& breached = whole["envelope"]["breached_runs"];
  ASSERT_TRUE(breached.is_number_integer());
  EXPECT_GT(breached.get<int>(), 0);  // some runs breach and some do not: the merge must count them
  EXPECT_LT(breached.get<int>(), 24);
  for (const int k : {1, 2, 5, 24}) {
    SCOPED_TRACE(std::to_string(k) + " shards");
    std::vector<std::string> parts;
    for (int i = k - 1; i >= 0; --i) {
      json req = campaign;
      req["monte_carlo"]["shard"] = {{"index", i}, {"count", k}};
      const Response r = handle_montecarlo(req.dump());
      ASSERT_EQ(r.status, 200) << r.body;
      const json p = json::parse(r.body);
      EXPECT_EQ(p["partial"]["first_run"], i * 24 / k);
      EXPECT_FALSE(p["request"]["monte_carlo"].contains("shard"));
      parts.push_back(r.body);
    }
    const Response merged = merge_montecarlo(parts);
    ASSERT_EQ(merged.status, 200) << merged.body;
    json m = json::parse(merged.body);
    EXPECT_EQ(m["threads"].get<int>() >= k, true);
    m.erase("threads");
    EXPECT_EQ(m, whole);
    if (k == 5) {
      parts.pop_back();
      EXPECT_EQ(merge_montecarlo(parts).status, 422);  // one shard missing
      parts.push_back(parts.front());
      EXPECT_EQ(merge_montecarlo(parts).status, 422);  // one twice
    }
  }
  const auto field = [](const json& req) {
    const json p = test::refusal(handle_montecarlo, req);
    return p["errors"][0]["field"].get<std::string>();
  };
  json bad = noisy_request();
  bad["monte_carlo"]["shard"] = {{"index", 3}, {"count", 3}};
  EXPECT_EQ(field(bad), "/monte_carlo/shard/index");
  bad["monte_carlo"]["shard"] = {{"index", 0}, {"count", 25}};
  EXPECT_EQ(field(bad), "/monte_carlo/shard/count");
  // One shard of all the runs costs the whole campaign: 10000 runs of 60 s, 6e8 plant steps.
  json big = test::simulation_request();
  big["monte_carlo"] = {{"runs", 10000}, {"band_points", 0}, {"shard", {{"index", 0}, {"count", 1}}}};
  big["simulation"] = {{"horizon_s", 60}};
  EXPECT_EQ(field(big), "/monte_carlo/runs");
}

// Back-calculation's tracking gain is echoed in the settings when it defaulted (sqrt(ki/kd) from the
// tuned gains, ki/kp without kd) or was given, so the settings say which controller flew; the
// settings, sent again, replay the same runs.
TEST(MonteCarloHandler, BackCalculationEchoesTheTrackingGainItUsed) {
  json req = noisy_request();
  req["monte_carlo"] = {{"runs", 2}, {"band_points", 0}};
  req["controller"] = {{"kind", "pid"}, {"pid", {{"anti_windup", "back_calculation"}}}};
  const json res = test::answer(handle_montecarlo, req);
  const json& pid = res["settings"]["controller"]["pid"];
  ASSERT_TRUE(pid.contains("tracking_gain_per_s")) << pid.dump();
  EXPECT_DOUBLE_EQ(pid["tracking_gain_per_s"].get<double>(),
                   std::sqrt(pid["ki_n_per_m_s"].get<double>() / pid["kd_n_s_per_m"].get<double>()));
  json again = req;
  again["controller"] = res["settings"]["controller"];
  EXPECT_EQ(test::answer(handle_montecarlo, again)["summary"], res["summary"]);
  req["controller"]["pid"] = {{"anti_windup", "back_calculation"}, {"kp_n_per_m", 400}, {"ki_n_per_m_s", 60}};
  EXPECT_EQ(test::answer(handle_montecarlo, req)["settings"]["controller"]["pid"]["tracking_gain_per_s"], 60.0 / 400.0);
  req["controller"]["pid"]["tracking_gain_per_s"] = 0.75;
  EXPECT_EQ(test::answer(handle_montecarlo, req)["settings"]["controller"]["pid"]["tracking_gain_per_s"], 0.75);
  req["controller"]["pid"] = {{"anti_windup", "clamping"}};
  EXPECT_FALSE(test::answer(handle_montecarlo, req)["settings"]["controller"]["pid"].contains("tracking_gain_per_s"));
}

TEST(MonteCarloHandler, AnswerEqualsRunMonteCarloBitForBit) {
  const json res = test::answer(handle_montecarlo, noisy_request());
  MonteCarloConfig mc;
  SimulationConfig& c = mc.base;
  c.plant = kRemus;
  c.nominal = kRemus;
  c.actuator = {-40, 40, 0, 0};
  c.sensor.noise = 0.001;
  c.estimator.bandwidth = 8;
  c.disturbance.sine = {1.5, 0.1, 0.0};
  c.disturbance.random.rms = 0.3;
  c.sliding_mode.uncertainty = Uncertainty::relative(kRemus, 0.3, DisturbanceModel(c.disturbance).bound());
  c.series_points = 40;
  mc.runs = 24;
  mc.seed = 7;
  mc.band_points = 30;
  mc.worst_by = Metric::RmsError;
  mc.spread = {0.2, 0.25, 2.0};
  mc.threads = 1;
  const MonteCarloResult r = run_monte_carlo(Reference(test::remus_plan(2.0, 20.0)), mc);
  ASSERT_TRUE(r.ok()) << static_cast<int>(r.code) << " " << r.field;
  EXPECT_EQ(res["runs"], 24);
  EXPECT_EQ(res["arrived"], r.arrived);
  EXPECT_EQ(res["saturated"], r.saturated);
  EXPECT_EQ(res["bound_held"], r.bound_held);
  EXPECT_EQ(res["guarantee_applies"], r.guarantee_applies);
  // The bound every run is held to: the controller's phi/lambda (defaults 0.02 m/s and 1/s).
  EXPECT_EQ(res["error_bound_m"].get<double>(), r.worst.sliding_mode.error_bound);
  EXPECT_DOUBLE_EQ(res["error_bound_m"].get<double>(), 0.02);
  ASSERT_EQ(res["summary"].size(), kMetricCount);
  for (const MetricSummary& s : r.summary) {
    const json& j = res["summary"][std::string(summary_key(s.metric))];
    for (const auto& [key, v] : {std::pair<const char*, double>{"min", s.min}, {"mean", s.mean}, {"p50", s.p50},
                                 {"p95", s.p95}, {"max", s.max}}) {
      ASSERT_EQ(j.contains(key), std::isfinite(v)) << summary_key(s.metric) << " " << key;
      if (std::isfinite(v)) {
        EXPECT_EQ(j[key].get<double>(), v) << summary_key(s.metric) << " " << key;
      }
    }
  }
  const json& w = res["worst"];
  EXPECT_EQ(w["index"], r.worst.index);
  EXPECT_EQ(w["by"], "rms_error_m");
  EXPECT_EQ(w["inputs"]["seed"].get<std::uint64_t>(), r.worst.inputs.seed);
  EXPECT_EQ(w["inputs"]["plant"]["inertia_kg"].get<double>(), r.worst.inputs.plant.inertia);
  EXPECT_EQ(w["inputs"]["plant"]["drag_kg_per_m"].get<double>(), r.worst.inputs.plant.drag);
  EXPECT_EQ(w["inputs"]["plant"]["net_buoyancy_n"].get<double>(), r.worst.inputs.plant.net_buoyancy);
  EXPECT_EQ(w["inputs"]["sine_phase_rad"].get<double>(), r.worst.inputs.sine_phase);
  EXPECT_EQ(w["inputs"]["disturbance_seed"].get<std::uint64_t>(), r.worst.inputs.disturbance_seed);
  EXPECT_EQ(w["inputs"]["noise_seed"].get<std::uint64_t>(), r.worst.inputs.noise_seed);
  test::expect_metrics(w["metrics"], r.worst.metrics);
  test::expect_sliding_mode(w["sliding_mode"], r.worst.sliding_mode);
  const json& b = res["bands"];
  EXPECT_EQ(b["count"], 30);
  test::expect_column(b["time_s"], r.bands.time, "time_s");
  expect_band(b["depth_m"], r.bands.depth);
  expect_band(b["error_m"], r.bands.error);
  expect_band(b["thrust_applied_n"], r.bands.thrust_applied);
}

// The replay document of the worst run, POSTed to /simulate, gives the worst run's metrics exactly.
void expect_replay(const json& request) {
  const json res = test::answer(handle_montecarlo, request);
  const json& worst = res["worst"];
  const json sim = test::answer(handle_simulate, worst["replay"]);
  EXPECT_EQ(sim["metrics"], worst["metrics"]) << worst["replay"].dump();
  EXPECT_EQ(sim.contains("sliding_mode"), worst.contains("sliding_mode"));
  if (worst.contains("sliding_mode")) {
    json report = sim["sliding_mode"];
    report.erase("advice");  // /simulate advises; the worst run's report is the run's alone
    EXPECT_EQ(report, worst["sliding_mode"]);
  }
  EXPECT_EQ(sim["settings"]["truth"], worst["inputs"]["plant"]);
}

TEST(MonteCarloHandler, TheWorstRunsReplayReproducesItsMetricsExactly) {
  expect_replay(noisy_request());
  // A PID regulator on a step, from an initial offset, by the worst overshoot.
  json pid = noisy_request();
  pid["reference"] = "step";
  pid["controller"] = {{"kind", "pid"}, {"pid", {{"bandwidth_rad_s", 1.2}, {"anti_windup", "back_calculation"}}}};
  pid["initial"] = {{"depth_m", -0.2}};
  pid["simulation"] = {{"horizon_s", 15.0}};
  pid["monte_carlo"]["worst_by"] = "overshoot_m";
  expect_replay(pid);
  // A preset vehicle with actuator limits and a margin, a schedule, a lagged thruster, corners.
  json preset = noisy_request();
  preset["vehicle"] = {{"preset", "remus-like"}};
  preset["thrust"] = {{"actuator_min_n", -40.0}, {"actuator_max_n", 40.0}, {"margin_n", 20.0}};
  preset.erase("actuator");
  preset["actuator"] = {{"time_constant_s", 0.02}};
  preset.erase("target_depth_m");
  preset["legs"] = json::array({{{"target_depth_m", 1.0}, {"dwell_s", 1.0}}, {{"target_depth_m", 0.5}}});
  preset["monte_carlo"] = {{"runs", 8}, {"sampling", "corners"}, {"worst_by", "max_velocity_estimate_error_m_s"}};
  expect_replay(preset);
}

TEST(MonteCarloHandler, InfiniteStatisticsAreOmittedAndTheWorstNeverArrived) {
  json req = noisy_request();
  req["controller"] = {{"kind", "feedforward"}};
  req["monte_carlo"] = {{"runs", 20}, {"worst_by", "arrival_time_s"}, {"band_points", 0}};
  const json res = test::answer(handle_montecarlo, req);
  ASSERT_LT(res["arrived"].get<int>(), 20);
  const json& arrival = res["summary"]["arrival_time_s"];
  EXPECT_FALSE(arrival.contains("max"));
  EXPECT_FALSE(arrival.contains("mean"));
  EXPECT_EQ(res["worst"]["metrics"]["arrived"], false);
  EXPECT_FALSE(res["worst"]["metrics"].contains("arrival_time_s"));
  EXPECT_FALSE(res.contains("bands"));
  EXPECT_FALSE(res.contains("bound_held"));  // sliding mode only
  EXPECT_FALSE(res["worst"].contains("sliding_mode"));
}

TEST(MonteCarloHandler, TheDocumentedDefaults) {
  json req = test::simulation_request();
  req["series_points"] = 0;
  const json res = test::answer(handle_montecarlo, req);
  const json& mc = res["settings"]["monte_carlo"];
  EXPECT_EQ(mc["runs"], kDefaultMonteCarloRuns);
  EXPECT_EQ(res["runs"], kDefaultMonteCarloRuns);
  EXPECT_EQ(mc["seed"], 1);
  EXPECT_EQ(mc["sampling"], "uniform");
  EXPECT_EQ(mc["spread"]["inertia_fraction"], 0.3);
  EXPECT_EQ(mc["spread"]["drag_fraction"], 0.3);
  EXPECT_EQ(mc["spread"]["net_buoyancy_n"].get<double>(), 0.3 * kRemus.net_buoyancy);
  EXPECT_EQ(mc["vary_disturbance"], true);
  EXPECT_EQ(mc["vary_noise"], true);
  EXPECT_EQ(mc["worst_by"], "max_error_m");
  EXPECT_EQ(mc["band_points"], kDefaultBandPoints);
  EXPECT_EQ(res["bands"]["count"], kDefaultBandPoints);
  EXPECT_FALSE(res["settings"].contains("truth"));  // drawn per run
  // The default spread is the default uncertainty: every drawn truth is inside the bounds.
  EXPECT_EQ(res["settings"]["controller"]["sliding_mode"]["uncertainty"]["inertia_kg"].get<double>(), 0.3 * kRemus.inertia);
  EXPECT_TRUE(res["worst"]["sliding_mode"]["bounds_cover_truth"]);
}

class MonteCarloRefuses : public ::testing::TestWithParam<BadField> {};

TEST_P(MonteCarloRefuses, NamesTheFieldAndTheReason) { test::expect_refused(handle_montecarlo, GetParam()); }

json j(const char* text) { return json::parse(text); }

INSTANTIATE_TEST_SUITE_P(
    Fields, MonteCarloRefuses,
    ::testing::Values(
        BadField{"truth", j(R"({"truth": {"inertia_kg": 70}})"), "/truth", "not_applicable", "monte_carlo.spread"},
        BadField{"no_runs", j(R"({"monte_carlo": {"runs": 0}})"), "/monte_carlo/runs", "range", "10000"},
        BadField{"too_many_runs", j(R"({"monte_carlo": {"runs": 10001}})"), "/monte_carlo/runs", "range", "(got 10001)"},
        BadField{"seed_negative", j(R"({"monte_carlo": {"seed": -3}})"), "/monte_carlo/seed", "range"},
        BadField{"sampling_unknown", j(R"({"monte_carlo": {"sampling": "sobol"}})"), "/monte_carlo/sampling", "choice"},
        BadField{"spread_whole", j(R"({"monte_carlo": {"spread": {"inertia_fraction": 1}}})"),
                 "/monte_carlo/spread/inertia_fraction", "range", "less than 1"},
        BadField{"spread_unknown", j(R"({"monte_carlo": {"spread": {"mass": 1}}})"), "/monte_carlo/spread/mass", "unknown_field"},
        BadField{"spread_outside_the_valid_range",
                 j(R"({"vehicle": {"drag_kg_per_m": 0.011}, "monte_carlo": {"spread": {"drag_fraction": 0.5}}})"),
                 "/monte_carlo/spread", "spread_out_of_range", "valid range"},
        BadField{"worst_by_unknown", j(R"({"monte_carlo": {"worst_by": "max_error"}})"), "/monte_carlo/worst_by", "choice",
                 "max_error_m"},
        BadField{"band_points_one", j(R"({"monte_carlo": {"band_points": 1}})"), "/monte_carlo/band_points", "range"},
        BadField{"band_points_many", j(R"({"monte_carlo": {"band_points": 2001}})"), "/monte_carlo/band_points", "range", "2000"},
        BadField{"band_samples", j(R"({"monte_carlo": {"runs": 2000, "band_points": 1001}})"), "/monte_carlo/band_points",
                 "too_expensive", "2000 x 1001 = 2002000 band samples; the limit is 2000000"},
        BadField{"threads_are_not_a_request_field", j(R"({"monte_carlo": {"threads": 8}})"), "/monte_carlo/threads",
                 "unknown_field"},
        BadField{"too_expensive", j(R"({"monte_carlo": {"runs": 10000}, "simulation": {"horizon_s": 60}})"),
                 "/monte_carlo/runs", "monte_carlo_too_expensive",
                 "needs 6e8 plant steps (runs x horizon / plant step: 10000 runs x 6e4 steps, horizon 60 s / plant step "
                 "0.001 s); the limit is 5e8"},
        BadField{"too_expensive_weighted", j(R"({"monte_carlo": {"runs": 1000}, "simulation": {"horizon_s": 40},
                 "disturbance": {"random": {"rms_n": 1, "components": 64}}})"),
                 "/monte_carlo/runs", "monte_carlo_too_expensive",
                 "needs 6.8e8 plant steps (runs x horizon / plant step: 1000 runs x 4e4 steps, horizon 40 s / plant step "
                 "0.001 s, each step weighted x17 for the disturbance's 64 sinusoids); the limit is 5e8"},
        BadField{"one_run_too_long", j(R"({"simulation": {"horizon_s": 30000}})"), "/simulation/horizon_s",
                 "too_many_plant_steps", "2e7 per simulation"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace heave::api
