// The request head as the connection front reads it (request_head.hpp): limits, RFC 9112 framing,
// the canonical head and chunked decoding, from bytes alone.
#include "request_head.hpp"

#include <gtest/gtest.h>

#include <string>

namespace heave::server {
namespace {

using State = HeadParse::State;

HeadParse parse(const std::string& bytes, HeadLimits limits = {}) { return parse_request_head(bytes, limits); }

int refused_with(const std::string& head) {
  const HeadParse p = parse(head);
  return p.state == State::Refused ? p.status : 0;
}

TEST(RequestHead, AWholeHeadIsParsedAndAPartOneWaits) {
  const std::string head = "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Length: 12\r\nX-A:  padded \r\n\r\n";
  for (std::size_t n = 0; n < head.size(); ++n) EXPECT_EQ(parse(head.substr(0, n)).state, State::Incomplete) << n;
  const HeadParse p = parse(head + "{\"body\":1}  GET / HTTP/1.1\r\n");
  ASSERT_EQ(p.state, State::Complete);
  EXPECT_EQ(p.head.head_bytes, head.size());
  EXPECT_EQ(p.head.method, "POST");
  EXPECT_EQ(p.head.target, "/api/v1/plan");
  EXPECT_EQ(p.head.framing, BodyFraming::Length);
  EXPECT_EQ(p.head.content_length, 12u);
  EXPECT_EQ(p.head.fields.back().second, "padded");
  EXPECT_FALSE(p.head.close);
}

TEST(RequestHead, BareLineFeedsAndLeadingEmptyLinesAreAccepted) {
  const HeadParse p = parse("\r\nGET /healthz HTTP/1.1\nHost: x\n\n");
  ASSERT_EQ(p.state, State::Complete);
  EXPECT_EQ(p.head.target, "/healthz");
}

TEST(RequestHead, CountAndSizeAreBoundedWith431) {
  std::string many = "GET / HTTP/1.1\r\n";
  for (int i = 0; i < 101; ++i) many += "X-" + std::to_string(i) + ": 1\r\n";
  EXPECT_EQ(refused_with(many + "\r\n"), 431);
  // Over the size limit before the head ends: refused without waiting for the rest.
  const std::string big = "GET / HTTP/1.1\r\nX-Big: " + std::string(20000, 'a');
  EXPECT_EQ(refused_with(big), 431);
  EXPECT_EQ(refused_with("GET /" + std::string(9000, 'a')), 414);
  HeadLimits tight;
  tight.max_header_count = 2;
  EXPECT_EQ(parse("GET / HTTP/1.1\r\nA: 1\r\nB: 2\r\n\r\n", tight).state, State::Complete);
  EXPECT_EQ(parse("GET / HTTP/1.1\r\nA: 1\r\nB: 2\r\nC: 3\r\n\r\n", tight).status, 431);
}

TEST(RequestHead, FramingFollowsRfc9112Section6) {
  const std::string line = "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\n";
  EXPECT_EQ(refused_with(line + "Content-Length: 5\r\nContent-Length: 5\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Content-Length: 5\r\nContent-Length: 7\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Content-Length: 5, 5\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Content-Length: +5\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Content-Length: 0x5\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Content-Length: 99999999999999999999999\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Content-Length: 5\r\nTransfer-Encoding: chunked\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Transfer-Encoding : chunked\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Transfer-Encoding: gzip, chunked\r\n\r\n"), 501);
  EXPECT_EQ(refused_with(line + "Transfer-Encoding: gzip\r\nTransfer-Encoding: chunked\r\n\r\n"), 501);
  EXPECT_EQ(refused_with(line + "Transfer-Encoding: chunked, gzip\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Transfer-Encoding: xchunked\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Transfer-Encoding: chunked\r\nTransfer-Encoding: chunked\r\n\r\n"), 400);
  EXPECT_EQ(refused_with("POST / HTTP/1.0\r\nTransfer-Encoding: chunked\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "X-A: 1\r\n folded\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "X-A: a\rb\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + std::string("X-A: a\0b\r\n\r\n", 12)), 400);
  EXPECT_EQ(refused_with(line + "Bad Name: 1\r\n\r\n"), 400);
  EXPECT_EQ(refused_with(line + "Host: y\r\n\r\n"), 400);
  EXPECT_EQ(refused_with("GET / HTTP/2.0\r\n\r\n"), 505);
  EXPECT_EQ(refused_with("GET /a b HTTP/1.1\r\n\r\n"), 400);
  EXPECT_EQ(refused_with("GET / HTTP/1.1 \r\n\r\n"), 400);
  const HeadParse chunked = parse(line + "Transfer-Encoding: Chunked\r\n\r\n");
  ASSERT_EQ(chunked.state, State::Complete);
  EXPECT_EQ(chunked.head.framing, BodyFraming::Chunked);
}

TEST(RequestHead, ConnectionCloseAndHttp10) {
  EXPECT_TRUE(parse("GET / HTTP/1.1\r\nConnection: keep-alive, close\r\n\r\n").head.close);
  EXPECT_TRUE(parse("GET / HTTP/1.0\r\n\r\n").head.close);
  EXPECT_FALSE(parse("GET / HTTP/1.0\r\nConnection: Keep-Alive\r\n\r\n").head.close);
  EXPECT_TRUE(parse("POST / HTTP/1.1\r\nExpect: 100-continue\r\nContent-Length: 3\r\n\r\n").head.expect_continue);
}

TEST(RequestHead, TheCanonicalHeadStatesTheBodyAsRead) {
  const HeadParse p = parse("POST /p HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\nExpect: 100-continue\r\nX-B: 2\r\n\r\n");
  ASSERT_EQ(p.state, State::Complete);
  EXPECT_EQ(canonical_head(p.head, 7), "POST /p HTTP/1.1\r\nHost: x\r\nX-B: 2\r\nContent-Length: 7\r\n\r\n");
  const HeadParse g = parse("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(canonical_head(g.head, 0), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
}

TEST(ChunkedBody, DecodesAcrossAnySplit) {
  const std::string wire = "4;ext=1\r\nWiki\r\n6\r\npedia \r\nE\r\nin \r\n\r\nchunks.\r\n0\r\nTrailer: x\r\n\r\nNEXT";
  for (std::size_t split = 0; split <= wire.size(); ++split) {
    ChunkedDecoder d(1000, 100);
    std::string body;
    std::size_t pos = 0;
    const std::string first = wire.substr(0, split);
    ChunkedDecoder::Status s = d.feed(first, pos, body);
    if (s == ChunkedDecoder::Status::NeedMore) {
      std::string rest = first.substr(pos) + wire.substr(split);
      pos = 0;
      s = d.feed(rest, pos, body);
      ASSERT_EQ(s, ChunkedDecoder::Status::Done) << split;
      EXPECT_EQ(rest.substr(pos), "NEXT") << split;
    } else {
      ASSERT_EQ(s, ChunkedDecoder::Status::Done) << split;
    }
    EXPECT_EQ(body, "Wikipedia in \r\n\r\nchunks.") << split;
  }
}

TEST(ChunkedBody, MalformedAndTooLarge) {
  for (const std::string wire : {"zz\r\n", "4\nWiki\r\n0\r\n\r\n", "4\r\nWikiXX0\r\n\r\n", "-1\r\n", "ffffffffffffffffff\r\n",
                                 "0\r\nno colon\r\n\r\n"}) {
    ChunkedDecoder d(1000, 100);
    std::string body;
    std::size_t pos = 0;
    EXPECT_EQ(d.feed(wire, pos, body), ChunkedDecoder::Status::Malformed) << wire;
  }
  ChunkedDecoder d(5, 100);
  std::string body;
  std::size_t pos = 0;
  EXPECT_EQ(d.feed("6\r\n", pos, body), ChunkedDecoder::Status::TooLarge);
}

// The fields a refusal echoes, read from whatever arrived of a head.
TEST(RequestHead, AFieldIsFoundInAPartialOrRefusedHead) {
  const std::string head = "\r\nPOST /api/v1/plan HTTP/1.1\r\nHost: x\r\norigin:  https://planner.example \r\nX-Request-Id: r-1\r\n";
  EXPECT_EQ(head_field(head, "Origin"), "https://planner.example");  // any case, trimmed
  EXPECT_EQ(head_field(head, "X-Request-Id"), "r-1");
  EXPECT_EQ(head_field(head + "X-Flood: aaaa", "X-Flood"), "");  // a last line without its LF
  EXPECT_EQ(head_field(head + "\r\nOrigin: https://body.example\r\n", "Origin"), "https://planner.example");
  EXPECT_EQ(head_field(head + "\r\nX-In-Body: 1\r\n", "X-In-Body"), "");  // past the head's end
  EXPECT_EQ(head_field("Origin: https://a.example\r\n\r\n", "Origin"), "");  // the request line is no field
  EXPECT_EQ(head_field("GET / HTTP/1.1\r\nOrigin: a\x01b\r\n\r\n", "Origin"), "");  // a control byte
  EXPECT_EQ(head_field("GET / HTTP/1.1\r\nOrigins: x\r\n\r\n", "Origin"), "");
  EXPECT_EQ(head_field("", "Origin"), "");
  // Whitespace before the colon is refused (400), yet its answer is still readable cross-origin.
  EXPECT_EQ(head_field("GET / HTTP/1.1\nOrigin: https://a.example\nX-Bad : 1\n\n", "Origin"), "https://a.example");
}

}  // namespace
}  // namespace heave::server
