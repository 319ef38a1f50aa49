#pragma once
// Prometheus metrics of the HTTP service: requests by route, method and status, a latency histogram
// and response bytes by route, requests in flight. Recording is lock-free (relaxed atomics in arrays
// sized when the routes are known), so it costs a few nanoseconds on every request.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace heave::server {

class Metrics {
 public:
  // Methods counted by name; any other is counted as "other". Indexes of method_index().
  static constexpr std::array<std::string_view, 8> kMethods{"GET", "HEAD", "POST", "PUT", "DELETE", "OPTIONS", "PATCH", "other"};
  // Upper bounds of the latency buckets [s]; +Inf is implicit.
  static constexpr std::array<double, 15> kBuckets{0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025,
                                                   0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 10.0};

  // `routes` are the route labels; a label is never the raw request path, so the number of series
  // stays bounded whatever clients send.
  explicit Metrics(std::vector<std::string> routes);
  Metrics(const Metrics&) = delete;
  Metrics& operator=(const Metrics&) = delete;

  static int method_index(std::string_view method);
  int route_count() const { return static_cast<int>(routes_.size()); }

  void request_started() { in_flight_.fetch_add(1, std::memory_order_relaxed); }
  // A status outside 100..599 is counted as 500.
  void request_finished(int route, int method, int status, std::int64_t duration_ns, std::uint64_t bytes);
  void set_ready(bool ready) { ready_.store(ready, std::memory_order_relaxed); }
  void set_open_connections(std::int64_t n) { open_connections_.store(n, std::memory_order_relaxed); }

  std::uint64_t requests(int route, int method, int status) const;  // for tests
  std::int64_t in_flight() const { return in_flight_.load(std::memory_order_relaxed); }

  // The text exposition format, version 0.0.4.
  std::string render(std::string_view version) const;

 private:
  static constexpr int kStatusMin = 100, kStatusCount = 500;
  static constexpr std::size_t kBucketCount = kBuckets.size() + 1;

  struct RouteSeries {
    std::array<std::atomic<std::uint64_t>, kMethods.size() * kStatusCount> requests{};
    std::array<std::atomic<std::uint64_t>, kBucketCount> buckets{};  // not cumulative; rendered cumulative
    std::atomic<std::uint64_t> duration_ns_sum{0};
    std::atomic<std::uint64_t> bytes{0};
  };

  std::vector<std::string> routes_;
  std::vector<std::unique_ptr<RouteSeries>> series_;
  std::atomic<std::int64_t> in_flight_{0};
  std::atomic<std::int64_t> open_connections_{0};
  std::atomic<bool> ready_{false};
};

}  // namespace heave::server
