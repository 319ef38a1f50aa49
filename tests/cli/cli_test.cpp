// The heave executable as a user runs it: requests from files and standard input, responses on
// stdout, problem documents on stderr, exit codes 0 / 1 (unreadable input) / 2 (refused request).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <vector>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One scratch directory per test process, removed when it exits.
const fs::path& scratch() {
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("heave_cli_test_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  };
  static const Dir dir;
  return dir.path;
}

// Runs `heave ARGS` with `input` on standard input.
CliRun heave(const std::string& args, const std::string& input = "") {
  static int counter = 0;
  const fs::path& dir = scratch();
  const std::string id = std::to_string(counter++);
  const fs::path in = dir / (id + ".in"), out = dir / (id + ".out"), err = dir / (id + ".err");
  std::ofstream(in) << input;
  const std::string cmd = std::string(HEAVE_BINARY) + " " + args + " < " + in.string() + " > " + out.string() +
                          " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

std::string write_temp(const std::string& name, const std::string& content) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << content;
  return p.string();
}

const char* kRemus = R"({"vehicle":{"inertia_kg":65.979,"drag_kg_per_m":131,"net_buoyancy_n":7},
  "thrust":{"min_n":-30,"max_n":30},"target_depth_m":2})";

TEST(Cli, PlanFromAFilePrintsTheResponseOnStdout) {
  const CliRun r = heave("plan " + write_temp("plan.json", kRemus));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  const json res = json::parse(r.out);
  EXPECT_NEAR(res["plan"]["duration_s"].get<double>(), 5.9483, 5e-5);  // heave-model.md section 8
}

TEST(Cli, PlanFromStandardInputWithPrettyOutput) {
  const CliRun r = heave("plan - --pretty", kRemus);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n  \"plan\""), std::string::npos);
  EXPECT_EQ(json::parse(r.out)["plan"]["kind"], "accelerate_brake");
}

TEST(Cli, RefusedRequestExitsTwoWithAProblemOnStderr) {
  const CliRun r = heave("plan -", R"({"vehicle":{"inertia_kg":-1,"drag_kg_per_m":131,"net_buoyancy_n":7},
    "thrust":{"min_n":-30,"max_n":30},"target_depth_m":2})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  const json p = json::parse(r.err);
  EXPECT_EQ(p["status"], 422);
  EXPECT_EQ(p["errors"][0]["field"], "/vehicle/inertia_kg");
}

TEST(Cli, MalformedJsonExitsTwoAndNeverCrashes) {
  for (const char* body : {"", "{", "\x01\x02\xff", "{\"vehicle\": [}", "[1e999", "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]"}) {
    const CliRun r = heave("plan -", body);
    EXPECT_EQ(r.exit_code, 2) << body;
    EXPECT_EQ(json::parse(r.err)["status"], 400) << body;
  }
}

TEST(Cli, MissingFileExitsOne) {
  const CliRun r = heave("plan /nonexistent/heave/request.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(json::parse(r.err)["detail"].get<std::string>().find("cannot open"), std::string::npos);
}

// Regression: a directory opened fine and read as an empty document ("invalid JSON at byte 1").
TEST(Cli, ADirectoryAsInputExitsOne) {
  const CliRun r = heave("plan " HEAVE_TEST_DATA_DIR);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(json::parse(r.err)["detail"].get<std::string>().find("directory"), std::string::npos) << r.err;
}

TEST(Cli, OversizedInputIsRefused) {
  const CliRun r = heave("plan -", std::string(2 << 20, ' '));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(json::parse(r.err)["status"], 413);
}

TEST(Cli, ScheduleVehiclesVersionAndHelp) {
  const CliRun s = heave("schedule -", R"({"vehicle":{"preset":"remus-like"},"thrust":{"min_n":-30,"max_n":30},
    "legs":[{"target_depth_m":5,"dwell_s":10},{"target_depth_m":1}],"samples":0})");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(json::parse(s.out)["schedule"]["legs"].size(), 2u);
  EXPECT_EQ(json::parse(heave("vehicles").out)["vehicles"][0]["id"], "remus-like");
  EXPECT_EQ(heave("version").out.rfind("heave ", 0), 0u);
  const CliRun help = heave("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("plan"), std::string::npos);
  EXPECT_NE(heave("frobnicate").exit_code, 0);
}

// Per-leg speed limits and arrive-by times through the command line: the second leg arrives by its
// deadline (the dwell ends at 10 s plus the first move); a deadline before the leg can arrive exits 2
// naming the leg's field.
TEST(Cli, ScheduleWithPerLegSpeedLimitsAndDeadlines) {
  const std::string base = R"({"vehicle":{"preset":"remus-like"},"thrust":{"min_n":-30,"max_n":30},"samples":0,
    "legs":[{"target_depth_m":5,"dwell_s":10,"max_speed_m_s":0.25},{"target_depth_m":1,"arrive_by_s":)";
  const CliRun ok = heave("schedule -", base + "60}]}");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const json legs = json::parse(ok.out)["schedule"]["legs"];
  EXPECT_EQ(legs[0]["plan"]["speed_limit_m_s"], 0.25);
  EXPECT_LE(legs[0]["plan"]["peak_speed_m_s"].get<double>(), 0.25);
  EXPECT_NEAR(legs[1]["arrival_s"].get<double>(), 60.0, 1e-9);
  const CliRun late = heave("schedule -", base + "25}]}");
  EXPECT_EQ(late.exit_code, 2);
  const json p = json::parse(late.err);
  EXPECT_EQ(p["errors"][0]["field"], "/legs/1/arrive_by_s") << late.err;
  EXPECT_EQ(p["errors"][0]["code"], "deadline_too_short");
}

// The energy question from the command line: the least-energy plan with a battery, its energy recomputed
// from the printed phases with the table interpolated here, and a table too narrow exits 2 at its field.
TEST(Cli, PlanTheLeastEnergyAndTheBatteryReport) {
  const std::string table = R"([[-40,420],[-20,160],[0,0],[20,110],[40,300]])";
  const std::string req = R"({"vehicle":{"preset":"remus-like"},"thrust":{"min_n":-40,"max_n":40},"target_depth_m":25,
    "samples":0,"objective":"energy","battery_wh":5,"battery_reserve_fraction":0.2,
    "power":{"hotel_w":40,"thrusters":{"table":)" + table + "}}}";
  const CliRun ok = heave("plan -", req);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const json res = json::parse(ok.out);
  const json t = json::parse(table);
  const auto power = [&](double u) {
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double u0 = t[i - 1][0], p0 = t[i - 1][1], u1 = t[i][0], p1 = t[i][1];
      if (u <= u1) return p0 + (u - u0) * (p1 - p0) / (u1 - u0);
    }
    return t.back()[1].get<double>();
  };
  double wh = 0;
  for (const json& ph : res["plan"]["phases"]) {
    wh += (40 + power(ph["thrust_n"])) * (ph["end_s"].get<double>() - ph["start_s"].get<double>()) / 3600;
  }
  EXPECT_NEAR(res["plan"]["energy_wh"].get<double>(), wh, 1e-12 * wh);
  EXPECT_EQ(res["objective"], "energy");
  EXPECT_LT(wh, res["time_optimal"]["energy_wh"].get<double>());
  EXPECT_GT(res["plan"]["duration_s"].get<double>(), res["time_optimal"]["duration_s"].get<double>());
  const json& b = res["feasibility"]["battery"];
  EXPECT_EQ(b["fits"].get<bool>(), wh <= 4.0);
  EXPECT_NEAR(b["remaining_wh"].get<double>(), 5 - wh, 1e-12);
  const CliRun narrow = heave("plan -", R"({"vehicle":{"preset":"remus-like"},"thrust":{"min_n":-40,"max_n":40},
    "target_depth_m":25,"power":{"thrusters":{"table":[[-40,420],[30,200]]}}})");
  EXPECT_EQ(narrow.exit_code, 2);
  const json p = json::parse(narrow.err);
  EXPECT_EQ(p["errors"][0]["field"], "/power/thrusters/table") << narrow.err;
  EXPECT_EQ(p["errors"][0]["code"], "power_table_too_narrow");
}

const char* kSimulation = R"({"vehicle":{"preset":"remus-like"},"thrust":{"min_n":-20,"max_n":20},
  "actuator":{"min_n":-40,"max_n":40},"target_depth_m":2,"series_points":5,"simulation":{"settle_time_s":1}})";

TEST(Cli, SimulateCompareAndMonteCarloFromAFileAndFromStandardInput) {
  const std::string file = write_temp("simulate.json", kSimulation);
  for (const char* command : {"simulate", "compare", "montecarlo"}) {
    SCOPED_TRACE(command);
    const CliRun from_file = heave(std::string(command) + " " + file);
    ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
    EXPECT_TRUE(from_file.err.empty());
    const CliRun from_stdin = heave(std::string(command) + " -", kSimulation);
    ASSERT_EQ(from_stdin.exit_code, 0) << from_stdin.err;
    const json a = json::parse(from_file.out), b = json::parse(from_stdin.out);
    if (std::string(command) == "montecarlo") {  // the thread count may differ, nothing else
      EXPECT_EQ(a["summary"], b["summary"]);
      EXPECT_EQ(a["worst"], b["worst"]);
    } else {
      EXPECT_EQ(a, b);
    }
  }
  const json sim = json::parse(heave("simulate " + file).out);
  EXPECT_EQ(sim["series"]["count"], 5);
  EXPECT_TRUE(sim["metrics"]["arrived"]);
  EXPECT_EQ(json::parse(heave("compare " + file).out)["runs"].size(), 3u);
  const json mc = json::parse(heave("montecarlo " + file).out);
  EXPECT_EQ(mc["runs"], 100);
  // The worst run's replay is a simulate request: through the CLI it gives the same metrics.
  const CliRun replay = heave("simulate -", mc["worst"]["replay"].dump());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(json::parse(replay.out)["metrics"], mc["worst"]["metrics"]);
}

// A campaign as three processes: montecarlo --shard i/3 each, montecarlo-merge of the three partials in
// any order is the unsharded answer except "threads"; bad shards and incomplete sets are refused.
TEST(Cli, ShardedMonteCarloMergesToTheUnshardedAnswer) {
  json req = json::parse(kSimulation);
  req["monte_carlo"] = {{"runs", 23}, {"band_points", 6}, {"seed", 5}};
  const std::string file = write_temp("campaign.json", req.dump());
  const CliRun whole = heave("montecarlo " + file);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  std::vector<std::string> parts;
  for (int i = 0; i < 3; ++i) {
    const CliRun part = heave("montecarlo " + file + " --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(part.exit_code, 0) << part.err;
    EXPECT_EQ(json::parse(part.out)["partial"]["runs"], i == 0 ? 7 : 8);  // floor(i 23 / 3) ..
    parts.push_back(write_temp("part" + std::to_string(i) + ".json", part.out));
  }
  const CliRun merged = heave("montecarlo-merge " + parts[2] + " " + parts[0] + " " + parts[1]);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  json a = json::parse(whole.out), b = json::parse(merged.out);
  a.erase("threads");
  b.erase("threads");
  EXPECT_EQ(a, b);
  for (const char* bad : {"3/3", "5/5", "-1/2", "a/b", "1", "0/0"}) {  // usage errors: exit 2, like any refusal
    const CliRun bad_shard = heave("montecarlo " + file + " --shard " + bad);
    EXPECT_EQ(bad_shard.exit_code, 2) << bad;
    EXPECT_NE(bad_shard.err.find("--shard"), std::string::npos) << bad_shard.err;
    EXPECT_NE(bad_shard.err.find("0 <= I < K"), std::string::npos) << bad_shard.err;
  }
  const CliRun no_parts = heave("montecarlo-merge");
  EXPECT_EQ(no_parts.exit_code, 2) << no_parts.err;
  EXPECT_EQ(heave("plan --no-such-option " + file).exit_code, 2);
  EXPECT_EQ(heave("montecarlo --help").exit_code, 0);
  const CliRun missing = heave("montecarlo-merge " + parts[0] + " " + parts[1]);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("shards of one campaign"), std::string::npos) << missing.err;
  const CliRun twice = heave("montecarlo-merge " + parts[0] + " " + parts[0] + " " + parts[1]);
  EXPECT_EQ(twice.exit_code, 2);
  const CliRun other = heave("montecarlo-merge " + parts[0] + " " + write_temp("not.json", whole.out));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("not a partial"), std::string::npos) << other.err;
}

TEST(Cli, RefusedSimulationRequestsExitTwoWithTheFieldOnStderr) {
  const auto patched = [](const json& patch) {
    json j = json::parse(kSimulation);
    j.merge_patch(patch);
    return j;
  };
  const struct {
    const char* command;
    json request;
    const char* field;
  } cases[] = {
      {"simulate", patched({{"disturbance", {{"sine", {{"amplitude_n", 1}, {"frequency_hz", 500}}}}}}),
       "/disturbance/sine/frequency_hz"},
      {"compare", patched({{"reference", "step"}}), "/reference"},
      {"montecarlo", patched({{"monte_carlo", {{"runs", 0}}}}), "/monte_carlo/runs"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.command);
    const CliRun r = heave(std::string(c.command) + " -", c.request.dump());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(r.out.empty());
    const json p = json::parse(r.err);
    EXPECT_EQ(p["status"], 422);
    EXPECT_EQ(p["errors"][0]["field"], c.field);
  }
  const CliRun malformed = heave("montecarlo -", "{\"monte_carlo\": ");
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_EQ(json::parse(malformed.err)["status"], 400);
  EXPECT_EQ(heave("simulate /nonexistent/heave/simulation.json").exit_code, 1);
}

// Replays tests/data/pathological_plans.json (also replayed by the core tests) through the CLI.
TEST(Cli, PathologicalRequestsGiveTheIndependentMinimumTimeOrTheNamedField) {
  const json cases = json::parse(slurp(HEAVE_TEST_DATA_DIR "/pathological_plans.json"))["cases"];
  ASSERT_GT(cases.size(), 20u);
  for (const json& c : cases) {
    SCOPED_TRACE(c["name"].get<std::string>());
    const CliRun r = heave("plan -", c["request"].dump());
    const json& expect = c["expect"];
    if (expect.contains("error")) {
      ASSERT_EQ(r.exit_code, 2) << r.out;
      const json p = json::parse(r.err);
      ASSERT_FALSE(p["errors"].empty());
      EXPECT_EQ(p["errors"][0]["field"], expect["error"]["field"]) << r.err;
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json res = json::parse(r.out);
    const double want = expect["duration_s"];
    EXPECT_NEAR(res["plan"]["duration_s"].get<double>(), want, 1e-12 * want);
    if (expect.contains("kind")) {
      EXPECT_EQ(res["plan"]["kind"], expect["kind"]);
    }
  }
}

}  // namespace

// Mission files: heave import prints the legs, heave export writes the file on stdout, and an export
// imports back to the same legs.
TEST(Cli, ImportAndExportMissionFiles) {
  const CliRun moos = heave("import " HEAVE_TEST_DATA_DIR "/missions/moos-ivp_n5_go_to_depth_beta.bhv --pretty");
  ASSERT_EQ(moos.exit_code, 0) << moos.err;
  const json legs = json::parse(moos.out)["legs"];
  EXPECT_EQ(legs, json::parse(R"([{"target_depth_m": 15, "dwell_s": 30}])"));

  json req = json::parse(kRemus);
  req.erase("target_depth_m");
  req["legs"] = json::parse(R"([{"target_depth_m": 4, "dwell_s": 2.5}, {"target_depth_m": 1}])");
  const std::string path = write_temp("schedule.json", req.dump());
  for (const char* format : {"moos", "qgc-plan", "qgc-wpl"}) {
    const CliRun out = heave(std::string("export --format ") + format + " " + path);
    ASSERT_EQ(out.exit_code, 0) << out.err;
    EXPECT_TRUE(out.err.empty());
    const CliRun back = heave(std::string("import - --format ") + format, out.out);
    ASSERT_EQ(back.exit_code, 0) << back.err << out.out;
    EXPECT_EQ(json::parse(back.out)["legs"], json::parse(R"([{"target_depth_m": 4, "dwell_s": 2.5}, {"target_depth_m": 1, "dwell_s": 0}])"))
        << format;
  }
  const CliRun csv = heave("export --format csv --rate-hz 2 -", req.dump());
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  // By default the datum, sign convention and leg times come first as '#' lines; --no-comments leaves
  // the header first for readers that want it there.
  EXPECT_TRUE(csv.out.starts_with("# heave export: ")) << csv.out.substr(0, 200);
  EXPECT_NE(csv.out.find("\n# datum: "), std::string::npos);
  EXPECT_NE(csv.out.find("\ntime_s,depth_m,velocity_m_s,acceleration_m_s2,thrust_n\n0,0,0,"), std::string::npos);
  const CliRun bare = heave("export --format csv --rate-hz 2 --no-comments -", req.dump());
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_TRUE(bare.out.starts_with("time_s,depth_m,velocity_m_s,acceleration_m_s2,thrust_n\n0,0,0,"));
  EXPECT_EQ(bare.out.find('#'), std::string::npos);
}

TEST(Cli, BadMissionFilesExitTwoNamingTheLine) {
  const CliRun r = heave("import -", "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n1\t0\t3\t16\t0\t0\t0\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(json::parse(r.err)["errors"][0]["field"], "line 3");
  const CliRun bin = heave("import -", std::string("\0\x01\x02", 3));
  EXPECT_EQ(bin.exit_code, 2);
  EXPECT_EQ(json::parse(bin.err)["errors"][0]["code"], "not_text");
  const CliRun rate = heave("export --format csv --rate-hz 5000 -", kRemus);
  EXPECT_EQ(rate.exit_code, 2);
  EXPECT_EQ(json::parse(rate.err)["errors"][0]["field"], "rate_hz");
  EXPECT_NE(heave("export -", kRemus).exit_code, 0);  // --format is required
}

namespace {

// heave stream: one JSON line per set-point, at i / rate and then at the arrival; real time unless
// --no-wait; --rate replaces the document's rate_hz.
std::vector<json> json_lines(const std::string& text) {
  std::istringstream lines(text);
  std::vector<json> out;
  for (std::string line; std::getline(lines, line);) out.push_back(json::parse(line));
  return out;
}

// A --rate outside (0, 1000] Hz is a usage error in the API's words (CLI11's validators printed the
// largest double in 309 digits).
TEST(Cli, AStreamRateOutOfRangeIsRefusedInOneLine) {
  for (const char* bad : {"-1", "0", "1001", "abc", "1e9", "nan"}) {
    const CliRun r = heave(std::string("stream - --no-wait --rate ") + bad, kRemus);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--rate: must be above 0 and at most 1000 Hz (got " + std::string(bad) + ")"), std::string::npos)
        << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
  EXPECT_EQ(heave("stream - --no-wait --rate 1000", kRemus).exit_code, 0);
}

TEST(Cli, StreamPrintsOneLinePerSetpoint) {
  const CliRun r = heave("stream - --rate 10 --no-wait", kRemus);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  const std::vector<json> points = json_lines(r.out);
  // The README's example plan lasts 5.948291187992135 s: t = 0, 0.1, ..., 5.9 and the arrival.
  ASSERT_EQ(points.size(), 61u);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) EXPECT_EQ(points[i]["time_s"], static_cast<double>(i) / 10.0) << i;
  EXPECT_EQ(points.back()["time_s"], 5.948291187992135);
  EXPECT_EQ(points.back()["depth_m"], 2);
  EXPECT_EQ(points.back()["velocity_m_s"], 0);
  std::vector<std::string> keys;
  for (const auto& item : points.front().items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"acceleration_m_s2", "depth_m", "thrust_n", "time_s", "velocity_m_s"}));
  // The set-points are the plan's samples at the same times.
  json two = json::parse(kRemus);
  two["samples"] = 2;
  const json samples = json::parse(heave("plan -", two.dump()).out)["samples"];
  EXPECT_EQ(points.front()["acceleration_m_s2"], samples["acceleration_m_s2"][0]);
  EXPECT_EQ(points.front()["thrust_n"], samples["thrust_n"][0]);
  EXPECT_EQ(points.back()["thrust_n"], samples["thrust_n"][1]);
  // The document's rate_hz when there is no --rate; a file as well as standard input.
  json doc = json::parse(kRemus);
  doc["rate_hz"] = 4;
  const CliRun from_file = heave("stream --no-wait " + write_temp("stream.json", doc.dump()));
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(json_lines(from_file.out).size(), 25u);  // 0, 0.25, ..., 5.75 and the arrival
}

TEST(Cli, StreamedSetpointsIntegrateToEachOther) {
  // At 1 kHz the trapezoidal integral of the velocity is the depth, and of the acceleration the
  // velocity (an independent check of the values, not the planner's formula again).
  const CliRun r = heave("stream - --rate 1000 --no-wait", kRemus);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<json> p = json_lines(r.out);
  ASSERT_EQ(p.size(), 5950u);  // 0 .. 5.948 s every ms, and the arrival
  double depth = 0, velocity = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dt = p[i]["time_s"].get<double>() - p[i - 1]["time_s"].get<double>();
    depth += 0.5 * dt * (p[i]["velocity_m_s"].get<double>() + p[i - 1]["velocity_m_s"].get<double>());
    velocity += 0.5 * dt * (p[i]["acceleration_m_s2"].get<double>() + p[i - 1]["acceleration_m_s2"].get<double>());
    ASSERT_NEAR(depth, p[i]["depth_m"].get<double>(), 1e-4) << i;
    ASSERT_NEAR(velocity, p[i]["velocity_m_s"].get<double>(), 2e-3) << i;  // one step's error at the switch
  }
  EXPECT_NEAR(depth, 2.0, 1e-5);
}

TEST(Cli, StreamPacesTheSetpointsInRealTime) {
  // Each line leaves when it is due and at once (flushed), so the lines arrive spread over the
  // plan's duration, not together at the end; the reader times them as they come through the pipe.
  json doc = json::parse(kRemus);
  doc["target_depth_m"] = 0.5;
  const std::string path = write_temp("paced.json", doc.dump());
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = ::popen((std::string(HEAVE_BINARY) + " stream --rate 5 " + path).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<double> arrived, due;
  std::array<char, 512> line{};
  while (std::fgets(line.data(), static_cast<int>(line.size()), pipe) != nullptr) {
    arrived.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    due.push_back(json::parse(line.data())["time_s"].get<double>());
  }
  EXPECT_EQ(WEXITSTATUS(::pclose(pipe)), 0);
  ASSERT_GE(due.size(), 5u);
  for (std::size_t i = 0; i < due.size(); ++i) EXPECT_GE(arrived[i], due[i]) << i;  // never early
  // Not batched: spread over most of the duration (half of it leaves room for a loaded machine's
  // late first line; lines held to the end would arrive within milliseconds of each other).
  EXPECT_GE(arrived.back() - arrived.front(), 0.5 * (due.back() - due.front()));
}

TEST(Cli, StreamRefusalsNameTheField) {
  json samples = json::parse(kRemus);
  samples["samples"] = 5;
  const CliRun s = heave("stream - --no-wait", samples.dump());
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_TRUE(s.out.empty());
  EXPECT_EQ(json::parse(s.err)["errors"][0]["field"], "/samples");
  json weak = json::parse(kRemus);
  weak["thrust"]["min_n"] = 8;  // above the buoyancy of 7 N: the vehicle cannot hover
  const CliRun bad = heave("stream - --no-wait", weak.dump());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(json::parse(bad.err)["errors"][0]["field"], "/thrust/min_n");
  json many = json::parse(kRemus);
  many["target_depth_m"] = 1600;  // about an hour at 0.42 m/s: over 3.6e6 set-points at 1 kHz
  const CliRun big = heave("stream - --no-wait --rate 1000", many.dump());
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_EQ(json::parse(big.err)["errors"][0]["field"], "--rate");
  EXPECT_EQ(json::parse(big.err)["errors"][0]["code"], "too_many_setpoints");
  EXPECT_NE(heave("stream - --rate 0", kRemus).exit_code, 0);  // refused by the option itself
  EXPECT_NE(heave("stream - --rate 5000", kRemus).exit_code, 0);
  EXPECT_EQ(heave("stream - --no-wait", "{").exit_code, 2);
  EXPECT_EQ(heave("stream /nonexistent/file --no-wait").exit_code, 1);
}

}  // namespace
