// Calls the /api/v1/plan handler through the installed heave::api and checks the answer: status 200
// with a plan, and a 422 problem document naming the field for a bad request.
#include <cstdio>
#include <string>

#include "heave/api/handlers.hpp"

int main() {
  const heave::api::Response ok = heave::api::handle_plan(
      R"({"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30}, "target_depth_m": 20})");
  const heave::api::Response bad = heave::api::handle_plan(
      R"({"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30}, "target_depth_m": "deep"})");
  std::printf("%d %s\n%d %s\n", ok.status, ok.body.substr(0, 80).c_str(), bad.status, bad.body.c_str());
  return ok.status == 200 && ok.body.find("\"duration_s\"") != std::string::npos && bad.status == 422 &&
                 bad.body.find("/target_depth_m") != std::string::npos
             ? 0
             : 1;
}
