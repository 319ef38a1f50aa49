// heave: time-optimal depth changes for underwater vehicles. One executable, CLI11 subcommands.
#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <csignal>
#include <iostream>
#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include "cli_commands.hpp"
#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/missions.hpp"
#include "heave/api/reader.hpp"
#include "heave/limits.hpp"
#include "http_server.hpp"
#include "log.hpp"
#include "routes.hpp"

#ifndef HEAVE_VERSION
#define HEAVE_VERSION "0.0.0"
#endif

namespace {

struct ServeOptions {
  heave::server::ServerConfig server;
  std::string log_level = "info";
  std::string log_format = "text";
  double drain_delay_s = 0;  // /readyz answers 503 this long before the listener closes
  std::string cors_origins;  // parsed into server.cors (checked by the option)
  // Concurrent POST /api/v1/stream responses; each holds a worker, so always fewer than the threads.
  int max_streams = heave::api::kDefaultMaxStreams;
};

// Serves until SIGTERM or SIGINT, which a dedicated thread receives with sigwait: the shutdown then
// runs outside any signal handler, and the requests in flight are answered before serve() returns.
int serve(ServeOptions options) {
  using namespace heave::server;
  // Each open connection is a descriptor: the soft limit (often 1024) goes up to the hard one, so
  // that --max-connections, not the descriptor limit, decides.
  rlimit files{};
  if (::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
    files.rlim_cur = files.rlim_max;
    ::setrlimit(RLIMIT_NOFILE, &files);
  }
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // inherited by every thread started below

  const LogFormat format = parse_log_format(options.log_format).value_or(LogFormat::Text);
  const ServiceLog log{make_logger(format, parse_log_level(options.log_level).value_or(spdlog::level::info)), format};
  options.server.version = HEAVE_VERSION;
  std::string cors_error;
  options.server.cors = CorsPolicy::parse(options.cors_origins, cors_error).value_or(CorsPolicy{});
  HttpServer server(options.server, api_routes(options.max_streams), log);
  if (!server.bind()) {
    log.logger->error(LogLine(format, "bind_failed")
                          .field("address", options.server.host + ":" + std::to_string(options.server.port))
                          .str());
    return 1;
  }
  std::atomic<bool> serving_ended{false};
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    if (serving_ended) return;
    log.logger->info(LogLine(format, "draining")
                         .field("signal", sig == SIGTERM ? "SIGTERM" : "SIGINT")
                         .field("drain_delay_s", options.drain_delay_s)
                         .str());
    log.logger->flush();
    server.begin_drain();
    std::this_thread::sleep_for(std::chrono::duration<double>(options.drain_delay_s));
    server.stop();
  });
  server.log_startup();
  const bool ok = server.serve();
  serving_ended = true;
  pthread_kill(waiter.native_handle(), SIGTERM);  // wakes the waiter if serving ended otherwise
  waiter.join();
  log.logger->info(LogLine(format, "stopped").field("clean", ok ? "true" : "false").str());
  log.logger->flush();
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heave: time-optimal depth changes for underwater vehicles, and how well a robust "
               "controller flies them"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("heave ") + HEAVE_VERSION);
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
  // heave montecarlo FILE [--shard I/K]: the shard's partial result (docs/simulation.md 8.3).
  std::string shard;
  CLI::App* mc = app.add_subcommand("montecarlo", "Monte-Carlo runs over the unknown truth (POST /api/v1/montecarlo)");
  mc->add_option("request", input, "Request document (JSON file, or - for standard input)")->required();
  mc->add_option("--shard", shard, "Compute shard I of K (0 <= I < K) and print its partial result for montecarlo-merge")
      ->check(CLI::Validator(
          [](std::string& s) { return heave::cli::parse_shard(s) ? std::string() : "expected I/K with 0 <= I < K"; },
          "I/K"));
  mc->callback([&] {
    const heave::cli::Handler handler = [&](std::string_view body) {
      return heave::api::handle_montecarlo(heave::cli::with_shard(body, shard));
    };
    std::exit(heave::cli::run_document_command(handler, input, pretty));
  });
  // heave stream FILE|- [--rate HZ] [--no-wait]: the set-points as JSON lines (api/stream_codec.hpp).
  std::optional<double> stream_rate;
  bool stream_no_wait = false;
  CLI::App* stream_cmd = app.add_subcommand(
      "stream", "Print the set-points of a plan or schedule request, one JSON line each, in real time "
                "(POST /api/v1/stream as server-sent events)");
  stream_cmd->add_option("request", input, "Plan or schedule document (JSON file, or - for standard input)")->required();
  stream_cmd->add_option("--rate", stream_rate, "Set-points per second [Hz], above 0 to " +
                                                    heave::api::format_number(heave::api::kMaxSetpointRateHz) +
                                                    " (default: the document's rate_hz, else " +
                                                    heave::api::format_number(heave::api::kDefaultSetpointRateHz) + ")")
      ->check(
          [](const std::string& text) {
            // One message in the API's words (CLI::PositiveNumber & Range printed the largest double in
            // 309 digits).
            double hz = 0;
            std::size_t used = 0;
            try {
              hz = std::stod(text, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (used != text.size() || !(hz > 0 && hz <= heave::api::kMaxSetpointRateHz)) {
              return "must be above 0 and at most " + heave::api::format_number(heave::api::kMaxSetpointRateHz) +
                     " Hz (got " + text + ")";
            }
            return std::string();
          },
          "RATE_HZ");
  stream_cmd->add_flag("--no-wait", stream_no_wait, "Print as fast as possible instead of in real time");
  stream_cmd->callback([&] { std::exit(heave::cli::run_stream_command(input, stream_rate, stream_no_wait)); });

  std::vector<std::string> parts;
  CLI::App* merge = app.add_subcommand(
      "montecarlo-merge", "Merge the partial results of a sharded Monte-Carlo into the campaign's answer");
  merge->add_option("parts", parts, "The K partial results (files written by montecarlo --shard I/K), any order")
      ->required();
  merge->callback([&] { std::exit(heave::cli::run_merge_command(parts, pretty)); });

  // Mission files in and out (docs/missions.md): the options are the HTTP query parameters of
  // POST /api/v1/import and /api/v1/export, passed to the same handlers.
  std::string import_format;
  CLI::App* import_cmd = app.add_subcommand("import", "Read a mission file into legs (POST /api/v1/import)");
  import_cmd->add_option("file", input, "Mission file (.bhv, .plan, QGC WPL 110), or - for standard input")->required();
  import_cmd->add_option("--format", import_format, "Force the format instead of detecting it from the content")
      ->check(CLI::IsMember({"moos", "qgc-plan", "qgc-wpl"}));
  import_cmd->callback([&] {
    heave::api::QueryParams query;
    if (!import_format.empty()) query.emplace_back("format", import_format);
    std::exit(heave::cli::run_document_command(
        [query](std::string_view file) { return heave::api::handle_import(file, query); }, input, pretty));
  });
  std::string export_format, moos_part;
  std::optional<double> rate_hz, home_lat, home_lon, capture_delta;
  CLI::App* export_cmd = app.add_subcommand(
      "export", "Plan a /schedule or /plan request and write it as a mission file on stdout (POST /api/v1/export)");
  export_cmd->add_option("request", input, "Request document (JSON file, or - for standard input)")->required();
  export_cmd->add_option("--format", export_format, "Mission format to write")
      ->required()->check(CLI::IsMember({"moos", "qgc-plan", "qgc-wpl", "csv"}));
  export_cmd->add_option("--rate-hz", rate_hz, "Set-point rate of the CSV and the uTimerScript events (default 10 Hz)");
  export_cmd->add_option("--home-latitude-deg", home_lat, "QGC: latitude of the home position (default 0)");
  export_cmd->add_option("--home-longitude-deg", home_lon, "QGC: longitude of the home position (default 0)");
  export_cmd->add_option("--moos-part", moos_part, "MOOS: both (default), bhv (the BHV_GoToDepth block) or timer (the uTimerScript block)")
      ->check(CLI::IsMember({"both", "bhv", "timer"}));
  export_cmd->add_option("--capture-delta-m", capture_delta, "MOOS: capture_delta of the BHV_GoToDepth block (default 1 m)");
  bool export_comments = true;
  export_cmd->add_flag("--comments,!--no-comments", export_comments,
                       "qgc-wpl, csv: '#' lines with the datum, sign convention and planned times (the default; "
                       "--no-comments for QGroundControl's WPL loader and CSV readers that want the header first)");
  export_cmd->callback([&] {
    heave::api::QueryParams query{{"format", export_format}};
    const auto number = [&](const char* key, const std::optional<double>& v) {
      if (v) query.emplace_back(key, heave::api::format_exact(*v));
    };
    number("rate_hz", rate_hz);
    number("home_latitude_deg", home_lat);
    number("home_longitude_deg", home_lon);
    number("capture_delta_m", capture_delta);
    if (!moos_part.empty()) query.emplace_back("moos_part", moos_part);
    if (!export_comments) query.emplace_back("comments", "false");
    std::exit(heave::cli::run_document_command(
        [query](std::string_view body) { return heave::api::handle_export(body, query); }, input, pretty));
  });

  ServeOptions serve_options;
  heave::server::ServerConfig& config = serve_options.server;
  CLI::App* serve_cmd = app.add_subcommand("serve", "Serve the REST API and the web page");
  serve_cmd->add_option("--host", config.host, "Address to listen on")->envname("HEAVE_HOST")->capture_default_str();
  serve_cmd->add_option("--port", config.port, "Port (0: any free port)")
      ->envname("HEAVE_PORT")->check(CLI::Range(0, 65535))->capture_default_str();
  serve_cmd->add_option("--threads", config.threads,
                        "Worker threads: requests answered at the same time (open connections wait in the "
                        "front, not on a worker)")
      ->envname("HEAVE_THREADS")->check(CLI::Range(1, 1024))->capture_default_str();
  serve_cmd->add_option("--request-timeout", config.request_timeout_s,
                        "Seconds a whole request (head and body) may take from its first byte; 408 and "
                        "the connection closed beyond")
      ->envname("HEAVE_REQUEST_TIMEOUT")->check(CLI::Range(0.1, 10.0))->capture_default_str();
  serve_cmd->add_option("--max-connections", config.max_connections,
                        "Open connections; beyond, a new one is answered 503 with Retry-After and closed")
      ->envname("HEAVE_MAX_CONNECTIONS")->check(CLI::Range(1, 65536))->capture_default_str();
  serve_cmd->add_option("--web-root", config.web_root, "Directory of the built web page, served at /")
      ->envname("HEAVE_WEB_ROOT")->check(CLI::ExistingDirectory);
  serve_cmd->add_option("--log-level", serve_options.log_level,
                        "Least severe log level written; access lines are info")
      ->envname("HEAVE_LOG_LEVEL")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  serve_cmd->add_option("--log-format", serve_options.log_format, "Log lines as text (key=value) or JSON")
      ->envname("HEAVE_LOG_FORMAT")->check(CLI::IsMember({"text", "json"}))->capture_default_str();
  serve_cmd->add_option("--drain-delay", serve_options.drain_delay_s,
                        "Seconds between SIGTERM and closing the listener, while /readyz answers 503")
      ->envname("HEAVE_DRAIN_DELAY")->check(CLI::Range(0.0, 300.0))->capture_default_str();
  serve_cmd->add_option("--cors-origins", serve_options.cors_origins,
                        "Comma-separated origins (scheme://host[:port]) whose pages may call the API from a "
                        "browser, or *; none by default (the page heave serves itself needs none)")
      ->envname("HEAVE_CORS_ORIGINS")
      ->check([](const std::string& list) {
        std::string error;
        return heave::server::CorsPolicy::parse(list, error) ? std::string() : error;
      });
  CLI::Option* max_streams =
      serve_cmd->add_option("--max-streams", serve_options.max_streams,
                            "Concurrent POST /api/v1/stream responses, each holding a worker thread for its "
                            "duration; fewer than --threads (default: " +
                                std::to_string(heave::api::kDefaultMaxStreams) +
                                ", at most --threads - 1); one more is answered 503")
          ->envname("HEAVE_MAX_STREAMS")->check(CLI::Range(0, 1023));
  serve_cmd->footer("Every option can also be given by the environment variable shown (Env:...). "
                    "Limits: request body " + std::to_string(heave::api::kMaxBodyBytes) + " bytes, JSON nesting " +
                    std::to_string(heave::api::kMaxJsonDepth) + ", " + std::to_string(heave::api::kMaxSamples) +
                    " samples, " + std::to_string(heave::kValidRange.max_legs) + " legs.");
  serve_cmd->callback([&] {
    // Streams must leave a worker to every other request: a --max-streams given is refused when it is
    // not below --threads, the default is lowered to --threads - 1.
    if (serve_options.max_streams >= config.threads) {
      if (max_streams->count() > 0) {
        std::cerr << "--max-streams: " << serve_options.max_streams << " must be below --threads ("
                  << config.threads << "): each stream holds a worker thread\n";
        std::exit(2);
      }
      serve_options.max_streams = config.threads - 1;
    }
    std::exit(serve(serve_options));
  });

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

  // A usage error (an unknown option, a malformed --shard, a missing argument) is an invalid request
  // like any other: CLI11's message on stderr and exit status 2, not CLI11's own codes (105, 106, ...),
  // which no caller could tell from a crash. --help and --version still exit 0.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}
