#include "cors.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

#include "http_headers.hpp"

namespace heave::server {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// scheme "://" host [":" port], as a browser serialises an origin (RFC 6454 section 6.2).
bool is_origin(std::string_view o) {
  std::string_view rest;
  if (o.starts_with("http://")) rest = o.substr(7);
  else if (o.starts_with("https://")) rest = o.substr(8);
  else return false;
  if (rest.empty()) return false;
  std::string_view host = rest;
  if (const auto colon = rest.rfind(':'); colon != std::string_view::npos && rest.find(']', colon) == std::string_view::npos) {
    const std::string_view port = rest.substr(colon + 1);
    if (port.empty() || port.size() > 5 || !std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return false;
    }
    host = rest.substr(0, colon);
  }
  if (host.empty()) return false;
  return std::all_of(host.begin(), host.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '[' || c == ']' || c == ':';
  });
}

}  // namespace

std::optional<CorsPolicy> CorsPolicy::parse(std::string_view list, std::string& error) {
  CorsPolicy p;
  while (!list.empty()) {
    const auto comma = list.find(',');
    const std::string_view entry = trim_ows(list.substr(0, comma));
    list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
    if (entry.empty()) continue;
    if (entry == "*") {
      p.any_ = true;
      continue;
    }
    const std::string origin = lower(entry);
    if (!is_origin(origin)) {
      // fmt, not "\"" + ...: GCC 12 warns falsely (-Wrestrict) on the concatenation here
      error = fmt::format("\"{}\" is not an origin: scheme://host[:port], http or https, no path "
                          "(e.g. https://planner.example:8443), or *", entry);
      return std::nullopt;
    }
    if (std::find(p.origins_.begin(), p.origins_.end(), origin) == p.origins_.end()) p.origins_.push_back(origin);
  }
  return p;
}

bool CorsPolicy::allows(std::string_view origin) const {
  if (origin.empty()) return false;
  if (any_) return true;
  const std::string o = lower(origin);
  return std::find(origins_.begin(), origins_.end(), o) != origins_.end();
}

std::string CorsPolicy::describe() const {
  if (any_) return "*";
  if (origins_.empty()) return "none";
  std::string out;
  for (const std::string& o : origins_) {
    if (!out.empty()) out += ',';
    out += o;
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> CorsPolicy::headers(std::string_view origin, bool preflight,
                                                                     std::string_view allow) const {
  std::vector<std::pair<std::string, std::string>> out;
  if (!enabled()) return out;
  out.emplace_back("Vary", "Origin");
  if (!allows(origin)) return out;
  out.emplace_back("Access-Control-Allow-Origin", any_ ? std::string("*") : std::string(origin));
  if (preflight) {
    if (!allow.empty()) out.emplace_back("Access-Control-Allow-Methods", std::string(allow));
    out.emplace_back("Access-Control-Allow-Headers", std::string(kCorsAllowHeaders));
    out.emplace_back("Access-Control-Max-Age", std::to_string(kCorsMaxAgeSeconds));
  } else {
    out.emplace_back("Access-Control-Expose-Headers", std::string(kCorsExposeHeaders));
  }
  return out;
}

}  // namespace heave::server
