// Energy through the endpoints: energy_wh recomputed from the returned phases with an interpolation of
// the test's own, the battery report, the energy objective against a brute force over max_speed_m_s
// through /plan itself, and the refusals of bad power models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "heave/api/handlers.hpp"
#include "support_api.hpp"
#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::json;

const json kTable = json::array({json::array({-40, 420}), json::array({-20, 160}), json::array({0, 0}),
                                 json::array({20, 110}), json::array({40, 300})});

double table_power(double u) {
  for (std::size_t i = 1; i < kTable.size(); ++i) {
    const double u0 = kTable[i - 1][0], p0 = kTable[i - 1][1], u1 = kTable[i][0], p1 = kTable[i][1];
    if (u <= u1) return p0 + (u - u0) * (p1 - p0) / (u1 - u0);
  }
  return kTable.back()[1];
}

json power_request(double target) {
  json req = test::remus_request(target);
  req["power"] = {{"hotel_w", 30}, {"thrusters", {{"table", kTable}}}};
  req["samples"] = 0;
  return req;
}

json ok(const Response& r) {
  EXPECT_EQ(r.status, 200) << r.body;
  return r.status == 200 ? json::parse(r.body) : json::object();
}

double phases_energy_wh(const json& plan, double hotel) {
  double wh = 0;
  for (const json& p : plan["phases"]) {
    const double dt = p["end_s"].get<double>() - p["start_s"].get<double>();
    const double e = (hotel + table_power(p["thrust_n"].get<double>())) * dt / 3600.0;
    EXPECT_NEAR(p["energy_wh"].get<double>(), e, 1e-12 * (1 + e));
    wh += e;
  }
  return wh;
}

TEST(EnergyHandler, PlanEnergyIsRecomputedFromItsPhases) {
  json req = power_request(10);
  req["start"] = {{"depth_m", 1}, {"velocity_m_s", -0.3}};
  req["max_speed_m_s"] = 0.3;
  const json res = ok(handle_plan(req.dump()));
  const double wh = phases_energy_wh(res["plan"], 30);
  EXPECT_NEAR(res["plan"]["energy_wh"].get<double>(), wh, 1e-12 * wh);
  EXPECT_NEAR(res["feasibility"]["hover_power_w"].get<double>(), 30 + table_power(7), 1e-12);
  EXPECT_FALSE(res["feasibility"].contains("battery"));
}

TEST(EnergyHandler, MomentumTheoryWithTheDefaultDensity) {
  json req = test::remus_request(5);
  req["power"] = {{"thrusters", {{"disk_area_m2", 0.01}, {"efficiency", 0.5}}}};  // hotel 40 W by default
  const json res = ok(handle_plan(req.dump()));
  double wh = 0;
  for (const json& p : res["plan"]["phases"]) {
    const double u = std::abs(p["thrust_n"].get<double>());
    wh += (40 + u * std::sqrt(u) / (0.5 * std::sqrt(2 * 1025 * 0.01))) *
          (p["end_s"].get<double>() - p["start_s"].get<double>()) / 3600.0;
  }
  EXPECT_NEAR(res["plan"]["energy_wh"].get<double>(), wh, 1e-12 * wh);
}

TEST(EnergyHandler, ScheduleLegsHoverThroughTheirDwellsAndTheBatteryReportsWhatRemains) {
  json req = power_request(0);
  req.erase("target_depth_m");
  req["legs"] = json::array({{{"target_depth_m", 10}, {"dwell_s", 60}}, {{"target_depth_m", 2}, {"dwell_s", 30}}});
  req["battery_wh"] = 2.0;
  req["battery_reserve_fraction"] = 0.2;
  const json res = ok(handle_schedule(req.dump()));
  const json& legs = res["schedule"]["legs"];
  const double hover = 30 + table_power(7);
  double total = 0;
  std::vector<double> remaining;
  for (const json& leg : legs) {
    const double e = phases_energy_wh(leg["plan"], 30) + hover * leg["dwell_s"].get<double>() / 3600.0;
    EXPECT_NEAR(leg["energy_wh"].get<double>(), e, 1e-12 * e);
    total += e;
    remaining.push_back(2.0 - total);
  }
  EXPECT_NEAR(res["schedule"]["energy_wh"].get<double>(), total, 1e-12 * total);
  const json& b = res["feasibility"]["battery"];
  EXPECT_EQ(b["capacity_wh"], 2.0);
  EXPECT_NEAR(b["reserve_wh"].get<double>(), 0.4, 1e-15);
  EXPECT_NEAR(b["required_wh"].get<double>(), total, 1e-12 * total);
  EXPECT_EQ(b["fits"].get<bool>(), total <= 1.6);
  ASSERT_EQ(b["remaining_after_legs_wh"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(b["remaining_after_legs_wh"][i].get<double>(), remaining[i], 1e-12);
  // A battery too small for it.
  req["battery_wh"] = total * 1.1;
  EXPECT_FALSE(ok(handle_schedule(req.dump()))["feasibility"]["battery"]["fits"].get<bool>());  // 0.2 reserve
  req["battery_reserve_fraction"] = 0.05;
  EXPECT_TRUE(ok(handle_schedule(req.dump()))["feasibility"]["battery"]["fits"].get<bool>());
}

TEST(EnergyHandler, TheEnergyObjectiveBeatsEveryMaxSpeedAPlanCanBeAskedFor) {
  for (const double target : {3.0, 25.0, -8.0}) {
    json req = power_request(target);
    req["objective"] = "energy";
    const json res = ok(handle_plan(req.dump()));
    const double best = res["plan"]["energy_wh"].get<double>();
    EXPECT_EQ(res["objective"], "energy");
    EXPECT_LE(best, res["time_optimal"]["energy_wh"].get<double>());
    EXPECT_GE(res["plan"]["duration_s"].get<double>(), res["time_optimal"]["duration_s"].get<double>());
    // Brute force through the endpoint: 400 speed limits up to the time-optimal plan's peak speed.
    const double peak = res["time_optimal"]["peak_speed_m_s"].get<double>();
    json probe = power_request(target);
    for (int i = 1; i <= 400; ++i) {
      probe["max_speed_m_s"] = peak * std::pow(1e-3, 1.0 - i / 400.0);
      const Response r = handle_plan(probe.dump());
      if (r.status != 200) continue;
      EXPECT_GE(json::parse(r.body)["plan"]["energy_wh"].get<double>(), best * (1 - 1e-9)) << target << " " << i;
    }
  }
}

TEST(EnergyHandler, BadPowerModelsAreNamedByField) {
  const std::pair<json, std::string> cases[] = {
      {{{"thrusters", {{"table", json::array({json::array({-40, 10}), json::array({-50, 20}), json::array({40, 30})})}}}}, "/power/thrusters/table/1/0"},
      {{{"thrusters", {{"table", json::array({json::array({-40, 10}), json::array({40, -20})})}}}}, "/power/thrusters/table/1/1"},
      {{{"thrusters", {{"table", json::array({json::array({-20, 10}), json::array({40, 20})})}}}}, "/power/thrusters/table"},
      {{{"thrusters", {{"table", json::array({json::array({-40, 10})})}}}}, "/power/thrusters/table"},
      {{{"thrusters", {{"table", json::array({json::array({-40}), json::array({40, 2})})}}}}, "/power/thrusters/table/0"},
      {{{"hotel_w", -1}, {"thrusters", {{"disk_area_m2", 0.01}, {"efficiency", 0.5}}}}, "/power/hotel_w"},
      {{{"thrusters", {{"disk_area_m2", 0.01}, {"efficiency", 0}}}}, "/power/thrusters/efficiency"},
      {{{"thrusters", {{"disk_area_m2", -0.01}, {"efficiency", 0.5}}}}, "/power/thrusters/disk_area_m2"},
      {{{"thrusters", {{"disk_area_m2", 0.01}}}}, "/power/thrusters/efficiency"},
      {{{"hotel_w", 10}}, "/power/thrusters"},
  };
  for (const auto& [power, field] : cases) {
    json req = test::remus_request(2);
    req["power"] = power;
    const json p = test::expect_problem(handle_plan(req.dump()), 422);
    const auto f = test::fields(p);
    EXPECT_NE(std::find(f.begin(), f.end(), field), f.end()) << power.dump() << " -> " << p.dump();
  }
  json req = test::remus_request(2);
  req["battery_wh"] = 100;
  req["objective"] = "energy";
  const auto f = test::fields(test::expect_problem(handle_plan(req.dump()), 422));
  EXPECT_NE(std::find(f.begin(), f.end(), "/battery_wh"), f.end());
  EXPECT_NE(std::find(f.begin(), f.end(), "/objective"), f.end());
}

TEST(EnergyHandler, SimulationsIntegrateTheAppliedPowerAndMonteCarloGivesItsPercentiles) {
  json req = test::simulation_request();
  req["power"] = {{"hotel_w", 30}, {"thrusters", {{"table", kTable}}}};
  const json one = test::answer(handle_simulate, req);
  ASSERT_TRUE(one["metrics"].contains("energy_wh")) << one["metrics"].dump();
  const double e = one["metrics"]["energy_wh"].get<double>();
  // At least the hotel load over the horizon, at most the hotel and the table's largest power.
  const double horizon = one["grid"]["horizon_s"].get<double>();
  EXPECT_GT(e, 30 * horizon / 3600.0);
  EXPECT_LT(e, (30 + 420) * horizon / 3600.0);
  // The actuator range is wider than the table: refused.
  req["actuator"] = {{"min_n", -50.0}, {"max_n", 40.0}};
  const auto f = test::fields(test::expect_problem(handle_simulate(req.dump()), 422));
  EXPECT_EQ(f, std::vector<std::string>{"/power/thrusters/table"});
  req["actuator"] = {{"min_n", -40.0}, {"max_n", 40.0}};
  req["series_points"] = 0;
  req["monte_carlo"] = {{"runs", 12}, {"band_points", 0}, {"worst_by", "max_error_m"}};
  const json mc = test::answer(handle_montecarlo, req);
  const json& p = mc["energy_wh"];
  EXPECT_LE(p["min"].get<double>(), p["p50"].get<double>());
  EXPECT_LE(p["p50"].get<double>(), p["p95"].get<double>());
  EXPECT_LE(p["p95"].get<double>(), p["max"].get<double>());
  // The worst run's replay carries the power model and gives its energy bit for bit.
  const json replay = test::answer(handle_simulate, mc["worst"]["replay"]);
  EXPECT_EQ(replay["metrics"]["energy_wh"], mc["worst"]["metrics"]["energy_wh"]);
}

}  // namespace
}  // namespace heave::api
