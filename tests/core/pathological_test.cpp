// Replays tests/data/pathological_plans.json (also replayed through the CLI by tests/cli): edge
// cases with minimum times computed independently in high precision by make_pathological.py.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "checks.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

using nlohmann::json;

json load() {
  std::ifstream in(HEAVE_TEST_DATA_DIR "/pathological_plans.json");
  return json::parse(in).at("cases");
}

struct PathologicalCase {
  json data;
};
void PrintTo(const PathologicalCase& c, std::ostream* os) { *os << c.data.at("name").get<std::string>(); }

std::vector<PathologicalCase> cases() {
  std::vector<PathologicalCase> out;
  for (const json& c : load()) out.push_back({c});
  return out;
}

class Pathological : public ::testing::TestWithParam<PathologicalCase> {};

TEST_P(Pathological, MatchesIndependentMinimumTimeOrFailsWithItsCode) {
  const json& c = GetParam().data;
  const json& req = c.at("request");
  const json& v = req.at("vehicle");
  const HeaveModel model{v.at("inertia_kg"), v.at("drag_kg_per_m"), v.at("net_buoyancy_n")};
  Constraints constraints{{req.at("thrust").at("min_n"), req.at("thrust").at("max_n")}};
  if (req.contains("max_speed_m_s")) constraints.max_speed = req.at("max_speed_m_s");
  State start;
  if (req.contains("start")) start = {req["start"].at("depth_m"), req["start"].at("velocity_m_s")};
  const PlanResult r = TimeOptimalPlanner(model, constraints).plan(start, req.at("target_depth_m"));
  const json& expect = c.at("expect");
  if (expect.contains("error")) {
    EXPECT_EQ(name(r.code), expect["error"].at("code").get<std::string>());
    return;
  }
  ASSERT_TRUE(r.ok()) << message(r.code);
  const double duration = expect.at("duration_s");
  EXPECT_NEAR(r.plan.duration(), duration, 1e-12 * duration);
  if (expect.contains("kind")) {
    EXPECT_EQ(name(r.plan.kind()), expect["kind"].get<std::string>());
  }
  if (expect.contains("phases")) {
    std::vector<std::string> kinds;
    for (const Phase& p : r.plan.phases()) kinds.emplace_back(name(p.kind));
    EXPECT_EQ(kinds, expect["phases"].get<std::vector<std::string>>());
  }
  test::expect_plan_within_bounds(r.plan, constraints.thrust);
}

INSTANTIATE_TEST_SUITE_P(DataFile, Pathological, ::testing::ValuesIn(cases()), [](const auto& param_info) {
  std::string n = param_info.param.data.at("name");
  for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
});

}  // namespace
}  // namespace heave
