// heave: time-optimal depth changes for underwater vehicles. One executable, CLI11 subcommands.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <thread>

#include "cli_commands.hpp"
#include "heave/api/handlers.hpp"
#include "http_server.hpp"

#ifndef HEAVE_VERSION
#define HEAVE_VERSION "0.0.0"
#endif

namespace {

// Serves until SIGTERM or SIGINT, which a dedicated thread receives with sigwait: stop() is then
// called outside any signal handler, and in-flight requests finish.
int serve(const heave::server::ServerConfig& config) {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // inherited by every thread started below

  heave::server::HttpServer server(config);
  if (!server.bind()) {
    std::cerr << "heave: cannot listen on " << config.host << ":" << config.port << '\n';
    return 1;
  }
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    server.stop();
  });
  std::cerr << "heave " << HEAVE_VERSION << " listening on http://" << config.host << ":" << server.port() << '\n';
  const bool ok = server.serve();
  if (waiter.joinable()) {
    pthread_kill(waiter.native_handle(), SIGTERM);  // wakes the waiter if serving ended otherwise
    waiter.join();
  }
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heave: time-optimal depth changes for underwater vehicles, and how well a robust "
               "controller flies them"};
  app.require_subcommand(1);
  app.fallthrough();
  bool pretty = false;
  app.add_flag("--pretty", pretty, "Indent JSON output");

  std::string input;
  const auto document = [&](const char* name, const char* help, heave::cli::Handler handler) {
    CLI::App* cmd = app.add_subcommand(name, help);
    cmd->add_option("request", input, "Request document (JSON file, or - for standard input)")->required();
    cmd->callback([&, handler] { std::exit(heave::cli::run_document_command(handler, input, pretty)); });
  };
  document("plan", "Plan the time-optimal depth change of a request (POST /api/v1/plan)", heave::api::handle_plan);
  document("schedule", "Plan a multi-leg depth schedule (POST /api/v1/schedule)", heave::api::handle_schedule);
  document("simulate", "Simulate a controller flying a reference (POST /api/v1/simulate)", heave::api::handle_simulate);
  document("compare", "Fly the time-optimal plan and the two baselines (POST /api/v1/compare)", heave::api::handle_compare);
  document("montecarlo", "Monte-Carlo runs over the unknown truth (POST /api/v1/montecarlo)", heave::api::handle_montecarlo);

  heave::server::ServerConfig config;
  CLI::App* serve_cmd = app.add_subcommand("serve", "Serve the REST API and the web page");
  serve_cmd->add_option("--host", config.host, "Address to listen on")->envname("HEAVE_HOST")->capture_default_str();
  serve_cmd->add_option("--port", config.port, "Port (0: any free port)")
      ->envname("HEAVE_PORT")->check(CLI::Range(0, 65535))->capture_default_str();
  serve_cmd->add_option("--threads", config.threads, "Worker threads")
      ->envname("HEAVE_THREADS")->check(CLI::Range(1, 256))->capture_default_str();
  serve_cmd->add_option("--web-root", config.web_root, "Directory of the built web page, served at /")
      ->envname("HEAVE_WEB_ROOT")->check(CLI::ExistingDirectory);
  serve_cmd->callback([&] { std::exit(serve(config)); });

  app.add_subcommand("vehicles", "List the vehicle presets (GET /api/v1/vehicles)")->callback([&] {
    std::exit(heave::cli::print_response(heave::api::handle_vehicles(), pretty));
  });
  app.add_subcommand("openapi", "Print the OpenAPI document")->callback([&] {
    std::exit(heave::cli::print_response(heave::api::handle_openapi(), pretty));
  });
  app.add_subcommand("version", "Print the version")->callback([] {
    std::cout << "heave " << HEAVE_VERSION << '\n';
    std::exit(0);
  });

  CLI11_PARSE(app, argc, argv);
  return 0;
}
