#pragma once
// The CLI's document commands: read a request from a file or standard input, answer it with the
// same api handler as HTTP, print the response on stdout or the problem document on stderr.
#include <functional>
#include <optional>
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

// `heave stream`: one JSON line per set-point on stdout, paced in real time unless `no_wait`
// (api/stream_codec.hpp); `rate_hz` replaces the document's rate_hz when given.
int run_stream_command(const std::string& path, std::optional<double> rate_hz, bool no_wait);

}  // namespace heave::cli
