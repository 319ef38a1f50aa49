#pragma once
// heave's own front for cpp-httplib 0.11, which would give every open connection a worker thread
// for as long as it stays open, read a request head without any overall deadline, keep any number of
// header lines and drop pipelined requests. The front owns every connection from accept on: one
// thread reads requests with epoll, each within a deadline, checks their heads and framing
// (request_head.hpp), and hands only whole requests (head and body, in a canonical form) to the
// worker pool; workers run httplib's request processing on those bytes in memory and never touch a
// socket but to send their answer; the front does the rest. So a slow, idle or hostile client holds a
// few kilobytes and no thread, and pipelined requests are answered in order, one at a time.
//
// The front is one epoll loop per core, at least 4 (FrontConfig::loops), each on a thread of its own with the
// connections it was given in turn: a loop alone reads, arms, closes and times out its connections,
// so the loops share no connection state, only the bounds over all of them (connections, bytes being
// read) and the queue of whole requests to the one worker pool.
//
// A worker may also send its response while it produces it (a stream of server-sent events): it
// writes pieces to the request's ResponseOutput, the front sends each as it comes, and the worker
// waits while the client has not taken what it was given (back-pressure).
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "request_head.hpp"

namespace heave::server {

struct FrontConfig {
  int workers = 64;
  int loops = 0;  // event loops (threads reading and writing connections); 0: one per core, at least 4
  // A whole request, head and body, from its first byte: 408 and the connection closed beyond.
  std::chrono::milliseconds request_timeout{10000};
  std::chrono::milliseconds keep_alive_timeout{5000};  // an idle connection between requests
  std::chrono::milliseconds write_timeout{10000};      // one response to a client that does not read it
  // A whole request waiting for a free worker: 503 with Retry-After beyond, so a client is answered
  // or refused in about this time when every worker is busy.
  std::chrono::milliseconds queue_timeout{1000};
  HeadLimits head;
  std::size_t max_body_bytes = 1 << 20;     // a declared or chunked body: 413 beyond, before reading it
  std::size_t max_connections = 4096;       // open connections: 503 at once beyond
  std::size_t max_queued_requests = 1024;   // whole requests waiting for a worker: 503 at once beyond
  // Bytes of all requests being read (heads and bodies not yet whole): 503 for the connection that
  // would go beyond. With the head and body limits, this bounds what slow or flooding clients cost.
  std::size_t max_buffered_bytes = 64u << 20;
  int keep_alive_max_requests = 1000;       // requests on one connection; the last one says close
  // A streamed response: a write is taken while less than this waits for the front; the front takes
  // what waits once it has sent the previous piece, and the connection's kernel send buffer is set to
  // this size too (Linux doubles it). So at most about 4 x this + 2 writes of a stream wait for a
  // client that reads nothing (512 KiB + 2 writes by default); such a client, taking nothing for
  // write_timeout, is dropped.
  std::size_t max_stream_buffered_bytes = 128u << 10;
};

// Where a worker writes a response that it sends while producing it (ConnectionFront::Process).
class ResponseOutput {
 public:
  virtual ~ResponseOutput() = default;
  // Queues `bytes` for the client after everything written before; the front sends them at once.
  // Blocks while max_stream_buffered_bytes of this response wait (the client reads slower than the
  // worker writes). False once the response is lost: the client closed the connection or read
  // nothing for write_timeout, or the server stops and its deadline has passed. Stop writing then.
  virtual bool write(std::string_view bytes) = 0;
  // Raised when the server begins to stop: a stream should end now, with its last piece (it has
  // until request_timeout after the stop began before its writes fail).
  virtual const std::atomic<bool>& stopping() const = 0;
};

// One whole request for a worker, and where it came from.
struct FrontRequest {
  std::string bytes;   // canonical head and body (canonical_head)
  bool close = false;  // the response must end the connection (draining, or the keep-alive maximum)
  std::string remote_ip, local_ip;
  int remote_port = 0, local_port = 0;
  ResponseOutput* output = nullptr;  // for a streamed response; valid while the worker answers
};
struct FrontResponse {
  std::string bytes;   // the whole HTTP response, or what follows what was written to the output
  bool close = false;  // the connection ends after it
};

// What the front answers itself, before a worker is involved (or when a worker's Process throws).
struct FrontRefusal {
  int status = 0;      // 400, 408, 413, 414, 431, 501, 503 or 505; 500 when Process threw
  std::string detail;  // why, for the problem document
  std::string method, target;  // when the request line was read
  std::string remote_ip;
  int retry_after_s = 0;  // 503: the Retry-After header
  // What arrived of the request's head, possibly partial or refused, possibly followed by body bytes,
  // empty when nothing did: the fields the answer echoes (Origin for CORS, X-Request-Id) are read
  // from it (head_field). Valid only during the Render call.
  std::string_view head;
};

class ConnectionFront {
 public:
  // On a worker thread. Its response is what it wrote to request.output (if anything), then the
  // bytes it returns.
  using Process = std::function<FrontResponse(FrontRequest&)>;
  // The whole response to a refusal; on a loop's thread, or on a worker when its Process threw.
  using Render = std::function<std::string(const FrontRefusal&)>;
  ConnectionFront(FrontConfig config, Process process, Render render);
  ~ConnectionFront();  // shutdown()
  ConnectionFront(const ConnectionFront&) = delete;
  ConnectionFront& operator=(const ConnectionFront&) = delete;

  void start();           // the loops' threads and the workers
  void adopt(int socket);  // any thread: a connection just accepted; the front closes it
  // From now on every response says Connection: close and ends its connection.
  void begin_drain();
  // Closes idle connections at once, lets requests being read run to their deadline and answers
  // every request already read (streams see ResponseOutput::stopping()), then stops the threads. Returns within about request_timeout +
  // write_timeout whatever clients do. Idempotent.
  void shutdown();

  std::size_t open_connections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heave::server
