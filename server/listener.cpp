#include "listener.hpp"

#include <fcntl.h>
#include <linux/filter.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

namespace heave::server {
namespace {

// A classic BPF program of one instruction, "keep 0 bytes": the kernel drops every packet for the
// socket, the handshakes of new connections included, before they reach its accept queue.
bool drop_new_handshakes(int socket) {
  sock_filter drop_all[] = {{BPF_RET | BPF_K, 0, 0, 0}};
  sock_fprog program{1, drop_all};
  return ::setsockopt(socket, SOL_SOCKET, SO_ATTACH_FILTER, &program, sizeof program) == 0;
}

// The errors after which the next accept may well succeed: the connection went away before it was
// taken, a signal, or descriptors or memory short for a moment (then a pause, not a busy loop).
bool transient(int error) {
  return error == EINTR || error == ECONNABORTED || error == EPROTO || error == EPERM || error == EMFILE ||
         error == ENFILE || error == ENOBUFS || error == ENOMEM;
}

}  // namespace

Listener::Listener(int listening_socket, Adopt adopt)
    : socket_(listening_socket), wake_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)), adopt_(std::move(adopt)) {
  ::fcntl(socket_, F_SETFL, ::fcntl(socket_, F_GETFL) | O_NONBLOCK);
}

Listener::~Listener() {
  close_socket();
  ::close(wake_fd_);
}

void Listener::close_socket() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

void Listener::stop() {
  stop_ = true;
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

bool Listener::accept_ready(bool stopping) {
  for (;;) {
    const int fd = ::accept4(socket_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd >= 0) {
      if (stopping) drained_.fetch_add(1);
      adopt_(fd);
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
    if (!transient(errno)) return false;
    if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
      if (stopping) return true;  // what is left in the queue cannot be taken now
      ::poll(nullptr, 0, 10);
      return true;
    }
  }
}

bool Listener::run() {
  bool ok = true;
  while (!stop_ && ok) {
    pollfd fds[2] = {{socket_, POLLIN, 0}, {wake_fd_, POLLIN, 0}};
    const int n = ::poll(fds, 2, 1000);
    if (n < 0 && errno != EINTR) ok = false;
    if (n > 0 && (fds[0].revents & POLLIN)) ok = accept_ready(false);
    if (n > 0 && (fds[0].revents & (POLLERR | POLLNVAL))) ok = false;
  }
  if (ok) {
    drop_new_handshakes(socket_);  // (if refused, the window below stays as short as it is)
    ok = accept_ready(true);
  }
  close_socket();
  return ok;
}

}  // namespace heave::server
