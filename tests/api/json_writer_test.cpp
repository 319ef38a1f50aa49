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

TEST(JsonWriter, SixtyFourBitUnsignedValuesAreExact) {
  // Seeds of the Monte-Carlo replay use all 64 bits; a cast to long long would make them negative.
  JsonWriter w;
  const std::uint64_t top = std::numeric_limits<std::uint64_t>::max();
  w.begin_array().value(top).value(std::uint64_t{1} << 63).value(std::size_t{7}).value(-5LL).end_array();
  EXPECT_EQ(w.str(), "[18446744073709551615,9223372036854775808,7,-5]");
  EXPECT_EQ(nlohmann::json::parse(w.str())[0].get<std::uint64_t>(), top);
}

TEST(JsonWriter, NegativeZeroIsWrittenAsZeroAndNonFiniteAsNull) {
  JsonWriter w;
  w.begin_array().value(-0.0).value(std::numeric_limits<double>::quiet_NaN()).end_array();
  EXPECT_EQ(w.str(), "[0,null]");
}

// Regression, found by fuzz/heave_fuzz_plan: a parse-error message quoted the request's invalid
// UTF-8 bytes, and the problem document was not valid JSON.
TEST(JsonWriter, InvalidUtf8IsReplacedNotCopied) {
  JsonWriter w;
  const std::string bad = "a\xff\xfe b \xc0\xaf c \xed\xa0\x80 d \xf4\x90\x80\x80 e \xe2\x82";
  w.begin_array().value(bad).value("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8c\x8a").end_array();
  const auto j = nlohmann::json::parse(w.str());
  EXPECT_EQ(j[0], "a\xef\xbf\xbd\xef\xbf\xbd b \xef\xbf\xbd\xef\xbf\xbd c \xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd d "
                  "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd e \xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(j[1], "\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8c\x8a");  // valid UTF-8 is kept
}

TEST(JsonWriter, EmptyArraysAndObjects) {
  JsonWriter w;
  w.begin_object().key("x").numbers({}).key("y").begin_array().end_array().end_object();
  EXPECT_EQ(w.str(), R"({"x":[],"y":[]})");
}

}  // namespace
}  // namespace heave::api
