// api/openapi.json states the limits the code enforces (api/limits.hpp, core/limits.hpp: the one
// source) and describes exactly the routes the server serves. The responses themselves are
// validated against the document's schemas by tools/openapi/validate-responses.mjs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/monte_carlo_codec.hpp"
#include "heave/api/problem.hpp"
#include "heave/api/simulation_codec.hpp"
#include "heave/limits.hpp"
#include "heave/monte_carlo.hpp"
#include "heave/plan.hpp"
#include "heave/presets.hpp"
#include "heave/simulation.hpp"
#include "http_headers.hpp"
#include "routes.hpp"

namespace heave::server {
namespace {

using nlohmann::json;

class OpenApi : public ::testing::Test {
 protected:
  const json doc = json::parse(api::openapi_document());
  const ValidRange& R = kValidRange;

  const json& schema(const std::string& name) const { return doc.at("components").at("schemas").at(name); }
  const json& prop(const std::string& name, const std::string& field) const {
    return schema(name).at("properties").at(field);
  }
  // The operation of `method` (lower case) on `path`.
  const json& operation(const std::string& path, const std::string& method) const {
    return doc.at("paths").at(path).at(method);
  }
  void expect_range(const std::string& name, const std::string& field, double lo, double hi) const {
    const json& p = prop(name, field);
    EXPECT_EQ(p.at("minimum").get<double>(), lo) << name << "." << field;
    EXPECT_EQ(p.at("maximum").get<double>(), hi) << name << "." << field;
  }
  // (lo, hi]: an exclusive minimum.
  void expect_open_range(const std::string& name, const std::string& field, double lo, double hi) const {
    const json& p = prop(name, field);
    EXPECT_EQ(p.at("exclusiveMinimum").get<double>(), lo) << name << "." << field;
    EXPECT_FALSE(p.contains("minimum")) << name << "." << field;
    EXPECT_EQ(p.at("maximum").get<double>(), hi) << name << "." << field;
  }
  void expect_default(const std::string& name, const std::string& field, double value) const {
    EXPECT_EQ(prop(name, field).at("default").get<double>(), value) << name << "." << field;
  }
  void expect_default(const std::string& name, const std::string& field, std::string_view value) const {
    EXPECT_EQ(prop(name, field).at("default").get<std::string>(), value) << name << "." << field;
  }
  void expect_default(const std::string& name, const std::string& field, bool value) const {
    EXPECT_EQ(prop(name, field).at("default").get<bool>(), value) << name << "." << field;
  }
  // The enum of `name`.`field` is exactly `names`, in order.
  void expect_enum(const std::string& name, const std::string& field, const std::vector<std::string>& names) const {
    EXPECT_EQ(prop(name, field).at("enum").get<std::vector<std::string>>(), names) << name << "." << field;
  }
  // A count of points: 0, or 2 to `max` (not 1), default `fallback`.
  void expect_point_count(const std::string& name, const std::string& field, std::int64_t max, std::int64_t fallback) const {
    const json& p = prop(name, field);
    EXPECT_EQ(p.at("type"), "integer") << name << "." << field;
    EXPECT_EQ(p.at("minimum").get<std::int64_t>(), 0) << name << "." << field;
    EXPECT_EQ(p.at("maximum").get<std::int64_t>(), max) << name << "." << field;
    EXPECT_EQ(p.at("default").get<std::int64_t>(), fallback) << name << "." << field;
    EXPECT_EQ(p.at("not"), json({{"const", 1}})) << name << "." << field;
  }
  // The schemas named in another schema's oneOf, anyOf or allOf (also one level down).
  std::set<std::string> variant_names() const {
    std::set<std::string> out;
    const auto collect = [&](const json& s, const auto& self) -> void {
      for (const char* k : {"oneOf", "anyOf", "allOf"}) {
        if (!s.contains(k)) continue;
        for (const json& sub : s.at(k)) {
          if (sub.contains("$ref")) out.insert(sub.at("$ref").get<std::string>().substr(std::string("#/components/schemas/").size()));
          else self(sub, self);
        }
      }
    };
    for (auto& [name, s] : doc.at("components").at("schemas").items()) collect(s, collect);
    return out;
  }
  std::vector<std::string> post_paths() const {
    std::vector<std::string> out;
    for (const Route& r : api_routes()) {
      if (r.method == Method::Post) out.push_back(r.path);
    }
    return out;
  }
};

// The plant-step budgets as the service has them: fuzz builds divide them (limits.hpp), the document
// states the production numbers.
constexpr std::int64_t kPlantStepsPerRun = api::kMaxPlantStepsPerRun * api::kFuzzBudgetDivisor;
constexpr std::int64_t kMonteCarloPlantSteps = api::kMaxMonteCarloPlantSteps * api::kFuzzBudgetDivisor;
constexpr std::uint64_t kMaxSeed = (std::uint64_t{1} << 53) - 1;  // ObjectReader::seed
const SimulationLimits& L = kSimulationLimits;

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

TEST_F(OpenApi, IsOpenApi31WithTheBuildsVersion) {
  EXPECT_EQ(doc["openapi"], "3.1.0");
  EXPECT_EQ(doc["info"]["version"], HEAVE_VERSION);  // the project version (CMakeLists.txt)
  EXPECT_EQ(doc["jsonSchemaDialect"], "https://json-schema.org/draft/2020-12/schema");
}

TEST_F(OpenApi, TransportLimitsEqualTheConstants) {
  const json& limits = doc.at("info").at("x-heave-limits");
  EXPECT_EQ(limits.at("max_body_bytes").get<std::size_t>(), api::kMaxBodyBytes);
  EXPECT_EQ(limits.at("max_json_depth").get<int>(), api::kMaxJsonDepth);
  EXPECT_EQ(limits.at("max_samples").get<int>(), api::kMaxSamples);
  EXPECT_EQ(limits.at("max_legs").get<int>(), R.max_legs);
  // ... and every request body's description says the body limit in bytes.
  for (const std::string& path : post_paths()) {
    const std::string d = operation(path, "post").at("requestBody").at("description");
    EXPECT_NE(d.find(std::to_string(api::kMaxBodyBytes) + " bytes"), std::string::npos) << path;
    EXPECT_NE(d.find("nesting depth " + std::to_string(api::kMaxJsonDepth)), std::string::npos) << path;
  }
}

TEST_F(OpenApi, SampleAndLegLimitsEqualTheConstants) {
  for (const char* request : {"PlanRequest", "ScheduleRequest"}) {
    const json& samples = prop(request, "samples");
    EXPECT_EQ(samples.at("maximum").get<int>(), api::kMaxSamples) << request;
    EXPECT_EQ(samples.at("minimum").get<int>(), 0) << request;
    EXPECT_EQ(samples.at("default").get<int>(), api::kDefaultSamples) << request;
  }
  const json& legs = prop("ScheduleRequest", "legs");
  EXPECT_EQ(legs.at("maxItems").get<int>(), R.max_legs);
  EXPECT_EQ(legs.at("minItems").get<int>(), 1);
}

TEST_F(OpenApi, ValidRangesEqualTheCoreLimits) {
  expect_range("VehicleCoefficients", "inertia_kg", R.inertia_min, R.inertia_max);
  expect_range("VehicleCoefficients", "drag_kg_per_m", R.drag_min, R.drag_max);
  expect_range("VehicleCoefficients", "net_buoyancy_n", -R.force, R.force);
  EXPECT_EQ(prop("VehiclePhysical", "mass_kg").at("exclusiveMinimum").get<double>(), 0);
  EXPECT_EQ(prop("VehiclePhysical", "mass_kg").at("maximum").get<double>(), R.mass);
  expect_range("VehiclePhysical", "added_mass_kg", 0, R.mass);
  expect_range("VehiclePhysical", "drag_kg_per_m", R.drag_min, R.drag_max);
  expect_range("VehiclePhysical", "weight_n", 0, R.force);
  expect_range("VehiclePhysical", "buoyancy_n", 0, R.force);
  expect_range("ThrustDesigned", "min_n", -R.force, R.force);
  expect_range("ThrustDesigned", "max_n", -R.force, R.force);
  expect_range("ThrustActuator", "actuator_min_n", -R.force, R.force);
  expect_range("ThrustActuator", "actuator_max_n", -R.force, R.force);
  expect_range("ThrustActuator", "margin_n", 0, R.force);
  expect_range("Start", "depth_m", -R.depth, R.depth);
  expect_range("Start", "velocity_m_s", -R.velocity, R.velocity);
  expect_range("PlanRequest", "target_depth_m", -R.depth, R.depth);
  expect_range("PlanRequest", "arrive_by_s", 0, R.duration);
  expect_range("Leg", "target_depth_m", -R.depth, R.depth);
  expect_range("Leg", "dwell_s", 0, R.duration);
  expect_range("Leg", "arrive_by_s", 0, R.duration);
  EXPECT_EQ(prop("Leg", "max_speed_m_s").at("exclusiveMinimum").get<double>(), 0);
  EXPECT_EQ(prop("Leg", "max_speed_m_s").at("maximum").get<double>(), R.velocity);
  // The power model and the battery (issue 15).
  expect_range("PowerModel", "hotel_w", 0, R.power);
  EXPECT_EQ(prop("MomentumTheory", "disk_area_m2").at("maximum").get<double>(), R.disk_area);
  EXPECT_EQ(prop("MomentumTheory", "water_density_kg_m3").at("maximum").get<double>(), R.water_density);
  EXPECT_EQ(prop("MomentumTheory", "water_density_kg_m3").at("default").get<double>(), PowerModel{}.water_density);
  EXPECT_EQ(prop("PowerModel", "hotel_w").at("default").get<double>(), PowerModel{}.hotel);
  const json& table = prop("PowerTable", "table");
  EXPECT_EQ(table.at("maxItems").get<std::size_t>(), api::kMaxPowerTablePoints);
  EXPECT_EQ(table.at("items").at("prefixItems").at(0).at("maximum").get<double>(), R.force);
  EXPECT_EQ(table.at("items").at("prefixItems").at(1).at("maximum").get<double>(), R.power);
  for (const char* request : {"PlanRequest", "ScheduleRequest"}) {
    EXPECT_EQ(prop(request, "battery_wh").at("maximum").get<double>(), R.energy) << request;
  }
  for (const char* request : {"PlanRequest", "ScheduleRequest"}) {
    EXPECT_EQ(prop(request, "max_speed_m_s").at("exclusiveMinimum").get<double>(), 0) << request;
    EXPECT_EQ(prop(request, "max_speed_m_s").at("maximum").get<double>(), R.velocity) << request;
  }
}

TEST_F(OpenApi, SimulationCostLimitsEqualTheConstants) {
  const json& limits = doc.at("info").at("x-heave-limits");
  EXPECT_EQ(limits.at("max_plant_steps_per_run").get<std::int64_t>(), kPlantStepsPerRun);
  EXPECT_EQ(limits.at("max_monte_carlo_plant_steps").get<std::int64_t>(), kMonteCarloPlantSteps);
  EXPECT_EQ(limits.at("sinusoid_step_cost").get<double>(), api::kSinusoidStepCost);
  EXPECT_EQ(limits.at("max_monte_carlo_runs").get<std::int64_t>(), api::kMaxMonteCarloRuns);
  EXPECT_EQ(limits.at("max_series_points").get<std::int64_t>(), api::kMaxSeriesPoints);
  EXPECT_EQ(limits.at("max_band_points").get<std::int64_t>(), api::kMaxBandPoints);
  EXPECT_EQ(limits.at("max_band_samples").get<std::int64_t>(), api::kMaxBandSamples);
  // The operations' descriptions quote the bounds that refuse them, with the weighting rule.
  const std::string weight = "1 + " + number_text(api::kSinusoidStepCost) + " per sinusoid";
  const auto description = [&](const char* path) { return operation(path, "post").at("description").get<std::string>(); };
  for (const char* path : {"/api/v1/simulate", "/api/v1/compare", "/api/v1/montecarlo"}) {
    const std::string d = description(path);
    EXPECT_NE(d.find(std::to_string(kPlantStepsPerRun) + " weighted plant steps"), std::string::npos) << path;
    EXPECT_NE(d.find(weight), std::string::npos) << path;
  }
  for (const char* path : {"/api/v1/simulate", "/api/v1/compare"}) {
    EXPECT_NE(description(path).find(std::to_string(api::kMaxSeriesPoints) + " series points"), std::string::npos) << path;
  }
  const std::string mc = description("/api/v1/montecarlo");
  EXPECT_NE(mc.find(std::to_string(api::kMaxMonteCarloRuns) + " runs"), std::string::npos);
  EXPECT_NE(mc.find("at most " + std::to_string(kMonteCarloPlantSteps)), std::string::npos);
  EXPECT_NE(mc.find("band_points at most " + std::to_string(api::kMaxBandPoints)), std::string::npos);
  EXPECT_NE(mc.find("runs x band_points at most " + std::to_string(api::kMaxBandSamples)), std::string::npos);
  const std::string info = doc.at("info").at("description");
  EXPECT_NE(info.find(std::to_string(kPlantStepsPerRun) + " weighted plant steps per run"), std::string::npos);
  EXPECT_NE(info.find(weight), std::string::npos);
}

TEST_F(OpenApi, SimulationCountsAndDefaultsEqualTheConstants) {
  for (const char* request : {"SimulateRequest", "CompareRequest", "MonteCarloRequest"}) {
    expect_point_count(request, "series_points", api::kMaxSeriesPoints, api::kDefaultSeriesPoints);
  }
  expect_point_count("MonteCarloOptions", "band_points", api::kMaxBandPoints, api::kDefaultBandPoints);
  const json& runs = prop("MonteCarloOptions", "runs");
  EXPECT_EQ(runs.at("minimum").get<std::int64_t>(), 1);
  EXPECT_EQ(runs.at("maximum").get<std::int64_t>(), api::kMaxMonteCarloRuns);
  EXPECT_EQ(runs.at("default").get<std::int64_t>(), api::kDefaultMonteCarloRuns);
  EXPECT_LE(api::kMaxMonteCarloRuns, L.max_monte_carlo_runs);
  for (const char* request : {"SimulateRequest", "MonteCarloRequest"}) {
    EXPECT_EQ(prop(request, "legs").at("maxItems").get<int>(), R.max_legs) << request;
  }
  // The responses hold at most what the requests may ask for.
  for (auto& [column, p] : schema("TimeSeries").at("properties").items()) {
    const char* key = p.value("type", "") == "array" ? "maxItems" : "maximum";
    EXPECT_EQ(p.at(key).get<std::int64_t>(), api::kMaxSeriesPoints) << "TimeSeries." << column;
  }
  for (const char* field : {"p5", "p50", "p95"}) {
    EXPECT_EQ(prop("PercentileBand", field).at("maxItems").get<std::int64_t>(), api::kMaxBandPoints) << field;
  }
  EXPECT_EQ(prop("MonteCarloBands", "count").at("maximum").get<std::int64_t>(), api::kMaxBandPoints);
  EXPECT_EQ(prop("MonteCarloBands", "time_s").at("maxItems").get<std::int64_t>(), api::kMaxBandPoints);
  for (const char* field : {"runs", "arrived", "saturated", "bound_held", "guarantee_applies"}) {
    EXPECT_EQ(prop("MonteCarloStudy", field).at("maximum").get<std::int64_t>(), api::kMaxMonteCarloRuns) << field;
  }
  EXPECT_EQ(prop("MonteCarloWorst", "index").at("maximum").get<std::int64_t>(), api::kMaxMonteCarloRuns - 1);
  EXPECT_EQ(prop("SimulationGrid", "plant_steps").at("maximum").get<std::int64_t>(), kPlantStepsPerRun);
  // Seeds: 0 to 2^53 - 1 wherever they are read or written.
  for (const auto& [name, field] : std::vector<std::pair<std::string, std::string>>{
           {"RandomDisturbance", "seed"}, {"Sensor", "seed"}, {"MonteCarloOptions", "seed"},
           {"RandomDisturbanceSettings", "seed"}, {"SensorSettings", "seed"}, {"MonteCarloOptionsSettings", "seed"},
           {"RunInputs", "seed"}, {"RunInputs", "disturbance_seed"}, {"RunInputs", "noise_seed"}}) {
    EXPECT_EQ(prop(name, field).at("minimum").get<std::uint64_t>(), 0u) << name << "." << field;
    EXPECT_EQ(prop(name, field).at("maximum").get<std::uint64_t>(), kMaxSeed) << name << "." << field;
  }
  EXPECT_EQ(prop("RandomDisturbance", "seed").at("default").get<std::uint64_t>(), DisturbanceModel::RandomBand{}.seed);
  EXPECT_EQ(prop("Sensor", "seed").at("default").get<std::uint64_t>(), DepthSensor::Config{}.seed);
  EXPECT_EQ(prop("MonteCarloOptions", "seed").at("default").get<std::uint64_t>(), MonteCarloConfig{}.seed);
}

TEST_F(OpenApi, SimulationRangesAndDefaultsEqualTheCores) {
  const double fastest = 1.0 / (L.min_steps_per_period * L.min_plant_step);  // simulation_reader.cpp
  for (const char* request : {"SimulateRequest", "CompareRequest", "MonteCarloRequest"}) {
    expect_range(request, "target_depth_m", -R.depth, R.depth);
  }
  for (const char* request : {"SimulateRequest", "MonteCarloRequest"}) {
    expect_range(request, "arrive_by_s", 0, R.duration);
    expect_open_range(request, "max_speed_m_s", 0, R.velocity);
    expect_default(request, "reference", api::name(api::ReferenceChoice::TimeOptimal));
  }
  expect_range("Truth", "inertia_kg", R.inertia_min, R.inertia_max);
  expect_range("Truth", "drag_kg_per_m", R.drag_min, R.drag_max);
  expect_range("Truth", "net_buoyancy_n", -R.force, R.force);
  expect_range("Actuator", "min_n", -R.force, R.force);
  expect_range("Actuator", "max_n", -R.force, R.force);
  expect_range("Actuator", "time_constant_s", 0, L.max_horizon);
  EXPECT_EQ(prop("Actuator", "rate_limit_n_per_s").at("minimum").get<double>(), 0);
  expect_range("Disturbance", "constant_n", -R.force, R.force);
  expect_range("Disturbance", "buoyancy_loss_n", -R.force, R.force);
  expect_range("Disturbance", "ramp_start_s", 0, L.max_horizon);
  expect_range("Disturbance", "ramp_end_s", 0, L.max_horizon);
  expect_range("Sine", "amplitude_n", 0, R.force);
  expect_range("Sine", "frequency_hz", 0, fastest);
  expect_range("RandomDisturbance", "rms_n", 0, R.force);
  expect_range("RandomDisturbance", "frequency_min_hz", 0, fastest);
  expect_range("RandomDisturbance", "frequency_max_hz", 0, fastest);
  expect_range("RandomDisturbance", "components", 1, L.max_disturbance_components);
  const DisturbanceModel::RandomBand band{};
  expect_default("RandomDisturbance", "frequency_min_hz", band.frequency_min);
  expect_default("RandomDisturbance", "frequency_max_hz", band.frequency_max);
  EXPECT_EQ(prop("RandomDisturbance", "components").at("default").get<int>(), band.components);
  expect_range("Sensor", "rate_hz", 0, L.max_controller_rate);
  expect_range("Sensor", "noise_m", 0, R.depth);
  expect_range("Sensor", "bias_m", -R.depth, R.depth);
  const VelocityEstimator::Config estimator{};
  expect_default("Estimator", "kind", name(estimator.kind));
  expect_default("Estimator", "bandwidth_rad_s", estimator.bandwidth);
  const SlidingModeController::Config smc{};
  expect_open_range("SlidingMode", "lambda_per_s", 0, 1e6);
  expect_default("SlidingMode", "lambda_per_s", smc.lambda);
  expect_open_range("SlidingMode", "boundary_layer_m_s", 0, R.velocity);
  expect_default("SlidingMode", "boundary_layer_m_s", smc.boundary_layer);
  expect_default("SlidingMode", "switching", name(smc.switching));
  expect_default("SlidingMode", "surface", name(smc.surface));
  expect_range("SlidingMode", "gain_n", 0, R.force);
  expect_range("Uncertainty", "inertia_kg", 0, R.inertia_max);
  expect_range("Uncertainty", "drag_kg_per_m", 0, R.drag_max);
  expect_range("Uncertainty", "net_buoyancy_n", 0, R.force);
  expect_range("Uncertainty", "disturbance_n", 0, R.force);
  expect_range("Uncertainty", "inertia_max_kg", R.inertia_min, 2 * R.inertia_max);
  expect_range("Uncertainty", "eta_m_s2", 0, 1e3);
  expect_default("Uncertainty", "eta_m_s2", Uncertainty{}.eta);
  const PidController::Config pid{};
  expect_default("Pid", "anti_windup", name(pid.anti_windup));
  expect_default("Pid", "hover_feedforward", pid.hover_feedforward);
  expect_default("Pid", "trajectory_feedforward", pid.trajectory_feedforward);
  const SimulationConfig config{};
  expect_open_range("Timing", "horizon_s", 0, L.max_horizon);
  expect_range("Timing", "settle_time_s", 0, L.max_settle_time);
  expect_default("Timing", "settle_time_s", config.settle_time);
  expect_range("Timing", "plant_step_s", L.min_plant_step, L.max_plant_step);
  expect_default("Timing", "plant_step_s", config.plant_step);
  expect_open_range("Timing", "controller_rate_hz", 0, L.max_controller_rate);
  expect_default("Timing", "controller_rate_hz", config.controller_rate);
  expect_default("Timing", "sync_to_reference", config.sync_to_reference);
  expect_range("InitialState", "depth_m", -R.depth, R.depth);
  expect_range("InitialState", "velocity_m_s", -R.velocity, R.velocity);
  expect_open_range("MetricsOptions", "arrival_tolerance_m", 0, R.depth);
  expect_default("MetricsOptions", "arrival_tolerance_m", config.metrics.arrival_tolerance);
  expect_range("MetricsOptions", "steady_window_s", 0, L.max_horizon);
  expect_default("MetricsOptions", "steady_window_s", config.metrics.steady_window);
  for (const char* field : {"inertia_fraction", "drag_fraction"}) {
    EXPECT_EQ(prop("Spread", field).at("exclusiveMaximum").get<double>(), 1) << field;
    expect_default("Spread", field, api::kDefaultUncertaintyFraction);
  }
  const MonteCarloConfig mc{};
  expect_default("MonteCarloOptions", "sampling", name(mc.sampling));
  expect_default("MonteCarloOptions", "vary_disturbance", mc.vary_disturbance);
  expect_default("MonteCarloOptions", "vary_noise", mc.vary_noise);
  expect_default("MonteCarloOptions", "worst_by", api::summary_key(mc.worst_by));
  expect_default("Controller", "kind", name(config.controller));
}

TEST_F(OpenApi, SimulationEnumsAreTheLibrarys) {
  using S = SlidingModeController;
  std::vector<std::string> references, summary;
  for (const auto r : {api::ReferenceChoice::TimeOptimal, api::ReferenceChoice::Quintic,
                       api::ReferenceChoice::FilteredStep, api::ReferenceChoice::Step}) {
    references.emplace_back(api::name(r));
  }
  for (std::size_t m = 0; m < kMetricCount; ++m) summary.emplace_back(api::summary_key(static_cast<Metric>(m)));
  for (const char* schema_name : {"SimulateRequest", "MonteCarloRequest", "SimulationReference", "SimulationReplay"}) {
    const std::string field = std::string(schema_name) == "SimulationReference" ? "kind" : "reference";
    expect_enum(schema_name, field, references);
  }
  std::set<std::string> summary_keys;  // nlohmann::json objects are sorted: compare as sets
  for (auto& [key, value] : schema("MonteCarloSummary").at("properties").items()) summary_keys.insert(key);
  EXPECT_EQ(summary_keys, std::set<std::string>(summary.begin(), summary.end()));
  for (const char* s : {"MonteCarloOptions", "MonteCarloOptionsSettings"}) expect_enum(s, "worst_by", summary);
  expect_enum("MonteCarloWorst", "by", summary);
  const std::vector<std::string> controllers{std::string(name(ControllerKind::SlidingMode)),
                                             std::string(name(ControllerKind::Pid)),
                                             std::string(name(ControllerKind::Feedforward))};
  const std::vector<std::string> estimators{std::string(name(VelocityEstimator::Kind::Observer)),
                                            std::string(name(VelocityEstimator::Kind::DifferenceFilter)),
                                            std::string(name(VelocityEstimator::Kind::TrueVelocity))};
  const std::vector<std::string> switching{std::string(name(S::Switching::BoundaryLayer)), std::string(name(S::Switching::Sign))};
  const std::vector<std::string> surfaces{std::string(name(S::Surface::Proportional)), std::string(name(S::Surface::Integral))};
  const std::vector<std::string> anti_windup{std::string(name(PidController::AntiWindup::None)),
                                             std::string(name(PidController::AntiWindup::Clamping)),
                                             std::string(name(PidController::AntiWindup::BackCalculation))};
  const std::vector<std::string> sampling{std::string(name(Sampling::Uniform)), std::string(name(Sampling::Corners))};
  for (const std::string suffix : {"", "Settings"}) {
    expect_enum("Controller" + suffix, "kind", controllers);
    expect_enum("Estimator" + suffix, "kind", estimators);
    expect_enum("SlidingMode" + suffix, "switching", switching);
    expect_enum("SlidingMode" + suffix, "surface", surfaces);
    expect_enum("Pid" + suffix, "anti_windup", anti_windup);
    expect_enum("MonteCarloOptions" + suffix, "sampling", sampling);
  }
}

TEST_F(OpenApi, PhaseCountsAreThePlanners) {
  EXPECT_EQ(prop("Plan", "phases").at("maxItems").get<std::size_t>(), Plan::kMaxPhases);
  EXPECT_EQ(prop("Plan", "switch_times_s").at("maxItems").get<std::size_t>(), Plan::kMaxPhases - 1);
}

TEST_F(OpenApi, PresetsAreTheLibrarys) {
  // One enum, in the table's order, for the request's preset and the catalogue's ids.
  std::vector<std::string> library;
  for (const VehiclePreset& p : vehicle_presets()) library.emplace_back(p.id);
  EXPECT_EQ(schema("VehiclePresetId").at("enum").get<std::vector<std::string>>(), library)
      << "api/openapi.json components/schemas/VehiclePresetId/enum should be " << json(library).dump();
  EXPECT_EQ(prop("VehiclePreset", "preset").at("$ref"), "#/components/schemas/VehiclePresetId");
  EXPECT_EQ(prop("VehicleInfo", "id").at("$ref"), "#/components/schemas/VehiclePresetId");
}

TEST_F(OpenApi, EveryFieldDescriptionNamesItsUnitOrSaysItHasNone) {
  // Numbers at the boundary carry their unit in the name (depth_m) and in the description. A variant
  // (a schema named in another's oneOf, anyOf or allOf) restates or forbids fields its base describes.
  const std::set<std::string> variants = variant_names();
  std::vector<std::string> missing;
  for (auto& [name, s] : doc.at("components").at("schemas").items()) {
    if (!s.contains("properties") || variants.contains(name)) continue;
    for (auto& [field, p] : s.at("properties").items()) {
      if (p.is_boolean()) continue;  // false: a field this form does not take
      if (!p.contains("description")) {
        missing.push_back(name + "." + field + " (no description)");
        continue;
      }
      const std::string type = p.value("type", "");
      if (type != "number" && type != "integer" && type != "array") continue;
      const std::string d = p.at("description");
      if (d.find('[') == std::string::npos) missing.push_back(name + "." + field);
    }
  }
  EXPECT_TRUE(missing.empty()) << ::testing::PrintToString(missing);
}

TEST_F(OpenApi, DescribesExactlyTheServedRoutes) {
  // Every GET route answers HEAD, and every path OPTIONS (http_server.cpp).
  std::set<std::string> served;
  const auto serve = [&](Method m, const std::string& path) {
    served.insert((m == Method::Get ? "get " : "post ") + path);
    if (m == Method::Get) served.insert("head " + path);
    served.insert("options " + path);
  };
  for (const char* path : {"/healthz", "/readyz", "/metrics"}) serve(Method::Get, path);
  for (const Route& r : api_routes()) serve(r.method, r.path);
  std::set<std::string> documented;
  for (auto& [path, item] : doc.at("paths").items()) {
    for (auto& [method, op] : item.items()) documented.insert(method + " " + path);
  }
  EXPECT_EQ(documented, served);
}

TEST_F(OpenApi, PostOperationsDocumentEveryRefusal) {
  for (const Route& r : api_routes()) {
    if (r.method != Method::Post) continue;
    const json& responses = operation(r.path, "post").at("responses");
    for (const char* status : {"200", "400", "413", "415", "422"}) {
      EXPECT_TRUE(responses.contains(status)) << r.path << " " << status;
    }
  }
}

// The problem types and field codes are closed sets in the code (ProblemType, InputCode + ReturnCode):
// the document's enums are those lists, in their order, so a code added to the server fails here until
// api/openapi.json lists it.
TEST_F(OpenApi, ProblemTypesAreTheServers) {
  EXPECT_EQ(schema("ProblemType").at("enum").get<std::vector<std::string>>(), api::problem_types())
      << "api/openapi.json components/schemas/ProblemType/enum should be " << json(api::problem_types()).dump();
  EXPECT_EQ(prop("Problem", "type").at("$ref"), "#/components/schemas/ProblemType");
}

TEST_F(OpenApi, ErrorCodesAreTheServers) {
  std::vector<std::string> codes;
  for (const std::string_view c : api::error_codes()) codes.emplace_back(c);
  EXPECT_EQ(schema("ErrorCode").at("enum").get<std::vector<std::string>>(), codes)
      << "api/openapi.json components/schemas/ErrorCode/enum should be " << json(codes).dump();
  EXPECT_EQ(prop("FieldError", "code").at("$ref"), "#/components/schemas/ErrorCode");
  EXPECT_EQ(std::set<std::string>(codes.begin(), codes.end()).size(), codes.size()) << "a code twice";
}

// The lists end at their enums' last values: a value added after the last one (the compiler makes its
// name a case of the switch) without moving kLast* would be missing from the lists, and from the document.
TEST_F(OpenApi, CodeListsEndAtTheirEnumsLastValues) {
  EXPECT_EQ(api::slug(static_cast<api::ProblemType>(static_cast<int>(api::kLastProblemType) + 1)), "")
      << "move api::kLastProblemType to the new last ProblemType";
  EXPECT_EQ(api::name(static_cast<api::InputCode>(static_cast<int>(api::kLastInputCode) + 1)), "")
      << "move api::kLastInputCode to the new last InputCode";
  EXPECT_EQ(heave::name(static_cast<ReturnCode>(static_cast<int>(kLastReturnCode) + 1)), "unknown")
      << "move heave::kLastReturnCode to the new last ReturnCode";
  for (const std::string& t : api::problem_types()) EXPECT_NE(t, "urn:heave:problem:");
  for (const std::string_view c : api::error_codes()) EXPECT_FALSE(c.empty() || c == "unknown" || c == "ok") << c;
}

// Every answer of every operation is documented: the operation's own, 414 and 500 (which any request
// may get), and a default problem document for the rest (404, 405 with Allow, 416, 431, 503 with
// Retry-After), each with X-Request-Id; every operation takes X-Request-Id; OPTIONS answers 204 with
// Allow, HEAD has GET's answers without bodies.
TEST_F(OpenApi, EveryOperationDocumentsEveryAnswer) {
  const json& responses = doc.at("components").at("responses");
  const auto resolve = [&](const json& r) -> const json& {
    return r.contains("$ref") ? responses.at(r.at("$ref").get<std::string>().substr(std::string("#/components/responses/").size())) : r;
  };
  const json& fallback = responses.at("Problem");
  EXPECT_EQ(fallback.at("content").at("application/problem+json").at("schema").at("$ref"), "#/components/schemas/Problem");
  for (const char* h : {"X-Request-Id", "Allow", "Retry-After"}) EXPECT_TRUE(fallback.at("headers").contains(h)) << h;
  for (auto& [path, item] : doc.at("paths").items()) {
    EXPECT_TRUE(item.contains("options")) << path;
    for (auto& [method, op] : item.items()) {
      const std::string where = method + " " + path;
      const json& rs = op.at("responses");
      for (const char* status : {"414", "500", "default"}) EXPECT_TRUE(rs.contains(status)) << where << " " << status;
      EXPECT_EQ(rs.value("default", json::object()).value("$ref", ""), "#/components/responses/Problem") << where;
      // X-Request-Id first; the mission import and export add their query parameters after it.
      const json params = op.value("parameters", json::array());
      ASSERT_FALSE(params.empty()) << where;
      EXPECT_EQ(params.front(), json::parse(R"({"$ref": "#/components/parameters/X-Request-Id"})")) << where;
      for (std::size_t i = 1; i < params.size(); ++i) EXPECT_EQ(params[i].value("in", ""), "query") << where;
      for (auto& [status, r] : rs.items()) {
        EXPECT_TRUE(resolve(r).at("headers").contains("X-Request-Id")) << where << " " << status;
        // HEAD and OPTIONS answers of their own have no body (shared refusals are described once).
        if ((method == "head" || method == "options") && !r.contains("$ref")) {
          EXPECT_FALSE(r.contains("content")) << where << " " << status;
        }
      }
      if (method == "options") {
        EXPECT_TRUE(rs.at("204").at("headers").contains("Allow")) << where;
      }
      if (method == "head") {
        std::set<std::string> get_statuses, head_statuses;
        for (auto& [status, r] : item.at("get").at("responses").items()) get_statuses.insert(status);
        for (auto& [status, r] : rs.items()) head_statuses.insert(status);
        EXPECT_EQ(head_statuses, get_statuses) << where;
      }
    }
  }
  const json& id = doc.at("components").at("parameters").at("X-Request-Id");
  EXPECT_EQ(id.at("in"), "header");
  EXPECT_EQ(id.at("schema").at("maxLength").get<std::size_t>(), kMaxRequestIdLength);
}

// Conditional keywords vanish in generated clients (openapi-typescript, hey-api and orval type them as
// unknown): the document states its rules as oneOf/anyOf variants instead.
TEST_F(OpenApi, StatesItsRulesAsVariantsNotConditions) {
  std::vector<std::string> found;
  const auto walk = [&](const json& s, const std::string& where, const auto& self) -> void {
    if (s.is_array()) {
      for (std::size_t i = 0; i < s.size(); ++i) self(s[i], where + "/" + std::to_string(i), self);
      return;
    }
    if (!s.is_object()) return;
    for (auto& [k, v] : s.items()) {
      if (k == "if" || k == "then" || k == "else" || k == "dependentSchemas" || k == "dependentRequired") found.push_back(where + "/" + k);
      if (k != "examples" && k != "example") self(v, where + "/" + k, self);
    }
  };
  walk(doc.at("components").at("schemas"), "#/components/schemas", walk);
  EXPECT_TRUE(found.empty()) << ::testing::PrintToString(found);
}

// A discriminator maps each value of its property to the variant whose property is that value, and
// names every variant of its oneOf.
TEST_F(OpenApi, DiscriminatorsMapEveryVariantByItsTag) {
  int count = 0;
  for (auto& [name, s] : doc.at("components").at("schemas").items()) {
    if (!s.contains("discriminator")) continue;
    ++count;
    const std::string tag = s.at("discriminator").at("propertyName");
    std::set<std::string> mapped, listed;
    for (auto& [value, ref] : s.at("discriminator").at("mapping").items()) {
      mapped.insert(ref.get<std::string>());
      const json& variant = schema(ref.get<std::string>().substr(std::string("#/components/schemas/").size()));
      EXPECT_EQ(variant.at("properties").at(tag).at("const"), value) << name << " " << value;
      EXPECT_TRUE(prop(name, tag).at("enum").get<std::vector<std::string>>().size() >= s.at("discriminator").at("mapping").size()) << name;
    }
    for (const json& v : s.at("oneOf")) listed.insert(v.at("$ref").get<std::string>());
    EXPECT_EQ(mapped, listed) << name;
  }
  EXPECT_GE(count, 6);  // references, controllers, estimators and their settings, sliding-mode settings
}

// Schema names must not collide with the names generators derive from operation ids (hey-api:
// PlanData, PlanResponse, PlanResponses, PlanError, PlanErrors; orval: PlanBody, PlanParams, PlanResult,
// PlanMutationResult, ...): a collision renames one of them (hey-api emitted PlanResponse2).
TEST_F(OpenApi, SchemaNamesDoNotCollideWithGeneratedNames) {
  std::vector<std::string> collisions;
  const json& schemas = doc.at("components").at("schemas");
  for (auto& [path, item] : doc.at("paths").items()) {
    for (auto& [method, op] : item.items()) {
      std::string id = op.at("operationId");
      id[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(id[0])));
      for (const char* suffix : {"Data", "Response", "Responses", "Error", "Errors", "Body", "Params", "Result",
                                 "MutationResult", "MutationBody", "MutationError", "QueryResult", "QueryError"}) {
        if (schemas.contains(id + suffix)) collisions.push_back(id + suffix);
      }
    }
  }
  for (auto& [name, s] : schemas.items()) {
    for (const std::string suffix : {"Response", "Responses", "Data", "Body", "Params", "Result"}) {
      if (name.size() > suffix.size() && name.ends_with(suffix)) collisions.push_back(name);
    }
  }
  EXPECT_TRUE(collisions.empty()) << ::testing::PrintToString(collisions);
}

}  // namespace
}  // namespace heave::server
