#include "http_client.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>

namespace heave::server::test {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

HttpResult convert(const httplib::Result& r) {
  HttpResult out;
  if (!r) return out;
  out.ok = true;
  out.status = r->status;
  out.body = r->body;
  for (const auto& [name, value] : r->headers) out.headers.emplace(lower(name), value);
  return out;
}

}  // namespace

std::string HttpResult::header(std::string_view name) const {
  const auto it = headers.find(lower(name));
  return it == headers.end() ? std::string() : it->second;
}

bool HttpResult::has_header(std::string_view name) const { return headers.count(lower(name)) > 0; }

struct HttpClient::Impl {
  httplib::Client client;
  Impl(const std::string& host, int port) : client(host, port) {
    client.set_keep_alive(true);
    client.set_tcp_nodelay(true);  // else Nagle holds the body behind the headers for a delayed ACK (40 ms)
    client.set_read_timeout(10, 0);
    client.set_connection_timeout(5, 0);
  }
};

HttpClient::HttpClient(int port, std::string host) : impl_(std::make_unique<Impl>(host, port)) {}
HttpClient::~HttpClient() = default;
HttpClient::HttpClient(HttpClient&&) noexcept = default;
HttpClient& HttpClient::operator=(HttpClient&&) noexcept = default;

HttpResult HttpClient::get(const std::string& path, const HeaderList& headers) { return send("GET", path, "", "", headers); }

HttpResult HttpClient::post(const std::string& path, const std::string& body, const std::string& content_type,
                            const HeaderList& headers) {
  return send("POST", path, body, content_type, headers);
}

HttpResult HttpClient::send(const std::string& method, const std::string& path, const std::string& body,
                            const std::string& content_type, const HeaderList& headers) {
  httplib::Request req;
  req.method = method;
  req.path = path;
  for (const auto& [name, value] : headers) req.headers.emplace(name, value);
  if (!content_type.empty()) req.headers.emplace("Content-Type", content_type);
  req.body = body;
  return convert(impl_->client.send(req));
}

RawConnection::RawConnection(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) return;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

RawConnection::~RawConnection() {
  if (fd_ >= 0) ::close(fd_);
}

bool RawConnection::send(std::string_view bytes) {
  std::size_t sent = 0;
  while (fd_ >= 0 && sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;  // the server may close early (413): read what it answered
    sent += static_cast<std::size_t>(n);
  }
  return fd_ >= 0;
}

void RawConnection::shutdown_sending() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_WR);
}

std::string RawConnection::receive(int timeout_ms, bool (*done)(const std::string&)) {
  std::string received;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  char buf[65536];
  while (fd_ >= 0 && std::chrono::steady_clock::now() < deadline && !(done && done(received))) {
    pollfd p{fd_, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (::poll(&p, 1, static_cast<int>(std::max<long long>(left.count(), 1))) <= 0) break;
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) break;
    received.append(buf, static_cast<std::size_t>(n));
  }
  return received;
}

std::string raw_exchange(int port, std::string_view request, int timeout_ms) {
  RawConnection c(port);
  if (!c.connected()) return {};
  c.send(request);
  return c.receive(timeout_ms);
}

}  // namespace heave::server::test
