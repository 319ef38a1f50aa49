#pragma once
// The HTTP transport: routes to the api handlers, transport limits, static files. Knows nothing of
// the mathematics.
#include <memory>
#include <string>

namespace heave::server {

struct ServerConfig {
  std::string host = "127.0.0.1";
  int port = 8080;          // 0: any free port (see HttpServer::port())
  int threads = 8;
  std::string web_root;     // directory served at /, empty for none
};

class HttpServer {
 public:
  explicit HttpServer(ServerConfig config);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds the socket; false when the address is unavailable. port() is then the bound port.
  bool bind();
  int port() const;
  // Serves until stop(); returns false if serving failed.
  bool serve();
  void stop();
  bool is_running() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heave::server
