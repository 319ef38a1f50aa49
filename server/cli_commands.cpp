#include "cli_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "heave/api/limits.hpp"
#include "heave/api/problem.hpp"
#include "heave/api/stream_codec.hpp"
#include "setpoint_emitter.hpp"

namespace heave::cli {
namespace {

bool read_all(const std::string& path, std::string& out, std::string& error) {
  std::ostringstream buf;
  if (path == "-") {
    buf << std::cin.rdbuf();
  } else {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {  // opens fine on Linux, then reads nothing
      error = "cannot read " + path + ": it is a directory";
      return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      error = "cannot open " + path;
      return false;
    }
    buf << in.rdbuf();
  }
  out = buf.str();
  return true;
}

std::string maybe_pretty(const std::string& body, bool pretty) {
  if (!pretty) return body;
  return nlohmann::ordered_json::parse(body).dump(2);
}

}  // namespace

int print_response(const api::Response& r, bool pretty) {
  std::ostream& out = r.status < 400 ? std::cout : std::cerr;
  out << maybe_pretty(r.body, pretty) << '\n';
  return r.status < 400 ? kOk : kInvalidInput;
}

namespace {

// Reads the request, or prints its problem and gives the exit code.
std::optional<int> read_request(const std::string& path, std::string& body) {
  std::string error;
  if (!read_all(path, body, error)) {
    std::cerr << api::Problem::of(400, "unreadable-input", "The request could not be read", error).to_json() << '\n';
    return kIoError;
  }
  if (body.size() > api::kMaxBodyBytes) {
    std::cerr << api::Problem::of(413, "payload-too-large", "The request is too large",
                                  "the request has " + std::to_string(body.size()) + " bytes; the limit is " +
                                      std::to_string(api::kMaxBodyBytes) + " bytes")
                     .to_json()
              << '\n';
    return kInvalidInput;
  }
  return std::nullopt;
}

}  // namespace

int run_document_command(const Handler& handler, const std::string& path, bool pretty) {
  std::string body;
  if (const auto code = read_request(path, body)) return *code;
  return print_response(handler(body), pretty);
}

int run_stream_command(const std::string& path, std::optional<double> rate_hz, bool no_wait) {
  std::string body;
  if (const auto code = read_request(path, body)) return *code;
  auto read = api::read_stream(body, api::StreamTransport::Cli, rate_hz, no_wait ? std::optional<bool>(true) : std::nullopt);
  if (auto* p = std::get_if<api::Problem>(&read)) {
    std::cerr << p->to_json() << '\n';
    return kInvalidInput;
  }
  const api::SetpointStream& stream = std::get<api::SetpointStream>(read);
  // One line per set-point, flushed at once: a reader at the other end of a pipe gets each when due.
  std::ios::sync_with_stdio(false);
  server::emit_setpoints(stream, [](const Sample& s) {
    std::cout << api::SetpointStream::line(s) << '\n';
    std::cout.flush();
    return static_cast<bool>(std::cout);
  });
  return std::cout ? kOk : kIoError;
}

}  // namespace heave::cli
