#include "metrics.hpp"

#include <algorithm>
#include <charconv>

namespace heave::server {
namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_number(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// Label values are route paths and method names chosen by the server, but escape anyway.
void append_label(std::string& out, std::string_view name, std::string_view value) {
  out.append(name).append("=\"");
  for (const char c : value) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  out += '"';
}

void header(std::string& out, std::string_view name, std::string_view type, std::string_view help) {
  out.append("# HELP ").append(name).append(" ").append(help).append("\n");
  out.append("# TYPE ").append(name).append(" ").append(type).append("\n");
}

}  // namespace

Metrics::Metrics(std::vector<std::string> routes) : routes_(std::move(routes)) {
  series_.reserve(routes_.size());
  for (std::size_t i = 0; i < routes_.size(); ++i) series_.push_back(std::make_unique<RouteSeries>());
}

int Metrics::method_index(std::string_view method) {
  for (std::size_t i = 0; i + 1 < kMethods.size(); ++i) {
    if (kMethods[i] == method) return static_cast<int>(i);
  }
  return static_cast<int>(kMethods.size() - 1);
}

void Metrics::request_finished(int route, int method, int status, std::int64_t duration_ns, std::uint64_t bytes) {
  in_flight_.fetch_sub(1, std::memory_order_relaxed);
  if (route < 0 || route >= route_count()) return;
  if (status < kStatusMin || status >= kStatusMin + kStatusCount) status = 500;
  RouteSeries& s = *series_[static_cast<std::size_t>(route)];
  s.requests[static_cast<std::size_t>(method * kStatusCount + (status - kStatusMin))].fetch_add(1, std::memory_order_relaxed);
  const double seconds = static_cast<double>(duration_ns) * 1e-9;
  const auto bucket = static_cast<std::size_t>(std::lower_bound(kBuckets.begin(), kBuckets.end(), seconds) - kBuckets.begin());
  s.buckets[bucket].fetch_add(1, std::memory_order_relaxed);
  s.duration_ns_sum.fetch_add(static_cast<std::uint64_t>(std::max<std::int64_t>(duration_ns, 0)), std::memory_order_relaxed);
  s.bytes.fetch_add(bytes, std::memory_order_relaxed);
}

std::uint64_t Metrics::requests(int route, int method, int status) const {
  if (route < 0 || route >= route_count() || status < kStatusMin || status >= kStatusMin + kStatusCount) return 0;
  return series_[static_cast<std::size_t>(route)]
      ->requests[static_cast<std::size_t>(method * kStatusCount + (status - kStatusMin))]
      .load(std::memory_order_relaxed);
}

std::string Metrics::render(std::string_view version) const {
  std::string out;
  out.reserve(8192);

  header(out, "heave_http_requests_total", "counter", "HTTP requests answered, by route, method and status.");
  for (std::size_t r = 0; r < routes_.size(); ++r) {
    for (std::size_t m = 0; m < kMethods.size(); ++m) {
      for (int st = 0; st < kStatusCount; ++st) {
        const std::uint64_t n = series_[r]->requests[m * kStatusCount + static_cast<std::size_t>(st)].load(std::memory_order_relaxed);
        if (n == 0) continue;
        out += "heave_http_requests_total{";
        append_label(out, "route", routes_[r]);
        out += ',';
        append_label(out, "method", kMethods[m]);
        out += ",status=\"";
        append_number(out, static_cast<std::uint64_t>(st + kStatusMin));
        out += "\"} ";
        append_number(out, n);
        out += '\n';
      }
    }
  }

  header(out, "heave_http_request_duration_seconds", "histogram",
         "Time from the request headers read to the response written, by route [s].");
  for (std::size_t r = 0; r < routes_.size(); ++r) {
    const RouteSeries& s = *series_[r];
    std::uint64_t cumulative = 0;
    for (std::size_t b = 0; b < kBucketCount; ++b) {
      cumulative += s.buckets[b].load(std::memory_order_relaxed);
      out += "heave_http_request_duration_seconds_bucket{";
      append_label(out, "route", routes_[r]);
      out += ",le=\"";
      if (b < kBuckets.size()) {
        char buf[32];
        const auto res = std::to_chars(buf, buf + sizeof buf, kBuckets[b], std::chars_format::fixed);
        out.append(buf, res.ptr);
      }
      else out += "+Inf";
      out += "\"} ";
      append_number(out, cumulative);
      out += '\n';
    }
    out += "heave_http_request_duration_seconds_sum{";
    append_label(out, "route", routes_[r]);
    out += "} ";
    append_number(out, static_cast<double>(s.duration_ns_sum.load(std::memory_order_relaxed)) * 1e-9);
    out += "\nheave_http_request_duration_seconds_count{";
    append_label(out, "route", routes_[r]);
    out += "} ";
    append_number(out, cumulative);
    out += '\n';
  }

  header(out, "heave_http_response_bytes_total", "counter", "Response body bytes sent, by route [bytes].");
  for (std::size_t r = 0; r < routes_.size(); ++r) {
    out += "heave_http_response_bytes_total{";
    append_label(out, "route", routes_[r]);
    out += "} ";
    append_number(out, series_[r]->bytes.load(std::memory_order_relaxed));
    out += '\n';
  }

  header(out, "heave_http_requests_in_flight", "gauge", "Requests being processed now, this one included.");
  out += "heave_http_requests_in_flight ";
  append_number(out, static_cast<std::uint64_t>(std::max<std::int64_t>(in_flight(), 0)));
  out += '\n';

  header(out, "heave_http_connections_open", "gauge",
         "Client connections open now (idle, being read, answered or written), this one included.");
  out += "heave_http_connections_open ";
  append_number(out, static_cast<std::uint64_t>(std::max<std::int64_t>(open_connections_.load(std::memory_order_relaxed), 0)));
  out += '\n';

  header(out, "heave_ready", "gauge", "1 while the server accepts traffic, 0 while it drains before shutting down.");
  out += ready_.load(std::memory_order_relaxed) ? "heave_ready 1\n" : "heave_ready 0\n";

  header(out, "heave_build_info", "gauge", "The running version; always 1.");
  out += "heave_build_info{";
  append_label(out, "version", version);
  out += "} 1\n";
  return out;
}

}  // namespace heave::server
