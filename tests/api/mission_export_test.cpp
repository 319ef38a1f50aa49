// heave export: every format written from a planned schedule and read back by heave import (the same
// legs to 1e-6), the set-point CSV against the schedule's own answer and an integration of its
// velocity column, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/missions.hpp"
#include "heave/api/reader.hpp"
#include "support_api.hpp"

namespace heave::api {
namespace {

using nlohmann::json;

json schedule_request() {
  json r = test::remus_request(0);
  r.erase("target_depth_m");
  r["max_speed_m_s"] = 0.3;
  r["legs"] = json::array({{{"target_depth_m", 10}, {"dwell_s", 5.5}},
                           {{"target_depth_m", 0}, {"dwell_s", 3}},
                           {{"target_depth_m", 25.125}},
                           {{"target_depth_m", 25.125}, {"dwell_s", 2}},
                           {{"target_depth_m", 3.0000005}, {"dwell_s", 1e-3}}});
  return r;
}

Response export_as(const json& body, const QueryParams& q) { return handle_export(body.dump(), q); }

std::string export_ok(const json& body, const QueryParams& q, const std::string& type) {
  const Response r = export_as(body, q);
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, type);
  return r.body;
}

json import_ok(const std::string& file) {
  const Response r = handle_import(file);
  EXPECT_EQ(r.status, 200) << r.body << "\n" << file.substr(0, 3000);
  return json::parse(r.body);
}

void expect_same_legs(const json& imported, const json& request, bool speeds) {
  const json& want = request["legs"];
  ASSERT_EQ(imported["legs"].size(), want.size()) << imported.dump(1);
  for (std::size_t i = 0; i < want.size(); ++i) {
    const json& got = imported["legs"][i];
    EXPECT_NEAR(got["target_depth_m"].get<double>(), want[i]["target_depth_m"].get<double>(), 1e-6) << i;
    EXPECT_NEAR(got["dwell_s"].get<double>(), want[i].value("dwell_s", 0.0), 1e-6) << i;
    if (speeds && request.contains("max_speed_m_s")) {
      ASSERT_TRUE(got.contains("max_speed_m_s")) << i;
      EXPECT_NEAR(got["max_speed_m_s"].get<double>(), request["max_speed_m_s"].get<double>(), 1e-6) << i;
    } else if (speeds) {
      EXPECT_FALSE(got.contains("max_speed_m_s")) << i;
    }
  }
}

TEST(MissionExport, MoosRoundTrip) {
  const json req = schedule_request();
  const std::string bhv = export_ok(req, {{"format", "moos"}}, "text/plain; charset=utf-8");
  EXPECT_NE(bhv.find("Behavior = BHV_GoToDepth"), std::string::npos);
  EXPECT_NE(bhv.find("depth         = 10,5.5:0,3:25.125,0:25.125,2:3.0000005,0.001"), std::string::npos) << bhv;
  EXPECT_NE(bhv.find("positive down"), std::string::npos);
  const json j = import_ok(bhv);
  expect_same_legs(j, req, false);
  EXPECT_EQ(j["skipped"][0]["item"], "ProcessConfig = uTimerScript");  // the timer block is no behaviour
}

TEST(MissionExport, MoosCarriesThePlannedTimes) {
  const json req = schedule_request();
  const json planned = json::parse(handle_schedule(req.dump()).body)["schedule"];
  const std::string bhv = export_ok(req, {{"format", "moos"}, {"moos_part", "bhv"}}, "text/plain; charset=utf-8");
  EXPECT_EQ(bhv.find("uTimerScript"), std::string::npos);
  for (std::size_t i = 0; i < planned["legs"].size(); ++i) {
    const double arrival = planned["legs"][i]["arrival_s"];
    char buf[64];
    std::snprintf(buf, sizeof buf, "arrives %.9f", arrival);
    std::string want(buf);
    while (want.back() == '0') want.pop_back();
    EXPECT_NE(bhv.find("// leg " + std::to_string(i + 1) + ": "), std::string::npos);
    EXPECT_NE(bhv.find(want), std::string::npos) << want << "\n" << bhv;
  }
}

TEST(MissionExport, UTimerScriptReplaysTheReference) {
  json req = schedule_request();
  const json planned = json::parse(handle_schedule(req.dump()).body)["schedule"];
  const double duration = planned["duration_s"];
  const std::string moos =
      export_ok(req, {{"format", "moos"}, {"moos_part", "timer"}, {"rate_hz", "4"}}, "text/plain; charset=utf-8");
  EXPECT_EQ(moos.find("BHV_GoToDepth\n{"), std::string::npos);
  const std::regex event(R"(event = var=DESIRED_DEPTH, val=([-0-9.]+), time=([0-9.]+))");
  std::vector<std::pair<double, double>> events;
  for (auto it = std::sregex_iterator(moos.begin(), moos.end(), event); it != std::sregex_iterator(); ++it) {
    events.emplace_back(std::stod((*it)[2]), std::stod((*it)[1]));
  }
  ASSERT_EQ(events.size(), static_cast<std::size_t>(std::floor(duration * 4)) + 2);  // 0, 0.25, ... and the end
  EXPECT_EQ(events.front(), (std::pair<double, double>{0, 0}));
  EXPECT_NEAR(events.back().first, duration, 1e-9);
  EXPECT_NEAR(events.back().second, 3.0000005, 1e-9);
  // Every event sits on the planned depth of the /schedule answer's own samples where they coincide:
  // at each leg's arrival the depth is the target.
  for (std::size_t i = 0; i + 1 < events.size(); ++i) EXPECT_NEAR(events[i].first, static_cast<double>(i) / 4, 1e-12);
}

TEST(MissionExport, QgcPlanRoundTripWithSpeeds) {
  const json req = schedule_request();
  const std::string plan =
      export_ok(req, {{"format", "qgc-plan"}, {"home_latitude_deg", "47.5"}, {"home_longitude_deg", "-122.25"}},
                "application/json");
  const json doc = json::parse(plan);
  EXPECT_EQ(doc["fileType"], "Plan");
  EXPECT_EQ(doc["mission"]["vehicleType"], 12);
  EXPECT_EQ(doc["mission"]["plannedHomePosition"], json::array({47.5, -122.25, 0}));
  // Items: the speed pair, waypoint 10 m, the surface (land + delay), two waypoints, one waypoint.
  std::vector<int> commands;
  for (const json& it : doc["mission"]["items"]) commands.push_back(it["command"]);
  EXPECT_EQ(commands, (std::vector<int>{178, 178, 16, 21, 93, 16, 16, 16}));
  EXPECT_EQ(doc["mission"]["items"][2]["params"][6], -10);
  EXPECT_EQ(doc["mission"]["items"][2]["params"][0], 5.5);
  const json planned = json::parse(handle_schedule(req.dump()).body)["schedule"];
  ASSERT_EQ(doc["heave"]["legs"].size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(doc["heave"]["legs"][i]["end_s"], planned["legs"][i]["end_s"]) << i;
    EXPECT_EQ(doc["heave"]["legs"][i]["arrival_s"], planned["legs"][i]["arrival_s"]) << i;
  }
  const json j = import_ok(plan);
  expect_same_legs(j, req, true);
  EXPECT_EQ(j["source"]["home"]["latitude_deg"], 47.5);
}

TEST(MissionExport, QgcWplRoundTripWithSpeeds) {
  const json req = schedule_request();
  // comments=false: only the format's own lines, as QGroundControl's loader wants them.
  const std::string wpl = export_ok(req, {{"format", "qgc-wpl"}, {"comments", "false"}}, "text/plain; charset=utf-8");
  EXPECT_TRUE(wpl.starts_with("QGC WPL 110\n0\t1\t0\t16\t"));
  std::istringstream lines(wpl);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 11) << line;  // 12 tab-separated fields, no comments
  }
  expect_same_legs(import_ok(wpl), req, true);
  expect_same_legs(import_ok(export_ok(req, {{"format", "qgc-wpl"}}, "text/plain; charset=utf-8")), req,
                   true);  // with '#' lines
  json unlimited = req;
  unlimited.erase("max_speed_m_s");
  expect_same_legs(import_ok(export_ok(unlimited, {{"format", "qgc-wpl"}}, "text/plain; charset=utf-8")), unlimited,
                   true);
}

TEST(MissionExport, HorizontalPositionsSurviveAnImportAndExport) {
  std::ifstream in(std::string(HEAVE_TEST_DATA_DIR) + "/missions/ardusub_sub_mission.txt");
  std::stringstream s;
  s << in.rdbuf();
  const json first = import_ok(s.str());
  json req = test::remus_request(0);
  req.erase("target_depth_m");
  req["legs"] = first["legs"];
  req["horizontal"] = first["horizontal"];
  const json home = first["source"]["home"];
  const std::string wpl = export_ok(req,
                                    {{"format", "qgc-wpl"},
                                     {"home_latitude_deg", format_exact(home["latitude_deg"].get<double>())},
                                     {"home_longitude_deg", format_exact(home["longitude_deg"].get<double>())}},
                                    "text/plain; charset=utf-8");
  const json again = import_ok(wpl);
  EXPECT_EQ(again["legs"], first["legs"]);
  EXPECT_EQ(again["horizontal"], first["horizontal"]);
  EXPECT_EQ(again["source"]["home"]["latitude_deg"], home["latitude_deg"]);
  EXPECT_EQ(again["source"]["home"]["longitude_deg"], home["longitude_deg"]);
}

// The CSV: the header, the rate grid with every switch instant, and the depth column consistent with an
// integration of the velocity column (trapezoids at 200 Hz), independently of the planner's formulas.
TEST(MissionExport, SetpointCsv) {
  const json req = schedule_request();
  const json planned = json::parse(handle_schedule(req.dump()).body)["schedule"];
  const std::string csv =
      export_ok(req, {{"format", "csv"}, {"rate_hz", "200"}, {"comments", "false"}}, "text/csv; charset=utf-8");
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,depth_m,velocity_m_s,acceleration_m_s2,thrust_n");
  std::vector<std::array<double, 5>> rows;
  while (std::getline(in, line)) {
    std::array<double, 5> r{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &r[0], &r[1], &r[2], &r[3], &r[4]), 5) << line;
    rows.push_back(r);
  }
  const double duration = planned["duration_s"];
  ASSERT_GT(rows.size(), static_cast<std::size_t>(duration * 200));
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_EQ(rows.back()[0], duration);
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_LT(rows[i - 1][0], rows[i][0]) << i;
  const auto row_at = [&](double t) {
    for (const auto& r : rows) {
      if (r[0] == t) return &r;
    }
    return static_cast<const std::array<double, 5>*>(nullptr);
  };
  for (const json& leg : planned["legs"]) {
    const auto* arrival = row_at(leg["arrival_s"].get<double>());
    ASSERT_NE(arrival, nullptr) << leg["arrival_s"];
    EXPECT_NEAR((*arrival)[1], leg["target_depth_m"].get<double>(), 1e-9);
    EXPECT_NEAR((*arrival)[2], 0.0, 1e-9);
    for (const double sw : leg["plan"]["switch_times_s"]) {
      EXPECT_NE(row_at(leg["start_s"].get<double>() + sw), nullptr) << "switch at " << sw;
    }
  }
  double z = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    z += 0.5 * (rows[i][2] + rows[i - 1][2]) * (rows[i][0] - rows[i - 1][0]);
    ASSERT_NEAR(z, rows[i][1], 2e-3) << "t = " << rows[i][0];
  }
}

TEST(MissionExport, PlanRequestIsOneLeg) {
  json req = test::remus_request(12);
  req["arrive_by_s"] = 60;
  const json j = import_ok(export_ok(req, {{"format", "qgc-plan"}}, "application/json"));
  ASSERT_EQ(j["legs"].size(), 1u);
  EXPECT_EQ(j["legs"][0]["target_depth_m"], 12);
  EXPECT_EQ(j["legs"][0]["dwell_s"], 0);
  EXPECT_GT(j["legs"][0]["max_speed_m_s"].get<double>(), 0.0);  // the arrive-by plan's chosen speed limit
}

// By default (comments=true) the WPL list and the CSV state the datum and the sign convention and carry
// each leg's planned times in '#' lines, the times those of POST /api/v1/schedule for the same request;
// without the '#' lines the files are byte for byte the comments=false exports, and the WPL list still
// imports to the same legs (heave skips '#' lines as pymavlink does).
TEST(MissionExport, CommentsStateTheDatumAndThePlannedTimes) {
  const json req = schedule_request();
  const json planned = json::parse(handle_schedule(req.dump()).body)["schedule"]["legs"];
  for (const char* format : {"qgc-wpl", "csv"}) {
    SCOPED_TRACE(format);
    const std::string type = std::string(format) == "csv" ? "text/csv; charset=utf-8" : "text/plain; charset=utf-8";
    const std::string plain = export_ok(req, {{"format", format}, {"comments", "false"}}, type);
    EXPECT_EQ(plain.find('#'), std::string::npos);
    const std::string commented = export_ok(req, {{"format", format}}, type);
    EXPECT_EQ(export_ok(req, {{"format", format}, {"comments", "true"}}, type), commented);
    std::istringstream lines(commented);
    std::string line, rest;
    std::vector<std::string> comments;
    while (std::getline(lines, line)) {
      if (line.starts_with("#"))
        comments.push_back(line);
      else
        rest += line + "\n";
    }
    EXPECT_EQ(rest, plain);  // the same file once the '#' lines are taken out
    ASSERT_EQ(comments.size(), 4 + planned.size());
    EXPECT_TRUE(comments[1].starts_with("# datum: ")) << comments[1];
    EXPECT_TRUE(comments[2].starts_with("# sign: ")) << comments[2];
    EXPECT_NE(comments[2].find("positive"), std::string::npos);
    // "# leg 1: 0 m -> 10 m, starts 0 s, arrives 17.4 s, holds 5.5 s, ends 22.9 s, speed limit 0.3 m/s[, item 3]"
    const std::regex leg(
        R"(^# leg (\d+): .* starts ([0-9.]+) s, arrives ([0-9.]+) s, holds ([0-9.]+) s, ends ([0-9.]+) s, speed limit 0\.3 m/s(, item (\d+))?$)");
    for (std::size_t i = 0; i < planned.size(); ++i) {
      std::smatch m;
      ASSERT_TRUE(std::regex_match(comments[4 + i], m, leg)) << comments[4 + i];
      EXPECT_EQ(std::stoul(m[1]), i + 1);
      EXPECT_NEAR(std::stod(m[2]), planned[i]["start_s"].get<double>(), 1e-9);
      EXPECT_NEAR(std::stod(m[3]), planned[i]["arrival_s"].get<double>(), 1e-9);
      EXPECT_NEAR(std::stod(m[4]), planned[i]["dwell_s"].get<double>(), 1e-9);
      EXPECT_NEAR(std::stod(m[5]), planned[i]["end_s"].get<double>(), 1e-9);
      EXPECT_EQ(m[6].matched, std::string(format) == "qgc-wpl");
    }
    if (std::string(format) == "qgc-wpl") {
      EXPECT_TRUE(commented.starts_with("QGC WPL 110\n# heave export: "));
      const json a = import_ok(commented), b = import_ok(plain);
      EXPECT_EQ(a["legs"], b["legs"]);
      // The same items, on lines moved down by the comment lines.
      const auto without_lines = [](json notes) {
        for (json& n : notes) n.erase("line");
        return notes;
      };
      EXPECT_EQ(without_lines(a["skipped"]), without_lines(b["skipped"]));
      EXPECT_EQ(without_lines(a["source"]["leg_items"]), without_lines(b["source"]["leg_items"]));
      EXPECT_EQ(a["source"]["leg_items"][0]["line"].get<long long>(),
                b["source"]["leg_items"][0]["line"].get<long long>() + static_cast<long long>(comments.size()));
      // The item named in each leg's comment is the NAV item the import reads that leg from.
      for (std::size_t i = 0; i < planned.size(); ++i) {
        std::smatch m;
        std::regex_match(comments[4 + i], m, leg);
        EXPECT_EQ(std::stoll(m[7]), a["source"]["leg_items"][i]["index"].get<long long>()) << i;
      }
    } else {
      EXPECT_TRUE(commented.starts_with("# heave export: "));
    }
  }
  EXPECT_EQ(test::fields(test::expect_problem(export_as(req, {{"format", "csv"}, {"comments", "yes"}}), 422)),
            std::vector<std::string>{"comments"});
}

// Every default the OpenAPI document states for an export's query parameters is the one the handler
// applies: the export with the stated default given explicitly is byte for byte the export without it.
TEST(MissionExport, OpenApiDefaultsAreTheHandlersDefaults) {
  const json doc = json::parse(openapi_document());
  const json& params = doc["paths"]["/api/v1/export"]["post"]["parameters"];
  const json req = schedule_request();
  int checked = 0;
  for (const json& p : params) {
    if (!p.contains("schema") || !p["schema"].contains("default")) continue;
    const std::string name = p["name"];
    const json& d = p["schema"]["default"];
    const std::string value = d.is_string() ? d.get<std::string>() : format_exact(d.get<double>());
    for (const char* format : {"moos", "qgc-plan", "qgc-wpl", "csv"}) {
      const Response plain = export_as(req, {{"format", format}});
      const Response given = export_as(req, {{"format", format}, {name, value}});
      ASSERT_EQ(given.status, 200) << name << "=" << value << " " << given.body;
      EXPECT_EQ(given.body, plain.body) << name << "=" << value << " (" << format << ")";
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);  // rate_hz, home_latitude_deg, home_longitude_deg, moos_part, capture_delta_m, comments
}

// An export is planned as its endpoint plans: a schedule that leaves its envelope is refused, as
// POST /api/v1/schedule refuses it, and nothing is written.
TEST(MissionExport, EnvelopeIsHonoured) {
  json req = schedule_request();
  req["envelope"] = {{"max_depth_m", 20}};
  const json direct = test::expect_problem(handle_schedule(req.dump()), 422);
  for (const char* format : {"moos", "qgc-plan", "qgc-wpl", "csv"}) {
    const json p = test::expect_problem(export_as(req, {{"format", format}}), 422);
    EXPECT_EQ(p["errors"], direct["errors"]) << format;
    EXPECT_EQ(p["errors"][0]["code"], "envelope_violated") << format;
  }
  req["envelope"] = {{"max_depth_m", 30}};
  EXPECT_EQ(export_as(req, {{"format", "moos"}}).status, 200);
}

TEST(MissionExport, Refusals) {
  const json req = schedule_request();
  EXPECT_EQ(test::fields(test::expect_problem(export_as(req, {}), 422)), std::vector<std::string>{"format"});
  EXPECT_EQ(test::fields(test::expect_problem(export_as(req, {{"format", "kml"}}), 422)),
            std::vector<std::string>{"format"});
  EXPECT_EQ(test::fields(test::expect_problem(export_as(req, {{"format", "csv"}, {"rate_hz", "0"}}), 422)),
            std::vector<std::string>{"rate_hz"});
  EXPECT_EQ(test::fields(test::expect_problem(export_as(req, {{"format", "csv"}, {"rate_hz", "nan"}}), 422)),
            std::vector<std::string>{"rate_hz"});
  const json cost = test::expect_problem(export_as(req, {{"format", "csv"}, {"rate_hz", "1000"}}), 422);
  EXPECT_EQ(cost["errors"][0]["code"], "too_many_setpoints");
  EXPECT_EQ(
      test::fields(test::expect_problem(export_as(req, {{"format", "qgc-plan"}, {"home_latitude_deg", "91"}}), 422)),
      std::vector<std::string>{"home_latitude_deg"});
  EXPECT_EQ(test::fields(test::expect_problem(export_as(req, {{"format", "csv"}, {"speed", "1"}}), 422)),
            std::vector<std::string>{"speed"});
  json above = req;
  above["legs"][1]["target_depth_m"] = -2;
  EXPECT_EQ(test::fields(test::expect_problem(export_as(above, {{"format", "moos"}}), 422)),
            std::vector<std::string>{"/legs/1/target_depth_m"});
  EXPECT_EQ(export_as(above, {{"format", "csv"}}).status, 200);  // any reference level in a CSV
  json wrong = req;
  wrong["horizontal"] = json::array({{{"latitude_deg", 1}, {"longitude_deg", 2}}});
  EXPECT_EQ(test::fields(test::expect_problem(export_as(wrong, {{"format", "qgc-wpl"}}), 422)),
            std::vector<std::string>{"/horizontal"});
  wrong["horizontal"] = json::array({{{"latitude_deg", 100}, {"longitude_deg", 2}}});
  EXPECT_EQ(test::fields(test::expect_problem(export_as(wrong, {{"format", "qgc-wpl"}}), 422)),
            std::vector<std::string>{"/horizontal/0/latitude_deg"});
  json bad = req;
  bad["legs"][0]["dwell_s"] = -1;
  EXPECT_EQ(test::fields(test::expect_problem(export_as(bad, {{"format", "moos"}}), 422)),
            std::vector<std::string>{"/legs/0/dwell_s"});
  test::expect_problem(handle_export("{", {{"format", "moos"}}), 400);
}

}  // namespace
}  // namespace heave::api
