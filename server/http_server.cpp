// The one translation unit of the server that includes httplib.h (Debian's cpp-httplib 0.11.4, see
// docs/platform-notes in shared/). Eigen must never be included after httplib.h (its <resolv.h>
// defines _res); this file includes neither Eigen nor core headers that might.
#include "http_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <charconv>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "heave/api/limits.hpp"
#include "heave/limits.hpp"
#include "connection_front.hpp"
#include "listener.hpp"
#include "http_headers.hpp"
#include "metrics.hpp"
#include "transport_problems.hpp"

namespace heave::server {
namespace {

using Clock = std::chrono::steady_clock;

// Smaller bodies are sent uncompressed: gzip would cost more time than it saves bytes.
constexpr std::size_t kCompressMinBytes = 1024;
// The body of a refused request is read and discarded up to this size, so that the client, still
// sending, receives the refusal rather than a reset connection, and the connection stays usable.
// Beyond it the server answers at once and closes the connection.
constexpr std::size_t kMaxDrainBytes = 8u << 20;

// What the server knows of the request a worker thread is answering. httplib runs every callback
// of one request (pre-routing, handler, error handler, post-routing, logger) on the same worker
// thread, one request at a time, and its callbacks cannot carry state from one to the next.
struct RequestContext {
  bool active = false;
  bool answered = false;  // the response is the server's own, not a bare status set by httplib
  Clock::time_point start;
  std::string request_id;
  int route = 0;  // metrics label
  const Route* post_route = nullptr;
  std::optional<api::Response> refusal;  // to send once the request body has been drained
};
thread_local RequestContext t_request;

// One whole request, read and checked by the connection front, as httplib's stream: reads come from
// the request's bytes (then end of stream), writes go to the response's. No socket is touched. Once
// live (a streamed response has begun), what was written and every write after go to the front's
// ResponseOutput as they come.
class MemoryStream final : public httplib::Stream {
 public:
  MemoryStream(const FrontRequest& request, std::string& out) : request_(request), out_(out) {}
  using httplib::Stream::write;
  bool is_readable() const override { return pos_ < request_.bytes.size(); }
  bool is_writable() const override { return !lost_; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, request_.bytes.size() - pos_);
    std::copy_n(request_.bytes.data() + pos_, n, ptr);
    pos_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!live_) {
      out_.append(ptr, size);
      return static_cast<ssize_t>(size);
    }
    if (lost_ || !request_.output->write(std::string_view(ptr, size))) {
      lost_ = true;
      return -1;  // (httplib then ends the response and the connection)
    }
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = request_.remote_ip;
    port = request_.remote_port;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = request_.local_ip;
    port = request_.local_port;
  }
  // (httplib compares it with FD_SETSIZE before its select(); there is no socket to select on)
  socket_t socket() const override { return INVALID_SOCKET; }

  // From now on writes go out as they come: the head written so far first. False when the request
  // came without an output (or the client is gone already).
  bool go_live() {
    if (live_) return !lost_;
    if (request_.output == nullptr) return false;
    live_ = true;
    std::string head;
    head.swap(out_);
    if (!request_.output->write(head)) lost_ = true;
    return !lost_;
  }
  const std::atomic<bool>& stopping() const { return request_.output->stopping(); }

 private:
  const FrontRequest& request_;
  std::string& out_;
  std::size_t pos_ = 0;
  bool live_ = false, lost_ = false;
};

// The stream of the request this worker thread answers (set by TunedServer::answer): a streamed
// response's content provider, called inside process_request on the same thread, writes through it.
thread_local MemoryStream* t_stream = nullptr;

// Whether the head of an HTTP response says Connection: close (as httplib writes it).
bool says_close(std::string_view response) {
  const std::size_t end = response.find("\r\n\r\n");
  const std::string_view head = end == std::string_view::npos ? response : response.substr(0, end + 2);
  return head.find("\r\nConnection: close\r\n") != std::string_view::npos;
}

// heave accepts connections itself (listener.hpp) and gives them to the connection front; httplib
// only answers whole requests: workers run its process_request() on a MemoryStream. Its listen loop
// and stop() are never used. Exposes the socket httplib bound for the backlog re-listen (Debian's
// library was built with a listen backlog of 5, which overflows, with 1 s SYN-retry tails, when a few
// dozen clients connect at once) and for the Listener, which owns it from then on. httplib keeps the
// descriptor's number: it reads it only in its listen loop and stop() (never called here) and in its
// content writers' shutting-down check, which must not cut a response short.
class TunedServer : public httplib::Server {
 public:
  socket_t listening_socket() const { return svr_sock_; }

  FrontResponse answer(FrontRequest& request) {
    FrontResponse response;
    MemoryStream stream(request, response.bytes);
    t_stream = &stream;
    bool connection_closed = false;
    const bool ok = process_request(stream, request.close, connection_closed, nullptr);
    t_stream = nullptr;
    response.close = !ok || connection_closed || request.close || says_close(response.bytes);
    return response;
  }
};

const char* reason_phrase(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 408: return "Request Timeout";
    case 413: return "Payload Too Large";
    case 414: return "URI Too Long";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 501: return "Not Implemented";
    case 503: return "Service Unavailable";
    case 505: return "HTTP Version Not Supported";
    default: return "Error";
  }
}

bool is_get(const httplib::Request& req) { return req.method == "GET" || req.method == "HEAD"; }

// The methods whose body httplib reads (with a content-reader handler) rather than leave unread.
bool reads_body(const httplib::Request& req) {
  return req.method == "POST" || req.method == "PUT" || req.method == "PATCH" || req.method == "DELETE";
}

// Whether the request announces a body, which is then on the connection until read.
bool has_body(const httplib::Request& req) {
  if (req.has_header("Transfer-Encoding")) return true;
  const std::string length = req.get_header_value("Content-Length");
  return !length.empty() && length != "0";
}

std::optional<std::size_t> declared_length(const httplib::Request& req, bool& valid) {
  valid = true;
  if (!req.has_header("Content-Length")) return std::nullopt;
  const std::string v = req.get_header_value("Content-Length");
  std::size_t n = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size()) {
    valid = false;
    return std::nullopt;
  }
  return n;
}

// The query parameters in their order (httplib keeps them in a multimap sorted by name).
api::QueryParams query_params(const httplib::Request& req) {
  api::QueryParams out;
  for (const auto& [key, value] : req.params) out.emplace_back(key, value);
  return out;
}

bool can_drain(const httplib::Request& req) {
  if (!reads_body(req)) return false;
  bool valid = true;
  const std::optional<std::size_t> length = declared_length(req, valid);
  return valid && (!length || *length <= kMaxDrainBytes);
}

// httplib hands callbacks a const reference to its own, non-const Request; rewriting Accept-Encoding
// there is the only way in 0.11 to choose its response compression. It prefers brotli whenever "br"
// appears, which is very slow on large bodies: offer it gzip or nothing.
httplib::Request& mutable_request(const httplib::Request& req) { return const_cast<httplib::Request&>(req); }

void negotiate_encoding(const httplib::Request& creq) {
  httplib::Request& req = mutable_request(creq);
  if (!req.has_header("Accept-Encoding")) return;
  const bool gzip = accepts_gzip(req.get_header_value("Accept-Encoding"));
  req.headers.erase("Accept-Encoding");
  if (gzip) req.headers.emplace("Accept-Encoding", "gzip");
}

void skip_compression_if_small(const httplib::Request& req, std::size_t body_bytes) {
  if (body_bytes < kCompressMinBytes) mutable_request(req).headers.erase("Accept-Encoding");
}

}  // namespace

struct HttpServer::Impl {
  struct PathEntry {
    const Route* get = nullptr;
    const Route* post = nullptr;
    int label = 0;
    std::string allow;  // the Allow header of a 405 and an OPTIONS answer
  };

  ServerConfig config;
  ServiceLog log;
  std::vector<Route> routes;
  std::unordered_map<std::string, PathEntry> paths;
  std::size_t max_body_bytes = api::kMaxBodyBytes;
  int static_label = 0, unmatched_label = 0;
  std::unique_ptr<Metrics> metrics;
  RequestIdGenerator ids;
  TunedServer http;
  std::unique_ptr<ConnectionFront> front;
  std::unique_ptr<Listener> listener;  // from bind()
  int bound_port = -1;

  std::atomic<bool> ready{true};
  std::atomic<bool> stop_requested{false}, running{false}, listener_closed{false};

  Impl(ServerConfig c, std::vector<Route> r, ServiceLog l);
  void add_operational_routes();
  void index_routes();
  void configure_http();
  void configure_front();
  std::string render_refusal(const FrontRefusal& r);

  // Request life cycle, in httplib's order.
  httplib::Server::HandlerResponse pre_route(const httplib::Request& req, httplib::Response& res);
  void read_body_and_answer(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader);
  httplib::Server::HandlerResponse on_error_status(const httplib::Request& req, httplib::Response& res);
  void before_write(const httplib::Request& req, httplib::Response& res);
  void after_write(const httplib::Request& req, const httplib::Response& res);

  void begin_request(const httplib::Request& req);
  bool inside_web_root(const std::string& path) const;
  std::string canonical_web_root;  // realpath of config.web_root, "" when none
  std::optional<api::Response> refuse_post(const httplib::Request& req, const Route& route) const;
  httplib::Server::HandlerResponse refuse(const httplib::Request& req, httplib::Response& res, api::Response r);
  void send(const httplib::Request& req, httplib::Response& res, api::Response r);
  void send_stream(const httplib::Request& req, httplib::Response& res, api::Response r);
  void send_and_close(const httplib::Request& req, httplib::Response& res, api::Response r);
  void access_log(const httplib::Request& req, int status, std::uint64_t bytes, std::int64_t duration_ns) const;
};

HttpServer::Impl::Impl(ServerConfig c, std::vector<Route> r, ServiceLog l)
    : config(std::move(c)), log(std::move(l)), routes(std::move(r)) {
  add_operational_routes();
  index_routes();
  configure_http();
  configure_front();
}

void HttpServer::Impl::configure_front() {
  FrontConfig f;
  f.workers = std::max(config.threads, 1);
  f.request_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(config.request_timeout_s * 1000));
  f.write_timeout = f.request_timeout;
  f.keep_alive_timeout = std::chrono::seconds(config.keep_alive_timeout_s);
  f.max_body_bytes = std::max(max_body_bytes, kMaxDrainBytes);
  f.max_connections = static_cast<std::size_t>(std::max(config.max_connections, 1));
  f.keep_alive_max_requests = std::max(config.keep_alive_max_requests, 1);
  front = std::make_unique<ConnectionFront>(
      f, [this](FrontRequest& r) { return http.answer(r); },
      [this](const FrontRefusal& r) { return render_refusal(r); });
}

// A refusal of the front: a problem document on a connection that closes, counted and logged like
// any answer (route "unmatched": the path of a refused request is not trusted), with the headers of
// every other answer: the client's sane X-Request-Id or a fresh one, and CORS for an allowed Origin
// (so that a page calling from that origin can read why it was refused). Both are read from what
// arrived of the head; a refusal before any byte of it (the connection limit) has neither.
std::string HttpServer::Impl::render_refusal(const FrontRefusal& r) {
  api::Response p = front_refusal(r.status, r.detail, std::max(max_body_bytes, kMaxDrainBytes));
  const std::string_view client_id = head_field(r.head, "X-Request-Id");
  const std::string id = is_sane_request_id(client_id) ? std::string(client_id) : ids.next();
  std::string out = "HTTP/1.1 " + std::to_string(r.status) + " " + reason_phrase(r.status) + "\r\n";
  out += "Content-Type: " + p.content_type + "\r\n";
  out += "Content-Length: " + std::to_string(p.body.size()) + "\r\n";
  out += "Connection: close\r\n";
  if (r.retry_after_s > 0) out += "Retry-After: " + std::to_string(r.retry_after_s) + "\r\n";
  for (const auto& [name, value] : config.cors.headers(head_field(r.head, "Origin"), false, "")) {
    out += name + ": " + value + "\r\n";
  }
  out += "X-Content-Type-Options: nosniff\r\nX-Request-Id: " + id + "\r\n\r\n";
  out += p.body;
  metrics->request_started();
  metrics->request_finished(unmatched_label, Metrics::method_index(r.method), r.status, 0, p.body.size());
  if (log.logger && log.logger->should_log(spdlog::level::info)) {
    constexpr std::size_t kMaxLoggedPath = 512;
    LogLine line(log.format, "access");
    line.field("method", r.method.empty() ? std::string_view("-") : std::string_view(r.method))
        .field("path", std::string_view(r.target).substr(0, kMaxLoggedPath))
        .field("status", r.status)
        .field_fixed("duration_ms", 0.0, 3)
        .field("bytes", static_cast<unsigned long long>(p.body.size()))
        .field("request_id", id)
        .field("remote", r.remote_ip)
        .field("refused", r.detail);
    log.logger->info(line.str());
  }
  return out;
}

void HttpServer::Impl::add_operational_routes() {
  routes.push_back(get("/healthz", [] { return api::Response{200, "application/json", R"({"status":"ok"})"}; }));
  routes.push_back(get("/readyz", [this] {
    return ready ? api::Response{200, "application/json", R"({"status":"ready"})"}
                 : api::Response{503, "application/json", R"({"status":"draining"})"};
  }));
  routes.push_back(get("/metrics", [this] {
    metrics->set_open_connections(static_cast<std::int64_t>(front->open_connections()));
    return api::Response{200, "text/plain; version=0.0.4; charset=utf-8", metrics->render(config.version)};
  }));
}

void HttpServer::Impl::index_routes() {
  std::vector<std::string> labels;
  for (const Route& route : routes) {
    auto [it, fresh] = paths.try_emplace(route.path);
    PathEntry& e = it->second;
    if (fresh) {
      e.label = static_cast<int>(labels.size());
      labels.push_back(route.path);
    }
    const Route*& slot = route.method == Method::Get ? e.get : e.post;
    if (slot != nullptr) throw std::invalid_argument("two routes for the same method and path: " + route.path);
    slot = &route;
    if (route.method == Method::Post) max_body_bytes = std::max(max_body_bytes, route.max_body_bytes);
  }
  for (auto& [path, e] : paths) {
    e.allow = e.get && e.post ? "GET, HEAD, POST, OPTIONS" : e.get ? "GET, HEAD, OPTIONS" : "POST, OPTIONS";
  }
  static_label = static_cast<int>(labels.size());
  labels.push_back("static");
  unmatched_label = static_cast<int>(labels.size());
  labels.push_back("unmatched");  // never the raw path: clients must not be able to create series
  metrics = std::make_unique<Metrics>(std::move(labels));
  metrics->set_ready(true);
}

void HttpServer::Impl::configure_http() {
  httplib::Server& s = http;
  s.set_tcp_nodelay(true);  // else Nagle + delayed ACK hold every small response ~40 ms
  // httplib's default sets SO_REUSEPORT, with which a second server binds the same port and silently
  // takes half the connections. SO_REUSEADDR alone still allows a restart while old connections
  // linger in TIME_WAIT.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.set_keep_alive_max_count(static_cast<std::size_t>(std::max(config.keep_alive_max_requests, 1)));
  s.set_keep_alive_timeout(config.keep_alive_timeout_s);
  s.set_payload_max_length(std::max(max_body_bytes, kMaxDrainBytes));  // a second guard; lengths are checked before reading
  s.set_default_headers({{"X-Content-Type-Options", "nosniff"}});

  if (!config.web_root.empty()) {
    if (char* real = ::realpath(config.web_root.c_str(), nullptr)) {
      canonical_web_root = real;
      std::free(real);
    }
    s.set_mount_point("/", config.web_root, {{"Cache-Control", "no-cache"}});
    s.set_file_request_handler([](const httplib::Request& req, httplib::Response& res) {
      skip_compression_if_small(req, res.body.size());
    });
  }

  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) { return pre_route(req, res); });
  // Every request with a body that reaches routing passed pre_route: a POST to its route, with its
  // type and length checked, or a refusal waiting for its body to be drained.
  const auto with_body = [this](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    read_body_and_answer(req, res, reader);
  };
  s.Post(".*", with_body);
  s.Put(".*", with_body);
  s.Patch(".*", with_body);
  s.Delete(".*", with_body);
  s.set_error_handler(httplib::Server::HandlerWithResponse(
      [this](const httplib::Request& req, httplib::Response& res) { return on_error_status(req, res); }));
  s.set_exception_handler([this](const httplib::Request& req, httplib::Response& res, std::exception_ptr error) {
    send(req, res, internal_error());
    if (!log.logger) return;
    std::string what = "unknown exception";
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    log.logger->error(LogLine(log.format, "handler_exception")
                          .field("path", req.path)
                          .field("request_id", t_request.request_id)
                          .field("what", what)
                          .str());
  });
  s.set_post_routing_handler([this](const httplib::Request& req, httplib::Response& res) { before_write(req, res); });
  s.set_logger([this](const httplib::Request& req, const httplib::Response& res) { after_write(req, res); });
}

void HttpServer::Impl::begin_request(const httplib::Request& req) {
  RequestContext& t = t_request;
  t.active = true;
  t.answered = false;
  t.start = Clock::now();
  t.route = unmatched_label;
  t.post_route = nullptr;
  t.refusal.reset();
  const std::string client_id = req.get_header_value("X-Request-Id");
  t.request_id = is_sane_request_id(client_id) ? client_id : ids.next();
  metrics->request_started();
}

// Whether the file httplib would serve for `path` (index.html for a directory) resolves, symbolic
// links followed, to a place inside the web root: a link inside it may not lead out. A file that does
// not exist is left to httplib (its 404).
bool HttpServer::Impl::inside_web_root(const std::string& path) const {
  if (canonical_web_root.empty()) return false;
  std::string file = config.web_root + path;
  if (!file.empty() && file.back() == '/') file += "index.html";
  char* real = ::realpath(file.c_str(), nullptr);
  if (real == nullptr) return errno == ENOENT || errno == ENOTDIR;
  const std::string resolved = real;
  std::free(real);
  return resolved == canonical_web_root ||
         (resolved.size() > canonical_web_root.size() && resolved.compare(0, canonical_web_root.size(), canonical_web_root) == 0 &&
          (canonical_web_root.back() == '/' || resolved[canonical_web_root.size()] == '/'));
}

httplib::Server::HandlerResponse HttpServer::Impl::pre_route(const httplib::Request& req, httplib::Response& res) {
  using HR = httplib::Server::HandlerResponse;
  begin_request(req);
  negotiate_encoding(req);
  RequestContext& t = t_request;

  // httplib decodes %00 and the like into the path, then opens the file by its C string (the part
  // before a NUL) while it takes the media type from the whole: no control byte is a path.
  if (std::any_of(req.path.begin(), req.path.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
    return refuse(req, res, bad_request("the request path holds a control byte (after percent-decoding)"));
  }
  const auto it = paths.find(req.path);
  if (it == paths.end()) {
    if (is_get(req) && !config.web_root.empty() && !has_body(req)) {
      t.route = static_label;
      if (!inside_web_root(req.path)) return refuse(req, res, not_found(req.path));
      return HR::Unhandled;  // httplib serves the file, or 404 through on_error_status
    }
    return refuse(req, res, not_found(req.path));
  }
  const PathEntry& e = it->second;
  t.route = e.label;

  if (req.method == "OPTIONS" && !has_body(req)) {
    t.answered = true;
    res.status = 204;
    res.set_header("Allow", e.allow);
    return HR::Handled;
  }
  if (is_get(req) && e.get) {
    send_and_close(req, res, e.get->handler({}));  // closes only if a body was sent with the GET
    return HR::Handled;
  }
  if (req.method == "POST" && e.post) {
    if (std::optional<api::Response> refusal = refuse_post(req, *e.post)) return refuse(req, res, std::move(*refusal));
    t.post_route = e.post;
    return HR::Unhandled;  // to read_body_and_answer
  }
  res.set_header("Allow", e.allow);
  return refuse(req, res, method_not_allowed(req.method, req.path, e.allow));
}

// A refusal of a request without a body is sent now; with one, after draining the body (in
// read_body_and_answer), or now and closing when the body is too large to drain.
httplib::Server::HandlerResponse HttpServer::Impl::refuse(const httplib::Request& req, httplib::Response& res,
                                                         api::Response r) {
  if (has_body(req) && can_drain(req)) {
    t_request.refusal = std::move(r);
    return httplib::Server::HandlerResponse::Unhandled;
  }
  send_and_close(req, res, std::move(r));
  return httplib::Server::HandlerResponse::Handled;
}

// Everything that can be refused from the headers alone, before a byte of the body is read.
std::optional<api::Response> HttpServer::Impl::refuse_post(const httplib::Request& req, const Route& route) const {
  // httplib would inflate a compressed body without any bound: refuse it.
  const std::string encoding = req.get_header_value("Content-Encoding");
  if (!encoding.empty() && encoding != "identity") return unsupported_content_encoding(encoding);
  const std::string type = req.get_header_value("Content-Type");
  const MediaType media_type = parse_media_type(type);  // (read once for both questions)
  if (const BodyType t = classify_body_type(media_type); t != BodyType::Json && !(route.accepts_text && is_text_body(media_type))) {
    return unsupported_media_type(t, type);
  }
  bool valid = true;
  const std::optional<std::size_t> length = declared_length(req, valid);
  if (!valid) return bad_request("the Content-Length header is not a number");
  if (length && *length > route.max_body_bytes) return payload_too_large(length, route.max_body_bytes);
  return std::nullopt;
}

void HttpServer::Impl::read_body_and_answer(const httplib::Request& req, httplib::Response& res,
                                            const httplib::ContentReader& reader) {
  RequestContext& t = t_request;
  const Route* route = t.post_route;
  if (route == nullptr && !t.refusal) {  // not through pre_route: cannot happen, but never serve unchecked
    send_and_close(req, res, not_found(req.path));
    return;
  }
  const std::size_t limit = route ? route->max_body_bytes : 0;
  std::string body;
  bool over_limit = false;
  bool complete = true;
  if (has_body(req)) {
    bool valid = true;
    if (const auto length = declared_length(req, valid); route && length) body.reserve(*length);
    // A chunked body declares no length: the limit is enforced while reading (httplib 0.11 does
    // not bound chunked bodies itself). Past the limit the body is drained, not kept.
    std::size_t seen = 0;
    complete = reader([&](const char* data, std::size_t n) {
      seen += n;
      if (seen > kMaxDrainBytes) return false;
      if (t.refusal || over_limit) return true;
      if (body.size() + n > limit) {
        over_limit = true;
        std::string().swap(body);
        return true;
      }
      body.append(data, n);
      return true;
    });
  }
  api::Response r = t.refusal      ? std::move(*t.refusal)
                    : over_limit   ? payload_too_large(std::nullopt, limit)
                    : complete     ? (route->query_handler ? route->query_handler(body, query_params(req)) : route->handler(body))
                                   : bad_request("the request body could not be read completely");
  if (complete) send(req, res, std::move(r));
  else send_and_close(req, res, std::move(r));
}

httplib::Server::HandlerResponse HttpServer::Impl::on_error_status(const httplib::Request& req, httplib::Response& res) {
  if (t_request.active && t_request.answered) return httplib::Server::HandlerResponse::Unhandled;  // ours already
  // A bare status from httplib: no route or file (404), unparsable HTTP (400), a URI over 8 KiB (414).
  const int status = res.status;
  send(req, res, status == 404 ? not_found(req.path) : http_error(status, max_body_bytes));
  return httplib::Server::HandlerResponse::Handled;
}

// A Range header is for the static files: httplib 0.11 would slice a generated answer too, under a
// 200 with a Content-Range. The ranges are httplib's own parse of the header, on its non-const
// Request (handlers see it as const); cleared, the whole answer goes out.
namespace {
void ignore_ranges(const httplib::Request& req) { const_cast<httplib::Request&>(req).ranges.clear(); }
}  // namespace

void HttpServer::Impl::send(const httplib::Request& req, httplib::Response& res, api::Response r) {
  ignore_ranges(req);
  t_request.answered = true;
  if (r.stream) {
    send_stream(req, res, std::move(r));
    return;
  }
  skip_compression_if_small(req, r.body.size());
  res.status = r.status;
  res.headers.erase("Content-Type");
  res.set_header("Content-Type", r.content_type);
  if (r.retry_after_s > 0) res.set_header("Retry-After", std::to_string(r.retry_after_s));
  res.body = std::move(r.body);  // no copy of large trajectories
}

// A streamed body: chunked, never compressed (a compressor would hold pieces back until its buffer
// fills), each write of the route's producer one chunk sent at once through the connection front
// (MemoryStream::go_live), which bounds what waits for a slow reader and drops one that stops.
void HttpServer::Impl::send_stream(const httplib::Request& req, httplib::Response& res, api::Response r) {
  mutable_request(req).headers.erase("Accept-Encoding");
  res.status = r.status;
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Accel-Buffering", "no");  // nginx: pass the pieces on as they come
  auto producer = std::make_shared<decltype(r.stream)>(std::move(r.stream));
  res.set_chunked_content_provider(r.content_type, [producer](std::size_t, httplib::DataSink& sink) {
    MemoryStream* stream = t_stream;
    if (stream != nullptr && stream->go_live()) {
      (*producer)([&sink](std::string_view chunk) { return sink.is_writable() && sink.write(chunk.data(), chunk.size()); },
                  stream->stopping());
    }
    sink.done();
    return true;
  });
}

// For a response given before the request body was read: the unread body is still on the
// connection and would be parsed as the next request, so the connection ends with this response.
// httplib 0.11 closes a connection when a content provider reports failure, after it has written
// the whole body here.
void HttpServer::Impl::send_and_close(const httplib::Request& req, httplib::Response& res, api::Response r) {
  if (!has_body(req) || listener_closed) {  // when stopping, httplib ends the connection anyway
    if (has_body(req)) res.set_header("Connection", "close");
    send(req, res, std::move(r));
    return;
  }
  ignore_ranges(req);
  t_request.answered = true;
  res.status = r.status;
  res.set_header("Connection", "close");
  auto body = std::make_shared<std::string>(std::move(r.body));
  const std::size_t size = body->size();
  res.set_content_provider(size, r.content_type, [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
    sink.write(body->data() + offset, length);
    return false;
  });
}

void HttpServer::Impl::before_write(const httplib::Request& req, httplib::Response& res) {
  if (!t_request.active) begin_request(req);  // refused by httplib before routing (400, 414)
  res.set_header("X-Request-Id", t_request.request_id);
  const bool preflight = req.method == "OPTIONS" && req.has_header("Access-Control-Request-Method");
  for (const auto& [name, value] : config.cors.headers(req.get_header_value("Origin"), preflight, res.get_header_value("Allow"))) {
    res.set_header(name, value);
  }
}

void HttpServer::Impl::after_write(const httplib::Request& req, const httplib::Response& res) {
  RequestContext& t = t_request;
  if (!t.active) begin_request(req);
  const std::int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t.start).count();
  const std::uint64_t bytes = req.method == "HEAD" ? 0 : res.body.empty() ? res.content_length_ : res.body.size();
  metrics->request_finished(t.route, Metrics::method_index(req.method), res.status, ns, bytes);
  access_log(req, res.status, bytes, ns);
  t.active = false;
  t.answered = false;
  t.post_route = nullptr;
  t.refusal.reset();
}

void HttpServer::Impl::access_log(const httplib::Request& req, int status, std::uint64_t bytes, std::int64_t ns) const {
  if (!log.logger || !log.logger->should_log(spdlog::level::info)) return;
  constexpr std::size_t kMaxLoggedPath = 512;
  LogLine line(log.format, "access");
  line.field("method", req.method)
      .field("path", std::string_view(req.path).substr(0, kMaxLoggedPath))
      .field("status", status)
      .field_fixed("duration_ms", static_cast<double>(ns) * 1e-6, 3)
      .field("bytes", static_cast<unsigned long long>(bytes))
      .field("request_id", t_request.request_id)
      .field("remote", req.remote_addr);
  log.logger->info(line.str());
}

HttpServer::HttpServer(ServerConfig config, std::vector<Route> routes, ServiceLog log)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(routes), std::move(log))) {}

HttpServer::~HttpServer() { stop(); }

bool HttpServer::bind() {
  Impl& m = *impl_;
  if (m.config.port == 0) {
    m.bound_port = m.http.bind_to_any_port(m.config.host);
  } else {
    m.bound_port = m.http.bind_to_port(m.config.host, m.config.port) ? m.config.port : -1;
  }
  if (m.bound_port <= 0) return false;
  // Linux lets listen() be called again on a listening socket to change its backlog.
  if (::listen(m.http.listening_socket(), m.config.listen_backlog) != 0 && m.log.logger) {
    m.log.logger->warn(LogLine(m.log.format, "listen_backlog_unchanged").field("backlog", m.config.listen_backlog).str());
  }
  ConnectionFront* front = m.front.get();
  m.listener = std::make_unique<Listener>(m.http.listening_socket(), [front](int socket) { front->adopt(socket); });
  return true;
}

int HttpServer::port() const { return impl_->bound_port; }

bool HttpServer::serve() {
  Impl& m = *impl_;
  if (!m.listener) return false;  // not bound
  // (stopped already: the Listener accepts and the front answers what the kernel has queued)
  m.front->start();
  m.running = true;
  const bool ok = m.listener->run();  // until stop(): then the kernel's queue is accepted too
  m.listener_closed = true;
  m.front->shutdown();  // the requests in flight are answered, every connection closed
  m.running = false;
  return ok;
}

void HttpServer::begin_drain() {
  impl_->ready = false;
  impl_->front->begin_drain();  // every response from now on says Connection: close
  impl_->metrics->set_ready(false);
}

void HttpServer::stop() {
  Impl& m = *impl_;
  begin_drain();
  if (m.stop_requested.exchange(true)) return;
  if (m.listener) m.listener->stop();  // serve() returns once the front has answered what is in flight
}

bool HttpServer::is_running() const { return impl_->running; }
bool HttpServer::is_ready() const { return impl_->ready; }
const Metrics& HttpServer::metrics() const { return *impl_->metrics; }

namespace {
// An IPv6 literal goes in brackets in a URL: http://[::1]:8080.
std::string url_host(const std::string& host) {
  return host.find(':') != std::string::npos ? "[" + host + "]" : host;
}
}  // namespace

void HttpServer::log_startup() const {
  const Impl& m = *impl_;
  if (!m.log.logger) return;
  LogLine line(m.log.format, "listening");
  line.field("version", m.config.version)
      .field("address", "http://" + url_host(m.config.host) + ":" + std::to_string(m.bound_port))
      .field("host", m.config.host)
      .field("port", m.bound_port)
      .field("threads", m.config.threads)
      .field("web_root", m.config.web_root.empty() ? std::string_view("none") : std::string_view(m.config.web_root))
      .field("max_body_bytes", static_cast<unsigned long long>(m.max_body_bytes))
      .field("max_json_depth", api::kMaxJsonDepth)
      .field("max_samples", api::kMaxSamples)
      .field("max_legs", kValidRange.max_legs)
      .field("keep_alive_max_requests", m.config.keep_alive_max_requests)
      .field("cors_origins", m.config.cors.describe());
  m.log.logger->info(line.str());
  m.log.logger->flush();  // whoever waits for the server to listen reads this line
}

}  // namespace heave::server
