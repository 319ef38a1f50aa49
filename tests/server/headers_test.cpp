// The header rules of the transport, without sockets.
#include <gtest/gtest.h>

#include "http_headers.hpp"

namespace heave::server {
namespace {

TEST(BodyType, JsonWithOrWithoutUtf8Charset) {
  EXPECT_EQ(classify_body_type("application/json"), BodyType::Json);
  EXPECT_EQ(classify_body_type("application/json; charset=utf-8"), BodyType::Json);
  EXPECT_EQ(classify_body_type("APPLICATION/JSON ; Charset=\"UTF-8\""), BodyType::Json);
  EXPECT_EQ(classify_body_type(" application/json;foo=bar"), BodyType::Json);
  EXPECT_EQ(classify_body_type(""), BodyType::Missing);
  EXPECT_EQ(classify_body_type("text/json"), BodyType::NotJson);
  EXPECT_EQ(classify_body_type("application/json-patch+json"), BodyType::NotJson);
  EXPECT_EQ(classify_body_type("application/json; charset=iso-8859-1"), BodyType::BadCharset);
}

TEST(AcceptEncoding, GzipWhenNamedOrStarredWithPositiveQuality) {
  EXPECT_TRUE(accepts_gzip("gzip"));
  EXPECT_TRUE(accepts_gzip("br, gzip, deflate"));
  EXPECT_TRUE(accepts_gzip("br;q=1.0, GZIP;q=0.5"));
  EXPECT_TRUE(accepts_gzip("*"));
  EXPECT_FALSE(accepts_gzip("br"));
  EXPECT_FALSE(accepts_gzip("gzip;q=0"));
  EXPECT_FALSE(accepts_gzip("gzip;q=0.000, br"));
  EXPECT_FALSE(accepts_gzip("identity"));
  EXPECT_FALSE(accepts_gzip(""));
}

TEST(RequestIds, SaneMeansShortAndPlain) {
  EXPECT_TRUE(is_sane_request_id("a"));
  EXPECT_TRUE(is_sane_request_id("0af7651916cd43dd8448eb211c80319c"));
  EXPECT_TRUE(is_sane_request_id("trace:ab/c+d=e@f_g.h-i"));
  EXPECT_TRUE(is_sane_request_id(std::string(kMaxRequestIdLength, 'x')));
  EXPECT_FALSE(is_sane_request_id(std::string(kMaxRequestIdLength + 1, 'x')));
  EXPECT_FALSE(is_sane_request_id(""));
  EXPECT_FALSE(is_sane_request_id("a b"));
  EXPECT_FALSE(is_sane_request_id("a\r\nSet-Cookie: x"));
  EXPECT_FALSE(is_sane_request_id("\xc3\xa9"));
}

TEST(RequestIds, GeneratedAre32HexDigitsAndDistinct) {
  RequestIdGenerator ids;
  const std::string a = ids.next(), b = ids.next();
  EXPECT_EQ(a.size(), 32u);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.substr(0, 16), b.substr(0, 16));  // the process prefix
  EXPECT_TRUE(is_sane_request_id(a));
}

}  // namespace
}  // namespace heave::server
