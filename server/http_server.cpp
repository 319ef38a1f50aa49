// Eigen must never be included after httplib.h (its <resolv.h> defines _res); this file includes
// neither Eigen nor core headers that might.
#include "http_server.hpp"

#include <httplib.h>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/problem.hpp"

namespace heave::server {
namespace {

void send(httplib::Response& res, const api::Response& r) {
  res.status = r.status;
  res.set_content(r.body, r.content_type.c_str());
}

void send_problem(httplib::Response& res, const api::Problem& p) { send(res, api::problem_response(p)); }

bool json_content_type(const httplib::Request& req) {
  const std::string ct = req.get_header_value("Content-Type");
  return ct.rfind("application/json", 0) == 0 || ct.empty();
}

}  // namespace

struct HttpServer::Impl {
  ServerConfig config;
  httplib::Server http;
  int bound_port = -1;
};

HttpServer::HttpServer(ServerConfig config) : impl_(std::make_unique<Impl>()) {
  impl_->config = std::move(config);
  httplib::Server& s = impl_->http;
  const int threads = impl_->config.threads;
  s.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<size_t>(threads)); };
  s.set_tcp_nodelay(true);
  s.set_keep_alive_max_count(1000);
  s.set_payload_max_length(api::kMaxBodyBytes);

  const auto post = [&s](const char* path, api::Response (*handler)(std::string_view)) {
    s.Post(path, [handler](const httplib::Request& req, httplib::Response& res) {
      if (!json_content_type(req)) {
        send_problem(res, api::Problem::of(415, "unsupported-media-type", "Unsupported content type",
                                           "send the request as application/json, not " +
                                               req.get_header_value("Content-Type")));
        return;
      }
      send(res, handler(req.body));
    });
  };
  post("/api/v1/plan", api::handle_plan);
  post("/api/v1/schedule", api::handle_schedule);
  s.Get("/api/v1/vehicles", [](const httplib::Request&, httplib::Response& res) { send(res, api::handle_vehicles()); });
  s.Get("/api/v1/openapi.json", [](const httplib::Request&, httplib::Response& res) { send(res, api::handle_openapi()); });
  s.Get("/healthz", [](const httplib::Request&, httplib::Response& res) { res.set_content("{\"status\":\"ok\"}", "application/json"); });
  s.Get("/readyz", [](const httplib::Request&, httplib::Response& res) { res.set_content("{\"status\":\"ready\"}", "application/json"); });

  if (!impl_->config.web_root.empty()) s.set_mount_point("/", impl_->config.web_root);

  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 413) {
      send_problem(res, api::Problem::of(413, "payload-too-large", "The request body is too large",
                                         "the limit is " + std::to_string(api::kMaxBodyBytes) + " bytes"));
    } else if (res.status == 404) {
      send_problem(res, api::Problem::of(404, "not-found", "Not found", "no resource at " + req.path));
    } else if (res.status == 405) {
      send_problem(res, api::Problem::of(405, "method-not-allowed", "Method not allowed",
                                         req.method + " is not allowed on " + req.path));
    } else if (res.status >= 400 && res.body.empty()) {
      send_problem(res, api::Problem::of(res.status, "http-error", "HTTP error", "status " + std::to_string(res.status)));
    }
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    send_problem(res, api::Problem::of(500, "internal-error", "Internal error", "the server failed on this request"));
  });
}

HttpServer::~HttpServer() { stop(); }

bool HttpServer::bind() {
  if (impl_->config.port == 0) {
    impl_->bound_port = impl_->http.bind_to_any_port(impl_->config.host);
  } else {
    impl_->bound_port = impl_->http.bind_to_port(impl_->config.host, impl_->config.port) ? impl_->config.port : -1;
  }
  return impl_->bound_port > 0;
}

int HttpServer::port() const { return impl_->bound_port; }
bool HttpServer::serve() { return impl_->http.listen_after_bind(); }
void HttpServer::stop() { impl_->http.stop(); }
bool HttpServer::is_running() const { return impl_->http.is_running(); }

}  // namespace heave::server
