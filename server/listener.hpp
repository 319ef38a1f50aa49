#pragma once
// heave's accept loop on the listening socket (bound by HttpServer::bind), in place of httplib's:
// httplib's stop() shuts the listener down while the kernel still holds connections it has accepted
// for it, and each of those is reset, so a client that reconnected (after a Connection: close while
// draining) at that moment lost its request. Here stopping first makes the socket drop every new
// handshake (a socket filter: the client's SYN goes unanswered, and its retry meets a closed port),
// then accepts everything the kernel already queued, and only then closes the socket; what was
// accepted is handed on (to the connection front) like any connection.
#include <atomic>
#include <functional>

namespace heave::server {

class Listener {
 public:
  using Adopt = std::function<void(int socket)>;  // the new connection's descriptor, now the callee's
  Listener(int listening_socket, Adopt adopt);  // takes ownership of the socket
  ~Listener();  // closes the socket if run() did not
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  // Accepts until stop(), then empties the kernel's queue and closes the socket. False when accepting
  // failed for good (the socket is closed then too). Call once.
  bool run();
  // Any thread, any time (before run() too: run() then only empties the queue).
  void stop();

  // Connections accepted while stopping (from the kernel's queue): what the old shutdown reset.
  unsigned long accepted_while_stopping() const { return drained_.load(); }

 private:
  bool accept_ready(bool stopping);  // accepts until the queue is empty; false on a fatal error
  void close_socket();

  int socket_;
  int wake_fd_;
  Adopt adopt_;
  std::atomic<bool> stop_{false};
  std::atomic<unsigned long> drained_{0};
};

}  // namespace heave::server
