// heave import on real mission files (tests/data/missions, with their sources), each leg checked
// against a reading of the file by hand; and on malformed and hostile files.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "heave/api/limits.hpp"
#include "heave/api/missions.hpp"
#include "support_api.hpp"

namespace heave::api {
namespace {

using nlohmann::json;

std::string data_file(const std::string& name) {
  std::ifstream in(std::string(HEAVE_TEST_DATA_DIR) + "/missions/" + name, std::ios::binary);
  EXPECT_TRUE(in) << name;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json import_ok(const std::string& file, const QueryParams& q = {}) {
  const Response r = handle_import(file, q);
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  json j = json::parse(r.body);
  test::expect_all_finite(j);
  return j;
}

struct Leg {
  double depth, dwell;
};

void expect_legs(const json& j, const std::vector<Leg>& want) {
  ASSERT_EQ(j["legs"].size(), want.size()) << j.dump(1);
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_DOUBLE_EQ(j["legs"][i]["target_depth_m"].get<double>(), want[i].depth) << "leg " << i;
    EXPECT_DOUBLE_EQ(j["legs"][i]["dwell_s"].get<double>(), want[i].dwell) << "leg " << i;
  }
}

std::vector<long long> lines_of(const json& notes) {
  std::vector<long long> out;
  for (const json& n : notes) out.push_back(n.value("line", 0LL));
  return out;
}

// moos-ivp ivp/missions-test/nightly/n5_go_to_depth/beta.bhv, read by hand: three behaviours that set
// no depth (two BHV_Waypoint, one BHV_HSLine, lines 8, 31, 50), then BHV_GoToDepth (line 59) with
// depth = 15,30 (go to 15 m, hold 30 s), repeat = 0 (one pass), capture_delta = 1, duration = 3600.
// The first waypoint behaviour's own repeat = 1 and perpetual = true are not the depth behaviour's.
TEST(MissionImport, MoosIvpNightlyGoToDepth) {
  const json j = import_ok(data_file("moos-ivp_n5_go_to_depth_beta.bhv"));
  expect_legs(j, {{15, 30}});
  EXPECT_FALSE(j["legs"][0].contains("max_speed_m_s"));
  EXPECT_FALSE(j.contains("horizontal"));
  const json& s = j["source"];
  EXPECT_EQ(s["format"], "moos");
  EXPECT_EQ(s["behavior"], "bhv_go_to_depth");
  EXPECT_EQ(s["line"], 59);
  EXPECT_EQ(s["repeat"], 0);
  EXPECT_EQ(s["passes"], 1);
  EXPECT_EQ(s["perpetual"], false);
  EXPECT_EQ(s["capture_delta_m"], 1);
  EXPECT_EQ(s["duration_s"], 3600);
  EXPECT_NE(s["datum"].get<std::string>().find("surface"), std::string::npos);
  EXPECT_EQ(s["leg_items"][0]["line"], 66);
  EXPECT_EQ(lines_of(j["skipped"]), (std::vector<long long>{8, 31, 50}));
  EXPECT_EQ(j["skipped"][0]["item"], "BHV_Waypoint waypt_survey");
  EXPECT_EQ(j["skipped"][2]["item"], "BHV_HSLine hsline");
}

// ArduPilot Tools/autotest/ArduSub_Tests/DiveMission/sub_mission.txt, by hand: item 0 the home
// position (frame 0, 583.97 m AMSL); items 1-3 NAV_WAYPOINT in frame 3 at -50 m, no hold; item 4
// NAV_LOITER_TURNS (param1 = 1 turn) at -25 m; item 5 NAV_LAND: ArduSub surfaces there.
TEST(MissionImport, ArduSubDiveMission) {
  const json j = import_ok(data_file("ardusub_sub_mission.txt"));
  expect_legs(j, {{50, 0}, {50, 0}, {50, 0}, {25, 0}, {0, 0}});
  const json& s = j["source"];
  EXPECT_EQ(s["format"], "qgc-wpl");
  EXPECT_DOUBLE_EQ(s["home"]["latitude_deg"].get<double>(), -35.363262);
  EXPECT_DOUBLE_EQ(s["home"]["longitude_deg"].get<double>(), 149.165237);
  EXPECT_DOUBLE_EQ(s["home"]["altitude_m"].get<double>(), 583.969971);
  ASSERT_EQ(j["horizontal"].size(), 5u);
  EXPECT_DOUBLE_EQ(j["horizontal"][0]["latitude_deg"].get<double>(), 33.809780);
  EXPECT_DOUBLE_EQ(j["horizontal"][0]["longitude_deg"].get<double>(), -118.393982);
  EXPECT_DOUBLE_EQ(j["horizontal"][4]["latitude_deg"].get<double>(), 33.811207);
  EXPECT_DOUBLE_EQ(j["horizontal"][4]["longitude_deg"].get<double>(), -118.393036);
  EXPECT_EQ(lines_of(j["skipped"]), (std::vector<long long>{2}));  // the home line
  EXPECT_EQ(s["leg_items"][3]["index"], 4);
  EXPECT_EQ(s["leg_items"][3]["line"], 6);
  // The loiter's turns and the surfacing are qualified in notes.
  ASSERT_EQ(j["notes"].size(), 2u);
  EXPECT_EQ(j["notes"][0]["line"], 6);
  EXPECT_NE(j["notes"][0]["note"].get<std::string>().find("1 turn"), std::string::npos);
  EXPECT_EQ(j["notes"][1]["line"], 7);
}

// ArduPilot .../GripperMission/sub-gripper-mission.txt, by hand: home; a NAV_TAKEOFF (ArduSub runs
// none); three NAV_WAYPOINT at altitude 0 (ArduSub keeps the current depth: no depth is given), two
// DO_GRIPPER; the index 4 appears twice. No item changes depth: the import is refused, naming each.
TEST(MissionImport, ArduSubGripperMissionHasNoDepthChange) {
  const json p = test::expect_problem(handle_import(data_file("ardusub_sub-gripper-mission.txt")), 422);
  EXPECT_EQ(p["errors"][0]["code"], "no_depth_change");
  std::vector<std::string> fields;
  for (std::size_t i = 1; i < p["errors"].size(); ++i) fields.push_back(p["errors"][i]["field"]);
  EXPECT_EQ(fields, (std::vector<std::string>{"line 2", "line 3", "line 4", "line 5", "line 6", "line 7", "line 8"}));
  EXPECT_NE(p["errors"][2]["message"].get<std::string>().find("takeoff"), std::string::npos);
  EXPECT_NE(p["errors"][3]["message"].get<std::string>().find("current depth"), std::string::npos);
  EXPECT_NE(p["errors"][4]["message"].get<std::string>().find("GRIPPER"), std::string::npos);
}

// mavlink/qgroundcontrol src/MissionManager/UnitTest/SectionTest.plan, by hand: an aerial plan (old
// "coordinate" items): a takeoff, three waypoints at +20 m and a DO_MOUNT_CONTROL. ArduSub refuses a
// positive altitude, so nothing changes depth.
TEST(MissionImport, QgcSectionTestPlanIsAerial) {
  const json p = test::expect_problem(handle_import(data_file("qgroundcontrol_SectionTest.plan")), 422);
  ASSERT_EQ(p["errors"].size(), 6u);
  EXPECT_EQ(p["errors"][0]["code"], "no_depth_change");
  EXPECT_EQ(p["errors"][1]["field"], "/mission/items/0");
  EXPECT_NE(p["errors"][1]["message"].get<std::string>().find("TAKEOFF"), std::string::npos);
  for (const int i : {2, 3, 5}) {
    EXPECT_NE(p["errors"][i]["message"].get<std::string>().find("BAD NAV ALT"), std::string::npos) << i;
  }
  EXPECT_EQ(p["errors"][4]["field"], "/mission/items/3");
  EXPECT_NE(p["errors"][4]["message"].get<std::string>().find("MOUNT_CONTROL"), std::string::npos);
}

// The GoToDepth grammar as BHV_GoToDepth::setParam reads it: pairs over several depth lines, a pair
// without a time, repeat expands passes, perpetual noted.
TEST(MissionImport, MoosPairsRepeatAndPerpetual) {
  const json j = import_ok(
      "Behavior = BHV_GoToDepth {\n  name = dive\n  depth = 10,60 : 20\n  depth = 5.5,12.25\n  repeat = 1\n"
      "  perpetual = TRUE\n  arrival_delta = 0.5\n}\n");
  expect_legs(j, {{10, 60}, {20, 0}, {5.5, 12.25}, {10, 60}, {20, 0}, {5.5, 12.25}});
  EXPECT_EQ(j["source"]["passes"], 2);
  EXPECT_EQ(j["source"]["perpetual"], true);
  EXPECT_EQ(j["source"]["capture_delta_m"], 0.5);
  EXPECT_NE(j["notes"][0]["note"].get<std::string>().find("restarts"), std::string::npos);
}

TEST(MissionImport, MavlinkSpeedDelayAndHold) {
  // DO_CHANGE_SPEED before leg 2, NAV_DELAY after it, a waypoint at altitude 0 holding 4 s, a
  // LOITER_TIME of 30 s, then -2: back to no limit.
  const std::string wpl =
      "QGC WPL 110\n"
      "0\t1\t0\t16\t0\t0\t0\t0\t1.5\t2.5\t0\t1\n"
      "1\t0\t3\t16\t5\t0\t0\t0\t0\t0\t-10\t1\n"
      "2\t0\t2\t178\t1\t0.25\t-1\t0\t0\t0\t0\t1\n"
      "3\t0\t3\t16\t0\t0\t0\t0\t0\t0\t-30\t1\n"
      "4\t0\t2\t93\t7\t-1\t-1\t-1\t0\t0\t0\t1\n"
      "5\t0\t3\t16\t4\t0\t0\t0\t0\t0\t0\t1\n"
      "6\t0\t3\t19\t30\t0\t0\t0\t0\t0\t-12\t1\n"
      "7\t0\t2\t178\t1\t-2\t-1\t0\t0\t0\t0\t1\n"
      "8\t0\t3\t82\t0\t0\t0\t0\t0\t0\t-3\t1\n";
  const json j = import_ok(wpl);
  expect_legs(j, {{10, 5}, {30, 11}, {12, 30}, {3, 0}});
  EXPECT_FALSE(j["legs"][0].contains("max_speed_m_s"));
  EXPECT_EQ(j["legs"][1]["max_speed_m_s"], 0.25);
  EXPECT_EQ(j["legs"][2]["max_speed_m_s"], 0.25);
  EXPECT_FALSE(j["legs"][3].contains("max_speed_m_s"));
  EXPECT_EQ(lines_of(j["applied"]), (std::vector<long long>{4, 6, 7, 9}));
}

TEST(MissionImport, UnlimitedLoiterEndsTheMission) {
  const json j = import_ok(
      "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n1\t0\t3\t17\t0\t0\t0\t0\t0\t0\t-8\t1\n"
      "2\t0\t3\t16\t0\t0\t0\t0\t0\t0\t-20\t1\n");
  expect_legs(j, {{8, 0}});
  EXPECT_EQ(lines_of(j["skipped"]), (std::vector<long long>{2, 4}));
}

TEST(MissionImport, FormatForcedAndDetected) {
  const std::string wpl = data_file("ardusub_sub_mission.txt");
  EXPECT_EQ(import_ok(wpl, {{"format", "qgc-wpl"}})["source"]["format"], "qgc-wpl");
  const json p = test::expect_problem(handle_import(wpl, {{"format", "moos"}}), 422);
  EXPECT_EQ(p["errors"][0]["code"], "no_depth_change");
  EXPECT_EQ(test::fields(test::expect_problem(handle_import(wpl, {{"format", "kml"}}), 422)),
            std::vector<std::string>{"format"});
  EXPECT_EQ(test::fields(test::expect_problem(handle_import(wpl, {{"formt", "moos"}}), 422)),
            std::vector<std::string>{"formt"});
  // CR LF line ends read the same.
  std::string crlf;
  for (const char c : wpl) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(import_ok(crlf)["legs"], import_ok(wpl)["legs"]);
}

// Malformed and hostile files: a clear error naming the line or pointer, never a crash or a leg.
struct BadFile {
  const char* name;
  std::string file;
  std::string field;  // of the first error
  std::string code;
};

class MissionImportBad : public ::testing::TestWithParam<BadFile> {};

TEST_P(MissionImportBad, IsRefusedNamingTheFault) {
  const BadFile& b = GetParam();
  const Response r = handle_import(b.file);
  const json p = test::expect_problem(r, 422);
  ASSERT_FALSE(p["errors"].empty());
  EXPECT_EQ(p["errors"][0]["field"], b.field) << r.body;
  EXPECT_EQ(p["errors"][0]["code"], b.code) << r.body;
}

std::string million_lines() { return "QGC WPL 110\n" + std::string(1'000'000, '\n'); }
std::string many_items() {
  std::string s = "QGC WPL 110\n";
  for (int i = 0; i < 10'002; ++i) s += std::to_string(i) + "\t0\t3\t16\t0\t0\t0\t0\t0\t0\t-1\t1\n";
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Files, MissionImportBad,
    ::testing::Values(
        BadFile{"empty", "  \n", "", "required"},
        BadFile{"binary",
                std::string("\x7f"
                            "ELF\x02\x01\x01\0\0\0",
                            10),
                "", "not_text"},
        BadFile{"unknown", "hello world\n", "", "unknown_format"},
        BadFile{"plan_not_plan", R"({"fileType": "Survey"})", "/fileType", "choice"},
        BadFile{"plan_without_items", R"({"fileType": "Plan", "mission": {"items": []}})", "/mission/items",
                "no_depth_change"},
        BadFile{"plan_items_not_array", R"({"fileType": "Plan", "mission": {"items": 3}})", "/mission/items",
                "required"},
        BadFile{
            "plan_short_params",
            R"({"fileType": "Plan", "mission": {"items": [{"type": "SimpleItem", "command": 16, "frame": 3, "params": [0, 0]}]}})",
            "/mission/items/0/params", "size"},
        BadFile{
            "plan_absurd_depth",
            R"({"fileType": "Plan", "mission": {"items": [{"type": "SimpleItem", "command": 16, "frame": 3, "params": [0, 0, 0, 0, 0, 0, -1e300]}]}})",
            "/mission/items/0", "range"},
        BadFile{
            "plan_string_param",
            R"({"fileType": "Plan", "mission": {"items": [{"type": "SimpleItem", "command": 16, "frame": 3, "params": [0, 0, 0, 0, 0, 0, "-5"]}]}})",
            "/mission/items/0/params/6", "type"},
        BadFile{
            "plan_negative_hold",
            R"({"fileType": "Plan", "mission": {"items": [{"type": "SimpleItem", "command": 16, "frame": 3, "params": [-3, 0, 0, 0, 0, 0, -5]}]}})",
            "/mission/items/0", "range"},
        BadFile{
            "plan_absurd_speed",
            R"({"fileType": "Plan", "mission": {"items": [{"type": "SimpleItem", "command": 178, "frame": 2, "params": [1, 1e9, -1, 0, 0, 0, 0]}]}})",
            "/mission/items/0", "range"},
        BadFile{"wpl_version", "QGC WPL 120\n", "line 1", "choice"},
        BadFile{"wpl_short_line", "QGC WPL 110\n0\t1\t0\t16\t0\n", "line 2", "syntax"},
        BadFile{"wpl_text_field",
                "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n1\t0\t3\t16\tx\t0\t0\t0\t0\t0\t-5\t1\n", "line 3",
                "type"},
        BadFile{"wpl_nan", "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n1\t0\t3\t16\t0\t0\t0\t0\t0\t0\tnan\t1\n",
                "line 3", "type"},
        BadFile{"wpl_only_header", "QGC WPL 110\n", "line 1", "no_depth_change"},
        BadFile{"wpl_million_lines", million_lines(), "", "too_many_lines"},
        BadFile{"wpl_too_many_items", many_items(), "line 10002", "too_many_items"},
        BadFile{"moos_unclosed", "Behavior = BHV_GoToDepth\n{\n depth = 10,5\n", "line 1", "syntax"},
        BadFile{"moos_negative_depth", "Behavior = BHV_GoToDepth\n{\n depth = 10,5:-3,2\n}\n", "line 3", "range"},
        BadFile{"moos_bad_pair", "Behavior = BHV_GoToDepth\n{\n depth = 10,5,7\n}\n", "line 3", "syntax"},
        BadFile{"moos_trailing_colon", "Behavior = BHV_GoToDepth\n{\n depth = 10,5:\n}\n", "line 3", "syntax"},
        BadFile{"moos_macro", "Behavior = BHV_GoToDepth\n{\n depth = $(DEPTH),10\n}\n", "line 3", "macro"},
        BadFile{"moos_huge_repeat", "Behavior = BHV_GoToDepth\n{\n depth = 10,5:20,5\n repeat = 999\n}\n", "line 3",
                "too_many_legs"},
        BadFile{"moos_no_gotodepth", "Behavior = BHV_Waypoint\n{\n points = 0,0\n}\n", "", "no_depth_change"},
        BadFile{"moos_absurd_number", "Behavior = BHV_GoToDepth\n{\n depth = 1e308,5\n}\n", "line 3", "range"}),
    [](const ::testing::TestParamInfo<BadFile>& p) { return std::string(p.param.name); });

// A .plan is JSON: one that does not parse is refused as every JSON body is (400 malformed-json).
TEST(MissionImport, TruncatedPlanIs400) {
  const json p =
      test::expect_problem(handle_import(R"({"fileType": "Plan", "mission": {"items": [{"type": "Simple)"), 400);
  EXPECT_EQ(p["type"], "urn:heave:problem:malformed-json");
  EXPECT_NE(p["detail"].get<std::string>().find("byte"), std::string::npos);
}

TEST(MissionImport, OversizeFileIs413) {
  const json p = test::expect_problem(handle_import(std::string(kMaxMissionFileBytes + 1, ' ')), 413);
  EXPECT_NE(p["detail"].get<std::string>().find("1048576"), std::string::npos);
}

}  // namespace
}  // namespace heave::api
