#pragma once
// The CLI's document commands: read a request from a file or standard input, answer it with the
// same api handler as HTTP, print the response on stdout or the problem document on stderr.
#include <functional>
#include <optional>
#include <utility>
#include <vector>
#include <string>
#include <string_view>

#include "heave/api/handlers.hpp"

namespace heave::cli {

enum ExitCode : int {
  kOk = 0,
  kIoError = 1,       // the input could not be read
  kInvalidInput = 2,  // the request was refused: problem document on stderr
};

using Handler = std::function<api::Response(std::string_view)>;

// `path` is a file or "-" for standard input.
int run_document_command(const Handler& handler, const std::string& path, bool pretty);

// Prints a fixed response (vehicles, openapi).
int print_response(const api::Response& r, bool pretty);

// heave stream FILE|- [--rate HZ] [--no-wait]: one JSON line per set-point on stdout, paced in real
// time unless `no_wait` (api/stream_codec.hpp); `rate_hz` replaces the document's rate_hz when given.
int run_stream_command(const std::string& path, std::optional<double> rate_hz, bool no_wait);

// "I/K" with 0 <= I < K: {I, K}.
std::optional<std::pair<long long, long long>> parse_shard(const std::string& text);
// The request with "monte_carlo": {"shard": {"index": I, "count": K}} set, or unchanged when `shard` is
// empty or the body is no JSON object (the handler then says what is wrong with it).
std::string with_shard(std::string_view body, const std::string& shard);
// heave montecarlo-merge PART...: reads the files and prints the merged answer.
int run_merge_command(const std::vector<std::string>& paths, bool pretty);

}  // namespace heave::cli
