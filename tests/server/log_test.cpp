// Log lines in both formats, the option names, and the batched standard-error sink.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "buffered_sink.hpp"
#include "log.hpp"

namespace heave::server {
namespace {

TEST(LogLines, TextQuotesValuesThatNeedIt) {
  const std::string s = LogLine(LogFormat::Text, "access").field("path", "/a b").field("n", 3).field("id", "x1").str();
  EXPECT_EQ(s, R"(access path="/a b" n=3 id=x1)");
  EXPECT_EQ(LogLine(LogFormat::Text, "e").field("v", "a\nb").str(), R"(e v="a\nb")");
  EXPECT_EQ(LogLine(LogFormat::Text, "e").field("empty", "").str(), R"(e empty="")");
}

TEST(LogLines, JsonMembersAreEscaped) {
  const std::string s = LogLine(LogFormat::Json, "access").field("path", "/\"\\\x01").field_fixed("ms", 0.41199, 3).str();
  EXPECT_EQ(s, R"("event":"access","path":"/\"\\\u0001","ms":0.412)");
}

// Regression: a decoded request path like /%ff went into JSON log lines byte for byte, which a log
// collector cannot parse. Invalid UTF-8 becomes U+FFFD (the JsonWriter's escaping); valid is kept.
TEST(LogLines, JsonLinesStayValidWhateverBytesAValueHolds) {
  const std::string s = LogLine(LogFormat::Json, "access").field("path", "/\xff\xc3\xa9\xe2\x82").str();
  EXPECT_EQ(s, std::string(R"("event":"access","path":"/\ufffd)") + "\xc3\xa9" + R"(\ufffd\ufffd")");
}

TEST(LogOptions, ParseNames) {
  EXPECT_EQ(parse_log_format("json"), LogFormat::Json);
  EXPECT_FALSE(parse_log_format("xml"));
  EXPECT_EQ(parse_log_level("warn"), spdlog::level::warn);
  EXPECT_EQ(parse_log_level("warning"), spdlog::level::warn);
  EXPECT_EQ(parse_log_level("error"), spdlog::level::err);
  EXPECT_EQ(parse_log_level("off"), spdlog::level::off);
  EXPECT_FALSE(parse_log_level("loud"));
}

// Everything readable now on a non-blocking pipe.
std::string drain(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  return out;
}

TEST(BufferedSink, BatchesInfoLinesAndWritesProblemsAtOnce) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  {
    // An interval far beyond the test: only size, flush and destruction write.
    auto logger = make_logger(LogFormat::Text, spdlog::level::info,
                              std::make_shared<BufferedFdSink>(fds[1], std::chrono::hours(1)));
    logger->info("first");
    EXPECT_EQ(drain(fds[0]), "");  // still in the buffer
    logger->error("second");       // problems are not held back
    const std::string both = drain(fds[0]);
    EXPECT_NE(both.find(" info first\n"), std::string::npos) << both;
    EXPECT_NE(both.find(" error second\n"), std::string::npos) << both;
    logger->info("third");
    logger->flush();
    EXPECT_NE(drain(fds[0]).find(" info third\n"), std::string::npos);
    logger->info("last");
  }  // destruction writes what is left
  EXPECT_NE(drain(fds[0]).find(" info last\n"), std::string::npos);
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(BufferedSink, WritesEveryIntervalWithoutAFlush) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  auto logger = make_logger(LogFormat::Json, spdlog::level::info,
                            std::make_shared<BufferedFdSink>(fds[1], std::chrono::milliseconds(5)));
  logger->info(LogLine(LogFormat::Json, "tick").str());
  std::string out;
  for (int i = 0; i < 5000 && out.find("tick") == std::string::npos; ++i) {
    out += drain(fds[0]);
    ::usleep(1000);
  }
  EXPECT_NE(out.find(R"("event":"tick")"), std::string::npos);
  logger.reset();
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
}  // namespace heave::server
