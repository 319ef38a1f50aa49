#pragma once
// The HTTP transport: the routes (routes.hpp) to their api handlers, transport limits, problem
// documents for transport errors, metrics, the access log, request ids, static files and a graceful
// shutdown. Knows nothing of the mathematics; the only file that includes httplib.h.
#include <memory>
#include <string>
#include <vector>

#include "cors.hpp"
#include "log.hpp"
#include "route.hpp"

namespace heave::server {

class Metrics;

struct ServerConfig {
  std::string host = "127.0.0.1";
  int port = 8080;           // 0: any free port (see HttpServer::port())
  int threads = 64;          // workers: requests answered at once (connections wait in the front, not on a worker)
  std::string web_root;      // directory served at /, empty for none
  std::string version = "0.0.0";  // reported by /metrics and the startup line
  int listen_backlog = 1024;      // pending connections the kernel queues (capped by somaxconn)
  int keep_alive_max_requests = 1000;  // requests on one connection before it is closed
  int keep_alive_timeout_s = 5;        // idle time before a keep-alive connection is closed
  double request_timeout_s = 10;       // a whole request (head and body) from its first byte: 408 beyond
  int max_connections = 2048;          // open connections: 503 at once beyond
  CorsPolicy cors;                     // the other origins whose pages may call the API (none)
};

struct ServiceLog {
  std::shared_ptr<spdlog::logger> logger;  // null: no logging
  LogFormat format = LogFormat::Text;
};

class HttpServer {
 public:
  // Serves `routes` (normally api_routes()) plus /healthz, /readyz and /metrics. Two routes with the
  // same method and path throw std::invalid_argument.
  HttpServer(ServerConfig config, std::vector<Route> routes, ServiceLog log = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds the socket; false when the address is unavailable. port() is then the bound port.
  bool bind();
  int port() const;
  // Serves until stop(); returns false if serving failed. Call on a thread of its own or the main one.
  bool serve();
  // /readyz answers 503 from now on while requests are still served (a load balancer stops sending).
  void begin_drain();
  // Stops accepting connections; serve() returns once the requests in flight are answered. Safe from
  // any thread, before, during or after serve(), and more than once.
  void stop();
  bool is_running() const;
  bool is_ready() const;

  const Metrics& metrics() const;
  void log_startup() const;  // the startup line: version, address, threads, limits

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heave::server
