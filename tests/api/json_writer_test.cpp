#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "heave/api/json_writer.hpp"

namespace heave::api {
namespace {

TEST(JsonWriter, NestedContainersParseBackWithCommasInPlace) {
  JsonWriter w;
  w.begin_object().field("a", 1).key("b").begin_array().value(1.5).begin_object().end_object().null().end_array();
  w.key("c").begin_object().field("d", "x\"y\\z\n\x01").end_object().field("e", true).end_object();
  const auto j = nlohmann::json::parse(w.str());
  EXPECT_EQ(j["a"], 1);
  EXPECT_EQ(j["b"].size(), 3u);
  EXPECT_EQ(j["c"]["d"], "x\"y\\z\n\x01");
  EXPECT_EQ(j["e"], true);
}

TEST(JsonWriter, DoublesRoundTripExactly) {
  std::mt19937_64 rng(1);
  std::vector<double> values;
  for (int i = 0; i < 10000; ++i) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  values.insert(values.end(), {0.0, 1e-300, 5e-324, 1.7976931348623157e308, 0.1, 1.0 / 3.0});
  JsonWriter w;
  w.numbers(values);
  const auto j = nlohmann::json::parse(w.str());
  ASSERT_EQ(j.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(j[i].get<double>(), values[i]);
}

TEST(JsonWriter, NegativeZeroIsWrittenAsZeroAndNonFiniteAsNull) {
  JsonWriter w;
  w.begin_array().value(-0.0).value(std::numeric_limits<double>::quiet_NaN()).end_array();
  EXPECT_EQ(w.str(), "[0,null]");
}

TEST(JsonWriter, EmptyArraysAndObjects) {
  JsonWriter w;
  w.begin_object().key("x").numbers({}).key("y").begin_array().end_array().end_object();
  EXPECT_EQ(w.str(), R"({"x":[],"y":[]})");
}

}  // namespace
}  // namespace heave::api
