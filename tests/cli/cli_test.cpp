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
  for (const char* body : {"", "{", "\x01\x02\xff", "{\"vehicle\": [}", "1e999", "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]"}) {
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
