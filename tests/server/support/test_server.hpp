#pragma once
// An in-process heave server on an ephemeral port of 127.0.0.1, served on a thread of its own, with
// its log captured for the tests to read.
#include <gtest/gtest.h>

#include <mutex>
#include <spdlog/sinks/base_sink.h>
#include <string>
#include <thread>
#include <vector>

#include "http_server.hpp"
#include "routes.hpp"

namespace heave::server::test {

// Keeps every formatted log line.
class CapturingSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  std::vector<std::string> lines() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lines_;
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t buf;
    formatter_->format(msg, buf);
    std::string line(buf.data(), buf.size());
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    lines_.push_back(std::move(line));
  }
  void flush_() override {}

 private:
  std::vector<std::string> lines_;
};

struct TestServerOptions {
  std::vector<Route> routes = api_routes();
  std::string web_root;
  LogFormat log_format = LogFormat::Text;
  int threads = 16;
  double request_timeout_s = 10;
  int max_connections = 2048;
  CorsPolicy cors;
};

class TestServer {
 public:
  explicit TestServer(TestServerOptions options = {}) : sink_(std::make_shared<CapturingSink>()) {
    ServerConfig config;
    config.host = "127.0.0.1";
    config.port = 0;
    config.threads = options.threads;
    config.request_timeout_s = options.request_timeout_s;
    config.max_connections = options.max_connections;
    config.web_root = options.web_root;
    config.version = "test";
    config.cors = options.cors;
    server_ = std::make_unique<HttpServer>(config, std::move(options.routes),
                                           ServiceLog{make_logger(options.log_format, spdlog::level::info, sink_),
                                                      options.log_format});
    if (!server_->bind()) throw std::runtime_error("cannot bind an ephemeral port on 127.0.0.1");
    thread_ = std::thread([this] { served_ok_ = server_->serve(); });
    // httplib ignores stop() until it is running (platform notes): wait for it.
    for (int i = 0; i < 5000 && !server_->is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (!server_->is_running()) throw std::runtime_error("the server did not start");
  }
  ~TestServer() { stop(); }
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  // Stops and waits for serve() to return; true when it returned success.
  bool stop() {
    server_->stop();
    if (thread_.joinable()) thread_.join();
    return served_ok_;
  }

  int port() const { return server_->port(); }
  HttpServer& server() { return *server_; }
  std::vector<std::string> log_lines() { return sink_->lines(); }

 private:
  std::shared_ptr<CapturingSink> sink_;
  std::unique_ptr<HttpServer> server_;
  std::thread thread_;
  bool served_ok_ = false;
};

}  // namespace heave::server::test
