// The heave executable as a user runs it: requests from files and standard input, responses on
// stdout, problem documents on stderr, exit codes 0 / 1 (unreadable input) / 2 (refused request).
#include <gtest/gtest.h>

#include <array>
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
  EXPECT_TRUE(csv.out.starts_with("time_s,depth_m,velocity_m_s,acceleration_m_s2,thrust_n\n0,0,0,"));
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
