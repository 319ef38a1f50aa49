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
      {{{"thrusters",
         {{"table", json::array({json::array({-40, 10}), json::array({-50, 20}), json::array({40, 30})})}}}},
       "/power/thrusters/table/1/0"},
      {{{"thrusters", {{"table", json::array({json::array({-40, 10}), json::array({40, -20})})}}}},
       "/power/thrusters/table/1/1"},
      {{{"thrusters", {{"table", json::array({json::array({-20, 10}), json::array({40, 20})})}}}},
       "/power/thrusters/table"},
      {{{"thrusters", {{"table", json::array({json::array({-40, 10})})}}}}, "/power/thrusters/table"},
      {{{"thrusters", {{"table", json::array({json::array({-40}), json::array({40, 2})})}}}},
       "/power/thrusters/table/0"},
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

// The least-energy plan is searched inside the envelope: a gentle brake that would carry a moving start
// beyond the depth rating is not a candidate, so the answer is a plan inside (at worst the time-optimal
// one, which the designed thrust keeps inside), never a refusal that claims no thrust can stop it.
TEST(EnergyHandler, TheEnergyObjectiveKeepsToTheEnvelope) {
  for (const double sign : {1.0, -1.0}) {
    json req = test::remus_request(sign > 0 ? 3.0 : 8.0);
    req["thrust"] = {{"min_n", -30}, {"max_n", 30}};
    req["samples"] = 0;
    req["power"] = {{"hotel_w", 5}, {"thrusters", {{"disk_area_m2", 0.01}, {"efficiency", 0.5}}}};
    req["start"] = {{"depth_m", 5}, {"velocity_m_s", sign > 0 ? 0.8 : -0.6}};
    const json fastest = ok(handle_plan(req.dump()));
    req["objective"] = "energy";
    const json free = ok(handle_plan(req.dump()));
    // The envelope half-way between the time-optimal plan's extreme and the free energy plan's.
    double fast_extreme = 5, free_extreme = 5;
    for (const json& ph : fastest["plan"]["phases"]) {
      const double z = ph["end_depth_m"].get<double>();
      fast_extreme = sign > 0 ? std::max(fast_extreme, z) : std::min(fast_extreme, z);
    }
    for (const json& ph : free["plan"]["phases"]) {
      const double z = ph["end_depth_m"].get<double>();
      free_extreme = sign > 0 ? std::max(free_extreme, z) : std::min(free_extreme, z);
    }
    ASSERT_GT(sign * (free_extreme - fast_extreme), 1e-3) << "the free energy plan overshoots further";
    const double bound = 0.5 * (fast_extreme + free_extreme);
    req["envelope"] = sign > 0 ? json{{"max_depth_m", bound}} : json{{"min_depth_m", bound}};
    const json kept = ok(handle_plan(req.dump()));
    ASSERT_TRUE(kept.contains("plan"));
    const json& env = kept["envelope"];
    if (sign > 0)
      EXPECT_LE(env["deepest_m"].get<double>(), bound);
    else
      EXPECT_GE(env["shallowest_m"].get<double>(), bound);
    const double e = kept["plan"]["energy_wh"].get<double>();
    EXPECT_LE(e, fastest["plan"]["energy_wh"].get<double>() * (1 + 1e-12));
    EXPECT_GE(e, free["plan"]["energy_wh"].get<double>() * (1 - 1e-12));
  }
}

// A table whose power dips at an interior point (not monotone in |u|): the least-energy answer is not
// beaten by the family member that brakes exactly at that point (found by an independent brute force:
// brake at -14.07 N, cruise limit 0.15485 m/s).
TEST(EnergyHandler, TheEnergyObjectiveFindsTheTablePointThatBeatsTheGrid) {
  const json vehicle = {
      {"inertia_kg", 20.10891036997656}, {"drag_kg_per_m", 1234.727680496349}, {"net_buoyancy_n", 7.2896216136500405}};
  const json table =
      json::array({json::array({-54.069, 80.988}), json::array({-31.53, 33.276}), json::array({-27.004, 15.883}),
                   json::array({-14.655, 11.274}), json::array({-14.07, 3.446}), json::array({0.0, 2.153}),
                   json::array({8.949, 5.551}), json::array({30.086, 28.953}), json::array({57.976, 69.881})});
  json req = {{"vehicle", vehicle},
              {"target_depth_m", 3.674},
              {"samples", 0},
              {"power", {{"hotel_w", 48.05}, {"thrusters", {{"table", table}}}}},
              {"thrust", {{"min_n", -54.069}, {"max_n", 57.976}}}};
  json member = req;
  member["thrust"] = {{"min_n", -14.07}, {"max_n", 57.976}};
  member["max_speed_m_s"] = 0.15485;
  const double member_wh = ok(handle_plan(member.dump()))["plan"]["energy_wh"].get<double>();
  req["objective"] = "energy";
  const double answer_wh = ok(handle_plan(req.dump()))["plan"]["energy_wh"].get<double>();
  EXPECT_LE(answer_wh, member_wh * (1 + 1e-9));
}

}  // namespace
}  // namespace heave::api
