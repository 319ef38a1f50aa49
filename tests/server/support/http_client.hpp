#pragma once
// A small HTTP client for the server tests. Only http_client.cpp includes httplib.h, so the tests
// themselves compile without it (and without its <resolv.h> macros).
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace heave::server::test {

using HeaderList = std::vector<std::pair<std::string, std::string>>;

struct HttpResult {
  bool ok = false;  // false: no response (connection refused, reset, timed out)
  int status = 0;
  std::string body;  // decompressed when the server compressed it
  std::multimap<std::string, std::string> headers;  // names lowercased

  std::string header(std::string_view name) const;  // "" when absent; name in any case
  bool has_header(std::string_view name) const;
};

// One connection, kept alive between requests, like a browser's or a mission planner's.
class HttpClient {
 public:
  explicit HttpClient(int port, std::string host = "127.0.0.1");
  ~HttpClient();
  HttpClient(HttpClient&&) noexcept;
  HttpClient& operator=(HttpClient&&) noexcept;

  HttpResult get(const std::string& path, const HeaderList& headers = {});
  HttpResult post(const std::string& path, const std::string& body, const std::string& content_type = "application/json",
                  const HeaderList& headers = {});
  // Any method; `content_type` empty: no Content-Type header.
  HttpResult send(const std::string& method, const std::string& path, const std::string& body = "",
                  const std::string& content_type = "", const HeaderList& headers = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A bare TCP connection to 127.0.0.1, for requests sent in pieces.
class RawConnection {
 public:
  explicit RawConnection(int port);
  ~RawConnection();
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  bool connected() const { return fd_ >= 0; }
  bool send(std::string_view bytes);
  void shutdown_sending();  // half-close: the server sees the end of the request stream
  // Reads until `done(received)` holds, the server closes, or `timeout_ms` passes.
  std::string receive(int timeout_ms, bool (*done)(const std::string&) = nullptr);

 private:
  int fd_ = -1;
};

// Writes `request` as is on a fresh connection, half-closes nothing, and returns every byte the
// server sends until it closes the connection or `timeout_ms` passes: for what a well-behaved client
// library will not send (chunked bodies of any size, broken HTTP, pipelined requests).
std::string raw_exchange(int port, std::string_view request, int timeout_ms = 3000);

}  // namespace heave::server::test
