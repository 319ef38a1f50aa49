#include "cli_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "heave/api/limits.hpp"
#include "heave/api/monte_carlo_shards.hpp"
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

bool is_json(const std::string& content_type) {
  return content_type.starts_with("application/json") || content_type.starts_with("application/problem+json");
}

std::string maybe_pretty(const api::Response& r, bool pretty) {
  if (!pretty || !is_json(r.content_type)) return r.body;
  return nlohmann::ordered_json::parse(r.body).dump(2);
}

}  // namespace

int print_response(const api::Response& r, bool pretty) {
  std::ostream& out = r.status < 400 ? std::cout : std::cerr;
  const std::string text = maybe_pretty(r, pretty);
  out << text;
  if (text.empty() || text.back() != '\n') out << '\n';  // files (exports) end in their own newline
  return r.status < 400 ? kOk : kInvalidInput;
}

namespace {

// Reads the request into `body`, or prints its problem and gives the exit code.
std::optional<int> read_request(const std::string& path, std::string& body) {
  std::string error;
  if (!read_all(path, body, error)) {
    std::cerr << api::Problem::of(400, api::ProblemType::UnreadableInput, "The request could not be read", error).to_json() << '\n';
    return kIoError;
  }
  if (body.size() > api::kMaxBodyBytes) {
    std::cerr << api::Problem::of(413, api::ProblemType::PayloadTooLarge, "The request is too large",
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
  if (const auto* p = std::get_if<api::Problem>(&read)) {
    std::cerr << p->to_json() << '\n';
    return kInvalidInput;
  }
  const api::SetpointStream& stream = std::get<api::SetpointStream>(read);
  // One line per set-point, flushed at once: a reader at the other end of a pipe gets each when due.
  // A reader that closes the pipe ends the command (SIGPIPE, or a failed write when it is ignored).
  server::emit_setpoints(stream, [](const Sample& s) {
    std::cout << api::SetpointStream::line(s) << '\n';
    std::cout.flush();
    return static_cast<bool>(std::cout);
  });
  return std::cout ? kOk : kIoError;
}

std::optional<std::pair<long long, long long>> parse_shard(const std::string& text) {
  long long i = -1, k = -1;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> k) || slash != '/' || (in >> extra)) return std::nullopt;
  if (!(i >= 0 && k >= 1 && i < k)) return std::nullopt;
  return std::pair{i, k};
}

std::string with_shard(std::string_view body, const std::string& shard) {
  const auto s = parse_shard(shard);
  if (!s) return std::string(body);
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(body, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return std::string(body);
  if (!doc.contains("monte_carlo")) doc["monte_carlo"] = nlohmann::ordered_json::object();
  if (!doc["monte_carlo"].is_object()) return std::string(body);
  doc["monte_carlo"]["shard"] = {{"index", s->first}, {"count", s->second}};
  return doc.dump();
}

int run_merge_command(const std::vector<std::string>& paths, bool pretty) {
  std::vector<std::string> parts(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::string error;
    if (!read_all(paths[i], parts[i], error)) {
      std::cerr << api::Problem::of(400, api::ProblemType::UnreadableInput, "A partial result could not be read", error).to_json() << '\n';
      return kIoError;
    }
  }
  return print_response(api::merge_montecarlo(parts), pretty);
}

}  // namespace heave::cli
