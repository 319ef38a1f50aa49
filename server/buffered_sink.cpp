#include "buffered_sink.hpp"

#include <unistd.h>

#include <cerrno>

namespace heave::server {

BufferedFdSink::BufferedFdSink(int fd, std::chrono::milliseconds interval) : fd_(fd) {
  buffer_.reserve(2 * kFlushBytes);
  flusher_ = std::thread([this, interval] {
    std::unique_lock<std::mutex> wake_lock(wake_mutex_);
    while (!wake_.wait_for(wake_lock, interval, [this] { return stopping_; })) {
      std::lock_guard<std::mutex> lock(mutex_);
      flush_();
    }
  });
}

BufferedFdSink::~BufferedFdSink() {
  {
    std::lock_guard<std::mutex> wake_lock(wake_mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  flusher_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  flush_();
}

void BufferedFdSink::sink_it_(const spdlog::details::log_msg& msg) {
  spdlog::memory_buf_t formatted;
  formatter_->format(msg, formatted);
  buffer_.append(formatted.data(), formatted.size());
  if (buffer_.size() >= kFlushBytes) flush_();
}

void BufferedFdSink::flush_() {
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // a closed or broken log: drop the lines rather than block the service
    written += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

}  // namespace heave::server
