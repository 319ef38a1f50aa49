#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "heave/api/handlers.hpp"

namespace heave::api::test {

using nlohmann::json;

inline json remus_request(double target) {
  return json{{"vehicle", {{"inertia_kg", 65.979}, {"drag_kg_per_m", 131.0}, {"net_buoyancy_n", 7.0}}},
              {"thrust", {{"min_n", -30.0}, {"max_n", 30.0}}},
              {"target_depth_m", target}};
}

// Every number in the document is finite and no value is null.
inline void expect_all_finite(const json& j, const std::string& where = "") {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  } else if (j.is_null()) {
    ADD_FAILURE() << "null at " << where;
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) expect_all_finite(j[i], where + "/" + std::to_string(i));
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) expect_all_finite(it.value(), where + "/" + it.key());
  }
}

// The problem document of a refused request, checked for its shape.
inline json expect_problem(const Response& r, int status) {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.content_type, "application/problem+json");
  json p = json::parse(r.body);
  EXPECT_EQ(p["status"], status);
  EXPECT_TRUE(p["type"].get<std::string>().starts_with("urn:heave:problem:"));
  EXPECT_FALSE(p["title"].get<std::string>().empty());
  EXPECT_FALSE(p["detail"].get<std::string>().empty());
  EXPECT_TRUE(p["errors"].is_array());
  return p;
}

// The field pointers of a problem's errors.
inline std::vector<std::string> fields(const json& problem) {
  std::vector<std::string> f;
  for (const auto& e : problem["errors"]) f.push_back(e["field"]);
  return f;
}

}  // namespace heave::api::test
