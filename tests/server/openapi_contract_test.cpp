// api/openapi.json states the limits the code enforces (api/limits.hpp, core/limits.hpp: the one
// source) and describes exactly the routes the server serves. The responses themselves are
// validated against the document's schemas by tools/openapi/validate-responses.mjs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/limits.hpp"
#include "heave/plan.hpp"
#include "heave/presets.hpp"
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
};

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
  for (const char* path : {"/api/v1/plan", "/api/v1/schedule"}) {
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
  for (const char* request : {"PlanRequest", "ScheduleRequest"}) {
    EXPECT_EQ(prop(request, "max_speed_m_s").at("exclusiveMinimum").get<double>(), 0) << request;
    EXPECT_EQ(prop(request, "max_speed_m_s").at("maximum").get<double>(), R.velocity) << request;
  }
}

TEST_F(OpenApi, PhaseCountsAreThePlanners) {
  EXPECT_EQ(prop("Plan", "phases").at("maxItems").get<std::size_t>(), Plan::kMaxPhases);
  EXPECT_EQ(prop("Plan", "switch_times_s").at("maxItems").get<std::size_t>(), Plan::kMaxPhases - 1);
}

TEST_F(OpenApi, PresetsAreTheLibrarys) {
  std::set<std::string> documented, library;
  for (const json& id : prop("VehiclePreset", "preset").at("enum")) documented.insert(id.get<std::string>());
  for (const VehiclePreset& p : vehicle_presets()) library.insert(std::string(p.id));
  EXPECT_EQ(documented, library);
}

TEST_F(OpenApi, EveryFieldDescriptionNamesItsUnitOrSaysItHasNone) {
  // Numbers at the boundary carry their unit in the name (depth_m) and in the description.
  std::vector<std::string> missing;
  for (auto& [name, s] : doc.at("components").at("schemas").items()) {
    if (!s.contains("properties")) continue;
    for (auto& [field, p] : s.at("properties").items()) {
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
  std::set<std::string> served = {"get /healthz", "get /readyz", "get /metrics"};
  for (const Route& r : api_routes()) served.insert((r.method == Method::Get ? "get " : "post ") + r.path);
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

}  // namespace
}  // namespace heave::server
