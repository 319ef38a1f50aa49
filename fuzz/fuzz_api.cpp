// libFuzzer target for one request document through the api layer (the same handler HTTP and the CLI
// use). Build with -DHEAVE_FUZZ=ON and clang; HEAVE_FUZZ_HANDLER names the handler. Asserts, for any
// input: the answer is JSON; a 200 is a response with every number finite and no null; anything else
// is a problem document whose status matches, 400 or 422.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string_view>

#include "heave/api/handlers.hpp"
#include "heave/api/missions.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& body) {
  std::fprintf(stderr, "heave fuzz: %s\n%s\n", what, body.substr(0, 2000).c_str());
  std::abort();
}

void check_finite(const nlohmann::json& j, const std::string& body) {
  if (j.is_null()) fail("null in a response", body);
  if (j.is_number_float() && !std::isfinite(j.get<double>())) fail("non-finite number", body);
  if (j.is_structured()) {
    for (const auto& v : j) check_finite(v, body);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  const heave::api::Response r = HEAVE_FUZZ_HANDLER(body);
  const nlohmann::json doc = nlohmann::json::parse(r.body, nullptr, false);
  if (doc.is_discarded()) fail("response is not JSON", r.body);
  if (r.status == 200) {
    if (r.content_type != "application/json") fail("200 without application/json", r.body);
    check_finite(doc, r.body);
  } else {
    if (r.status != 400 && r.status != 422) fail("unexpected status", r.body);
    if (r.content_type != "application/problem+json") fail("problem without problem+json", r.body);
    if (!doc.is_object() || doc.value("status", 0) != r.status || !doc.contains("errors")) fail("bad problem", r.body);
  }
  return 0;
}
