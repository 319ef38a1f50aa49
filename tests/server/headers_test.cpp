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

TEST(MediaType, TheTypeAndItsCharsetAreReadOnce) {
  const MediaType m = parse_media_type(" Text/Plain ;format=flowed; Charset = \"UTF-8\" ");
  EXPECT_TRUE(m.present);
  EXPECT_EQ(m.type, "Text/Plain");
  EXPECT_TRUE(m.has_charset);
  EXPECT_EQ(m.charset, "UTF-8");
  EXPECT_EQ(parse_media_type("application/json; charset=latin1; charset=utf-8").charset, "utf-8");  // the last
  EXPECT_FALSE(parse_media_type("application/json; charset").has_charset);  // no value: no parameter
  EXPECT_FALSE(parse_media_type(" \t").present);
  const MediaType no_type = parse_media_type("; charset=utf-8");
  EXPECT_TRUE(no_type.present);
  EXPECT_EQ(no_type.type, "");
  EXPECT_EQ(classify_body_type(no_type), BodyType::NotJson);  // something was sent, and it is not JSON
}

TEST(BodyType, TextFilesComePlainOrAsBytesInUtf8OrAscii) {
  EXPECT_TRUE(is_text_body(""));  // a file with no type
  EXPECT_TRUE(is_text_body("text/plain"));
  EXPECT_TRUE(is_text_body("TEXT/PLAIN; charset=US-ASCII"));
  EXPECT_TRUE(is_text_body("application/octet-stream"));
  EXPECT_TRUE(is_text_body("text/plain;charset=\"utf8\""));
  EXPECT_FALSE(is_text_body("text/plain; charset=iso-8859-1"));
  EXPECT_FALSE(is_text_body("application/json"));
  EXPECT_FALSE(is_text_body("text/html"));
  // The same parse answers both questions the transport asks of one request.
  const MediaType m = parse_media_type("application/json; charset=utf-8");
  EXPECT_EQ(classify_body_type(m), BodyType::Json);
  EXPECT_FALSE(is_text_body(m));
}

TEST(Whitespace, OnlySpacesAndTabsAreTrimmed) {
  EXPECT_EQ(trim_ows(" \t a b \t"), "a b");
  EXPECT_EQ(trim_ows("\r\nx\n"), "\r\nx\n");  // line ends are no optional whitespace
  EXPECT_EQ(trim_ows("   "), "");
  EXPECT_EQ(trim_ows(""), "");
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
