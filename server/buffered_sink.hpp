#pragma once
// A log sink that writes to a file descriptor (standard error) in batches: lines are appended to a
// buffer under a mutex and written by one write() when it passes 64 KiB, every 200 ms, on flush, and
// at destruction. One write() per access line on an unbuffered stderr, under spdlog's sink mutex,
// cost a third of the throughput of small requests; at most 200 ms of lines are lost if the process
// is killed outright (SIGTERM and SIGINT shut down cleanly and flush).
#include <spdlog/sinks/base_sink.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace heave::server {

class BufferedFdSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit BufferedFdSink(int fd, std::chrono::milliseconds interval = std::chrono::milliseconds(200));
  ~BufferedFdSink() override;
  BufferedFdSink(const BufferedFdSink&) = delete;
  BufferedFdSink& operator=(const BufferedFdSink&) = delete;

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override;
  void flush_() override;  // called with the sink mutex held

 private:
  static constexpr std::size_t kFlushBytes = 64 * 1024;
  int fd_;
  std::string buffer_;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread flusher_;
};

}  // namespace heave::server
