#include "connection_front.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <vector>

namespace heave::server {
namespace {

using Clock = std::chrono::steady_clock;

// After a response that ends a connection, the front stops writing and reads (and drops) what the
// client still sends, for this long at most: closing with unread bytes would reset the connection
// and could destroy the response before the client reads it.
constexpr std::chrono::milliseconds kLingerTime{2000};
constexpr std::size_t kLingerBytes = 1 << 20;
constexpr std::size_t kReadChunk = 64 * 1024;
constexpr std::chrono::milliseconds kTick{50};  // how often deadlines are checked
constexpr std::chrono::milliseconds kFreshGrace{1000};  // when stopping, for a connection's first request
constexpr std::chrono::milliseconds kWakeAfter{1};  // a request waiting this long gets a worker woken for it
// Whole requests go to the workers after every kFlushEvery events of a turn, not only at its end: with
// hundreds of connections ready, a turn of 256 reads left the workers idle until it ended (on 2
// shared cores, 1024 keep-alive clients: 7 000 requests/s against 19 000 to 24 000 with this).
constexpr int kFlushEvery = 16;
// Loops when FrontConfig::loops is 0: one per core, but at least this many. Measured on 2 shared
// cores with wrk's keep-alive clients on /healthz: a loop with more than about 300 busy connections
// served far less than one with 250 (250: 23 000 requests/s, 400: 12 000, one loop), so 1024
// connections on 2 loops gave 7 000 to 27 000 requests/s, on 4 loops 21 000 to 40 000
// (docs/performance.md). An idle loop costs a sleeping thread.
constexpr int kMinLoops = 4;

void address_of(const sockaddr_storage& a, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = "";
  if (a.ss_family == AF_INET) {
    const auto& in = reinterpret_cast<const sockaddr_in&>(a);
    ::inet_ntop(AF_INET, &in.sin_addr, text, sizeof text);
    port = ntohs(in.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& in6 = reinterpret_cast<const sockaddr_in6&>(a);
    ::inet_ntop(AF_INET6, &in6.sin6_addr, text, sizeof text);
    port = ntohs(in6.sin6_port);
  }
  ip = text;
}

struct Connection;

// A streamed response between its worker and the front: the worker appends to `pending` (and waits
// while it is full), the front takes it whole once it has sent the previous piece.
class StreamOutput final : public ResponseOutput {
 public:
  using Notify = std::function<void(Connection&)>;
  StreamOutput(Connection& c, std::size_t bound, const std::atomic<bool>& stopping, std::atomic<int>& busy, Notify notify)
      : connection_(c), bound_(bound), stopping_(stopping), busy_(busy), notify_(std::move(notify)) {}

  bool write(std::string_view bytes) override {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return lost_ || pending_.size() < bound_; });
    if (lost_) return false;
    const bool was_empty = pending_.empty();  // (otherwise the front has been told and takes it all)
    pending_.append(bytes);
    // A streaming worker mostly waits (for its pace or its reader): it no longer counts as busy for
    // the wake-ups (flush_jobs), or a few long streams would delay every other request.
    if (!written_) busy_.fetch_sub(1);
    written_ = true;
    lock.unlock();
    if (was_empty) notify_(connection_);
    return true;
  }
  const std::atomic<bool>& stopping() const override { return stopping_; }

  // The loop's thread.
  std::string take() {
    std::string out;
    {
      std::lock_guard lock(mutex_);
      out.swap(pending_);
    }
    room_.notify_one();
    return out;
  }
  void lose() {
    {
      std::lock_guard lock(mutex_);
      lost_ = true;
      std::string().swap(pending_);
    }
    room_.notify_all();
  }
  // The worker's own thread: whether it wrote to the output (its last bytes then go through the front).
  bool written() {
    std::lock_guard lock(mutex_);
    return written_;
  }
  void reset() {  // for the connection's next request (no worker holds it now)
    std::lock_guard lock(mutex_);
    lost_ = false;
    written_ = false;
    std::string().swap(pending_);
  }

 private:
  Connection& connection_;
  const std::size_t bound_;
  const std::atomic<bool>& stopping_;
  std::atomic<int>& busy_;
  Notify notify_;
  std::mutex mutex_;
  std::condition_variable room_;
  std::string pending_;
  bool lost_ = false, written_ = false;
};

enum class Phase {
  Reading,    // a request is awaited or being read
  Queued,     // a whole request waits for a worker or a worker answers it: the front keeps off
              // (but sends what a streaming worker writes)
  Writing,    // the response is being sent
  Lingering,  // the response is sent, the connection ends: reading what the client still sends
};

struct Connection {
  int fd = -1;
  Phase phase = Phase::Reading;
  std::string in;  // received, not yet consumed
  bool in_request = false;  // a byte of the next request has arrived
  Clock::time_point deadline;  // of the phase: the request's, the idle one, the write's or the linger's
  std::optional<RequestHead> head;
  std::optional<ChunkedDecoder> chunked;
  std::size_t body_pos = 0;  // chunked: how far `in` is decoded
  std::string body;          // chunked: the decoded body
  std::string out;
  std::size_t out_pos = 0;
  bool close_after = false;
  bool refused = false;
  bool registered = false;
  bool peer_closed = false;  // the client has shut down its side: answer what is whole, then close
  std::size_t lingered = 0;
  std::size_t accounted = 0;  // in.size() + body.size(), as counted in Shared::buffered
  int served = 0;
  std::string remote_ip, local_ip;
  int remote_port = 0, local_port = 0;
  // A streamed response (Queued, the worker still writing): `out` holds the piece being sent.
  std::unique_ptr<StreamOutput> output;  // made at the first request, reused by the next ones
  bool streaming = false;     // the worker has written to the output
  bool stream_lost = false;   // dropped: the socket is shut down, closed once the worker is done
  std::optional<Clock::time_point> stalled_since;  // bytes to send, and the client took none since
};

struct Loop;

struct Job {
  Loop* loop;  // the loop that owns the connection, and takes the answer
  Connection* connection;
  int fd;  // the connection's socket: a worker sends its answer itself (see run_worker)
  FrontRequest request;
  Clock::time_point queued;
};
struct Completion {
  Connection* connection;
  FrontResponse response;
  std::size_t sent = 0;  // bytes of the response the worker sent itself
};

// What the loops and the workers share: the configuration, the bounds that hold across all
// connections (their count and the bytes being read) and the one queue of whole requests.
struct Shared {
  Shared(FrontConfig c, ConnectionFront::Process p, ConnectionFront::Render r)
      : config(std::move(c)), process(std::move(p)), render(std::move(r)) {}
  FrontConfig config;
  ConnectionFront::Process process;
  ConnectionFront::Render render;
  std::vector<std::thread> workers;
  std::atomic<std::size_t> open{0};
  std::atomic<std::size_t> buffered{0};  // bytes of requests being read, all connections of all loops
  std::atomic<bool> draining{false}, stopping{false}, started{false}, joined{false};

  std::mutex jobs_mutex;
  std::condition_variable jobs_ready;
  std::deque<Job> jobs;
  std::atomic<int> busy{0};  // workers answering a request
  int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool workers_stop = false;
};

// One event loop on a thread of its own, with the connections given to it: it alone reads them,
// arms them, closes them and checks their deadlines (a worker holding a request only sends its
// answer on the socket). The loops share the queue of whole requests and the workers.
struct Loop {
  explicit Loop(Shared& s)
      : config(s.config), render(s.render), open(s.open), buffered(s.buffered), draining(s.draining), stopping(s.stopping),
        jobs_mutex(s.jobs_mutex), jobs_ready(s.jobs_ready), jobs(s.jobs), busy(s.busy), cores(s.cores) {
    epoll_fd = ::epoll_create1(EPOLL_CLOEXEC);
    wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = wake_fd;
    ::epoll_ctl(epoll_fd, EPOLL_CTL_ADD, wake_fd, &ev);
  }
  ~Loop() {
    ::close(wake_fd);
    ::close(epoll_fd);
  }
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;

  const FrontConfig& config;
  const ConnectionFront::Render& render;
  std::atomic<std::size_t>& open;
  std::atomic<std::size_t>& buffered;
  std::atomic<bool>& draining;
  std::atomic<bool>& stopping;
  std::mutex& jobs_mutex;
  std::condition_variable& jobs_ready;
  std::deque<Job>& jobs;
  std::atomic<int>& busy;
  const int cores;

  int epoll_fd = -1, wake_fd = -1;
  std::thread thread;
  std::unordered_map<int, std::unique_ptr<Connection>> connections;  // this loop's thread's only
  std::optional<Clock::time_point> hard_stop;  // when stopping, everything ends by then
  std::optional<Clock::time_point> fresh_until;

  struct Adopted {
    int fd;
    bool over_limit;  // beyond max_connections when it was accepted: refused at once
  };
  std::mutex adopted_mutex;
  std::vector<Adopted> adopted;

  std::vector<Job> ready_jobs;  // made whole in this turn of the loop (flush_jobs)

  std::mutex done_mutex;
  std::vector<Completion> done;
  std::vector<Connection*> outputs;  // streamed pieces written (before the completion of the same)

  void wake() {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd, &one, sizeof one);
  }
  void give(int socket, bool over_limit) {  // any thread
    {
      std::lock_guard lock(adopted_mutex);
      adopted.push_back({socket, over_limit});
    }
    wake();
  }
  void complete(Completion completion);  // a worker's thread

  void run();
  void take_adopted(Clock::time_point now);
  void take_completions(Clock::time_point now);
  void on_event(Connection& c, std::uint32_t events, Clock::time_point now);
  void read_from(Connection& c, Clock::time_point now);
  void advance(Connection& c, Clock::time_point now);
  bool try_complete(Connection& c, Clock::time_point now);  // false: the request is not whole yet
  void dispatch(Connection& c, FrontRequest request, Clock::time_point now);
  void flush_jobs(Clock::time_point now);
  bool wake_for_waiting(Clock::time_point now);  // true while requests wait for a worker
  void refuse(Connection& c, FrontRefusal r, Clock::time_point now);
  void write_to(Connection& c, Clock::time_point now);
  void notify_output(Connection& c);
  void pump(Connection& c, Clock::time_point now);  // sends a stream's pieces as they come
  void lose_stream(Connection& c);
  void check_deadlines(Clock::time_point now);
  void watch(Connection& c, std::uint32_t events);
  void unwatch(Connection& c);
  void close(Connection& c);
  void reset_request(Connection& c);
  void account(Connection& c) {
    buffered += c.in.size() + c.body.size();
    buffered -= c.accounted;
    c.accounted = c.in.size() + c.body.size();
  }
};

}  // namespace

struct ConnectionFront::Impl : Shared {
  Impl(FrontConfig c, Process p, Render r) : Shared(std::move(c), std::move(p), std::move(r)) {
    const int n = config.loops > 0 ? config.loops : std::max(cores, kMinLoops);
    for (int i = 0; i < n; ++i) loops.push_back(std::make_unique<Loop>(*this));
  }
  std::vector<std::unique_ptr<Loop>> loops;
  std::atomic<unsigned> next_loop{0};
  void run_worker();
};

ConnectionFront::ConnectionFront(FrontConfig config, Process process, Render render)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(process), std::move(render))) {}

ConnectionFront::~ConnectionFront() { shutdown(); }

void ConnectionFront::start() {
  Impl& m = *impl_;
  if (m.started.exchange(true)) return;
  for (int i = 0; i < std::max(m.config.workers, 1); ++i) m.workers.emplace_back([&m] { m.run_worker(); });
  for (auto& loop : m.loops) loop->thread = std::thread([l = loop.get()] { l->run(); });
}

// Connections go to the loops in turn (clients' connections cost about the same). They are counted
// here, in the order they were accepted, so the limit refuses the latest whichever loop takes it.
void ConnectionFront::adopt(int socket) {
  Impl& m = *impl_;
  const bool over_limit = m.open.fetch_add(1) + 1 > m.config.max_connections;
  m.loops[m.next_loop.fetch_add(1, std::memory_order_relaxed) % m.loops.size()]->give(socket, over_limit);
}

void ConnectionFront::begin_drain() { impl_->draining = true; }

void ConnectionFront::shutdown() {
  Impl& m = *impl_;
  m.draining = true;
  m.stopping = true;
  if (!m.started || m.joined.exchange(true)) return;
  for (auto& loop : m.loops) loop->wake();
  for (auto& loop : m.loops) loop->thread.join();  // each returns once its connections are closed
  {
    std::lock_guard lock(m.jobs_mutex);
    m.workers_stop = true;
  }
  m.jobs_ready.notify_all();
  for (std::thread& t : m.workers) t.join();
}

std::size_t ConnectionFront::open_connections() const { return impl_->open.load(); }

// One-shot: each event disarms the connection until the front arms it again (for what it waits for
// next). So a connection a worker holds stays registered but silent (a hang-up is reported whatever
// the interest set, once), and handing a request to a worker costs no system call.
void Loop::watch(Connection& c, std::uint32_t events) {
  epoll_event ev{};
  ev.events = events | EPOLLONESHOT;
  ev.data.fd = c.fd;
  ::epoll_ctl(epoll_fd, c.registered ? EPOLL_CTL_MOD : EPOLL_CTL_ADD, c.fd, &ev);
  c.registered = true;
}

void Loop::unwatch(Connection& c) {
  if (c.registered) ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, c.fd, nullptr);
  c.registered = false;
}

void Loop::close(Connection& c) {
  buffered -= c.accounted;
  unwatch(c);
  ::close(c.fd);
  open.fetch_sub(1);
  connections.erase(c.fd);  // c is gone
}

void Loop::reset_request(Connection& c) {
  c.head.reset();
  c.chunked.reset();
  c.body_pos = 0;
  std::string().swap(c.body);
  c.in_request = false;
}

void ConnectionFront::Impl::run_worker() {
  for (;;) {
    Job job{};
    {
      std::unique_lock lock(jobs_mutex);
      jobs_ready.wait(lock, [this] { return workers_stop || !jobs.empty(); });
      if (jobs.empty()) return;
      job = std::move(jobs.front());
      jobs.pop_front();
      ++busy;
    }
    FrontResponse response;
    try {
      response = process(job.request);
    } catch (...) {
      // (Process answers its own failures; this is the last resort, should anything escape it: the
      // same problem document and headers as every other refusal of the front.)
      const HeadParse p = parse_request_head(job.request.bytes, config.head);
      response.bytes = render({500, "the server failed on this request", p.head.method, p.head.target, job.request.remote_ip, 0,
                               job.request.bytes});
      response.close = true;
    }
    response.close = response.close || job.request.close;
    // The worker sends the answer itself, as far as the socket takes it at once: the front thread
    // then only arms the connection again. (A connection a worker holds is never closed by the
    // front; a streamed answer's last bytes follow what waits in its output, through the front.)
    std::size_t sent = 0;
    auto* output = static_cast<StreamOutput*>(job.request.output);
    const bool streamed = output != nullptr && output->written();  // (and so no longer counted busy)
    if (!response.bytes.empty() && !streamed) {
      while (sent < response.bytes.size()) {
        const ssize_t n = ::send(job.fd, response.bytes.data() + sent, response.bytes.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0) {
          sent += static_cast<std::size_t>(n);
        } else if (n < 0 && errno == EINTR) {
          continue;
        } else {
          break;  // (the socket is full, or the client gone: the front finds out)
        }
      }
    }
    job.loop->complete({job.connection, std::move(response), sent});
    if (!streamed) --busy;  // (then back to the queue: the next request may be there already)
  }
}

void Loop::complete(Completion completion) {
  bool first = false;
  {
    std::lock_guard lock(done_mutex);
    first = done.empty() && outputs.empty();
    done.push_back(std::move(completion));
  }
  if (first) wake();  // (otherwise a wake-up is on its way and the loop takes them all)
}

void Loop::run() {
  std::vector<epoll_event> events(256);
  Clock::time_point last_check = Clock::now();
  bool requests_waiting = false;
  for (;;) {
    const int timeout_ms = static_cast<int>((requests_waiting ? kWakeAfter : kTick).count());
    const int n = ::epoll_wait(epoll_fd, events.data(), static_cast<int>(events.size()), timeout_ms);
    const Clock::time_point now = Clock::now();
    for (int i = 0; i < n; ++i) {
      const int fd = events[static_cast<std::size_t>(i)].data.fd;
      if (fd == wake_fd) {
        std::uint64_t v = 0;
        [[maybe_unused]] const ssize_t r = ::read(wake_fd, &v, sizeof v);
        continue;
      }
      const auto it = connections.find(fd);
      if (it != connections.end()) on_event(*it->second, events[static_cast<std::size_t>(i)].events, now);
      // Requests go to the workers every few events, not at the end of a long turn: a worker starts
      // on the first while the loop reads the others.
      if ((i + 1) % kFlushEvery == 0) flush_jobs(now);
    }
    take_adopted(now);
    take_completions(now);
    flush_jobs(now);
    requests_waiting = wake_for_waiting(now);
    if (now - last_check >= kTick || stopping) {
      check_deadlines(now);
      last_check = now;
    }
    if (stopping) {
      if (!hard_stop) {
        hard_stop = now + config.request_timeout;
        fresh_until = now + std::min(kFreshGrace, config.request_timeout);
        // Bytes that arrived before the stop count: an idle-looking connection may have a request.
        std::vector<Connection*> reading;
        for (auto& [fd, c] : connections) {
          if (c->phase == Phase::Reading && !c->in_request) reading.push_back(c.get());
        }
        for (Connection* c : reading) read_from(*c, now);
        flush_jobs(now);
      }
      // Idle connections end now; the others once their request is answered or its deadline passed.
      std::vector<Connection*> idle;
      for (auto& [fd, c] : connections) {
        // A stream still running at the deadline: its writes fail, its worker returns.
        if (now >= *hard_stop && c->phase == Phase::Queued && c->streaming && !c->stream_lost) lose_stream(*c);
        const bool over = now >= *hard_stop && c->phase != Phase::Queued;  // (a worker holds a queued one)
        // A connection that has not sent its first request yet was just accepted: its client is
        // about to send it (after a Connection: close it reconnected), so it gets a moment.
        const bool fresh = c->served == 0 && now < *fresh_until;
        if (over || (c->phase == Phase::Reading && !c->in_request && !fresh)) idle.push_back(c.get());
      }
      for (Connection* c : idle) close(*c);
      if (connections.empty()) {
        std::lock_guard lock(adopted_mutex);
        if (adopted.empty()) return;
      }
    }
  }
}

void Loop::take_adopted(Clock::time_point now) {
  std::vector<Adopted> fresh;
  {
    std::lock_guard lock(adopted_mutex);
    fresh.swap(adopted);
  }
  for (const auto& [fd, over_limit] : fresh) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    int yes = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    auto c = std::make_unique<Connection>();
    c->fd = fd;
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getpeername(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) address_of(a, c->remote_ip, c->remote_port);
    len = sizeof a;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) address_of(a, c->local_ip, c->local_port);
    c->deadline = now + config.keep_alive_timeout;
    Connection& ref = *c;
    connections.emplace(fd, std::move(c));
    if (over_limit) {
      refuse(ref, {503, "the server has " + std::to_string(config.max_connections) + " connections open, its limit", "", "",
                   ref.remote_ip, 1, {}},  // (nothing of a head read yet)
             now);
      continue;
    }
    read_from(ref, now);  // (the first bytes may be there already; it arms the connection for the rest)
  }
}

// A worker thread: a stream's first piece since the front last took them.
void Loop::notify_output(Connection& c) {
  bool first = false;
  {
    std::lock_guard lock(done_mutex);
    first = done.empty() && outputs.empty();
    outputs.push_back(&c);
  }
  if (first) wake();
}

void Loop::take_completions(Clock::time_point now) {
  std::vector<Completion> finished;
  std::vector<Connection*> written;
  {
    std::lock_guard lock(done_mutex);
    finished.swap(done);
    written.swap(outputs);
  }
  // Pieces first: a worker writes its pieces before it completes.
  for (Connection* c : written) {
    if (c->stream_lost) continue;
    if (!c->streaming) {
      // The kernel's part of the bound too: its send buffer would otherwise grow to megabytes
      // (tcp_wmem) for a client that does not read.
      const int size = static_cast<int>(config.max_stream_buffered_bytes);
      ::setsockopt(c->fd, SOL_SOCKET, SO_SNDBUF, &size, sizeof size);
    }
    c->streaming = true;
    if (c->out_pos == c->out.size()) pump(*c, now);  // (otherwise EPOLLOUT comes, and pump takes it)
  }
  for (Completion& f : finished) {
    Connection& c = *f.connection;
    if (c.streaming) {
      // What is still unsent of the stream goes first, then the worker's last bytes.
      c.streaming = false;
      c.stalled_since.reset();
      if (c.stream_lost) {
        close(c);
        continue;
      }
      std::string rest = c.out.substr(c.out_pos);
      rest += c.output->take();
      rest += f.response.bytes;
      f.response.bytes = std::move(rest);
    }
    c.out = std::move(f.response.bytes);
    c.out_pos = f.sent;
    c.close_after = f.response.close;
    c.phase = Phase::Writing;
    c.deadline = now + config.write_timeout;
    ++c.served;
    write_to(c, now);
  }
}

void Loop::on_event(Connection& c, std::uint32_t events, Clock::time_point now) {
  if (c.phase == Phase::Queued && c.streaming) {
    if (events & (EPOLLERR | EPOLLHUP)) return lose_stream(c);
    if (events & EPOLLOUT) pump(c, now);
    return;
  }
  if (c.phase == Phase::Writing) {
    if (events & (EPOLLERR | EPOLLHUP)) return close(c);
    if (events & EPOLLOUT) write_to(c, now);
    return;
  }
  if (c.phase == Phase::Reading || c.phase == Phase::Lingering) {
    if (events & (EPOLLIN | EPOLLRDHUP | EPOLLHUP | EPOLLERR)) read_from(c, now);
  }
}

void Loop::read_from(Connection& c, Clock::time_point now) {
  char buffer[kReadChunk];
  for (;;) {
    // A request in the making takes no more than its limits: a head up to one byte past its limit
    // (to see it is over), a body up to its declared length (chunked: the limit and a chunk's
    // framing). What a client pipelines beyond waits in the socket until its turn.
    std::size_t want = sizeof buffer;
    if (c.phase == Phase::Reading) {
      const std::size_t cap = !c.head ? config.head.max_head_bytes + 1
                              : c.head->framing == BodyFraming::Length ? c.head->head_bytes + static_cast<std::size_t>(c.head->content_length)
                                                                       : c.head->head_bytes + kReadChunk;
      if (c.in.size() >= cap) break;
      want = std::min(want, cap - c.in.size());
    }
    const ssize_t n = ::recv(c.fd, buffer, want, 0);
    if (n > 0) {
      if (c.phase == Phase::Lingering) {
        c.lingered += static_cast<std::size_t>(n);
        if (c.lingered > kLingerBytes) return close(c);
        continue;
      }
      if (!c.in_request) {
        c.in_request = true;
        c.deadline = now + config.request_timeout;
      }
      c.in.append(buffer, static_cast<std::size_t>(n));
      account(c);
      if (buffered > config.max_buffered_bytes) {
        refuse(c, {503, "the server holds " + std::to_string(config.max_buffered_bytes) + " bytes of requests being read, its limit; retry later",
                   "", "", c.remote_ip, 1, c.in},
               now);
        return;
      }
      if (static_cast<std::size_t>(n) < want) break;
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 && c.phase == Phase::Reading) {
      c.peer_closed = true;  // a whole request already here is still answered
      break;
    }
    return close(c);  // the client reset the connection, or ended it while lingering
  }
  if (c.phase == Phase::Lingering) return watch(c, EPOLLIN | EPOLLRDHUP);
  if (c.phase != Phase::Reading) return;
  if (!c.peer_closed) {
    if (!try_complete(c, now)) watch(c, EPOLLIN | EPOLLRDHUP);  // the rest of the request
    return;
  }
  unwatch(c);  // (the end of the stream would be reported again and again)
  advance(c, now);
  // c may be gone here; if it is still reading, its request can never complete.
}

// Parses what has arrived; a whole request goes to the workers. A connection whose client has shut
// down its side and whose request is not whole is closed.
void Loop::advance(Connection& c, Clock::time_point now) {
  if (!try_complete(c, now) && c.peer_closed) close(c);
}

bool Loop::try_complete(Connection& c, Clock::time_point now) {
  if (c.in.empty()) return false;
  if (!c.head) {
    HeadParse p = parse_request_head(c.in, config.head);
    if (p.state == HeadParse::State::Incomplete) return false;
    if (p.state == HeadParse::State::Refused) {
      refuse(c, {p.status, std::move(p.detail), p.head.method, p.head.target, c.remote_ip, 0, c.in}, now);
      return true;
    }
    RequestHead& h = p.head;
    if (h.framing == BodyFraming::Length && h.content_length > config.max_body_bytes) {
      refuse(c, {413, "the request body has " + std::to_string(h.content_length) + " bytes; the limit is " +
                                 std::to_string(config.max_body_bytes) + " bytes",
                        h.method, h.target, c.remote_ip, 0, c.in},
                    now);
      return true;
    }
    if (h.framing == BodyFraming::Chunked) {
      c.chunked.emplace(config.max_body_bytes, config.head.max_request_line_bytes);
      c.body_pos = h.head_bytes;
    }
    const bool body_pending = (h.framing == BodyFraming::Length && c.in.size() < h.head_bytes + h.content_length) ||
                              (h.framing == BodyFraming::Chunked && c.in.size() == h.head_bytes);
    if (h.expect_continue && body_pending) {
      static constexpr std::string_view kContinue = "HTTP/1.1 100 Continue\r\n\r\n";
      [[maybe_unused]] const ssize_t sent = ::send(c.fd, kContinue.data(), kContinue.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    }
    c.head = std::move(h);
  }
  const RequestHead& h = *c.head;
  std::size_t consumed = 0;
  std::string body;
  if (h.framing == BodyFraming::Chunked) {
    const ChunkedDecoder::Status status = c.chunked->feed(c.in, c.body_pos, c.body);
    // What is decoded leaves `in`: the head and the undecoded rest stay.
    c.in.erase(h.head_bytes, c.body_pos - h.head_bytes);
    c.body_pos = h.head_bytes;
    account(c);
    switch (status) {
      case ChunkedDecoder::Status::NeedMore: return false;
      case ChunkedDecoder::Status::Malformed:
        refuse(c, {400, "the chunked request body is malformed", h.method, h.target, c.remote_ip, 0, c.in}, now);
        return true;
      case ChunkedDecoder::Status::TooLarge:
        refuse(c, {413, "the request body is longer than the limit of " + std::to_string(config.max_body_bytes) + " bytes",
                          h.method, h.target, c.remote_ip, 0, c.in},
                      now);
        return true;
      case ChunkedDecoder::Status::Done: break;
    }
    consumed = c.body_pos;
    body = std::move(c.body);
  } else {
    const std::size_t length = h.framing == BodyFraming::Length ? static_cast<std::size_t>(h.content_length) : 0;
    if (c.in.size() < h.head_bytes + length) return false;
    consumed = h.head_bytes + length;
    body = c.in.substr(h.head_bytes, length);
  }
  FrontRequest request;
  request.bytes = canonical_head(h, body.size());
  request.bytes += body;
  request.close = h.close || c.peer_closed;
  request.remote_ip = c.remote_ip;
  request.remote_port = c.remote_port;
  request.local_ip = c.local_ip;
  request.local_port = c.local_port;
  c.in.erase(0, consumed);
  if (c.in.empty()) std::string().swap(c.in);  // an idle connection keeps no buffer
  account(c);
  reset_request(c);
  dispatch(c, std::move(request), now);
  return true;
}

void Loop::dispatch(Connection& c, FrontRequest request, Clock::time_point now) {
  request.close = request.close || draining || c.served + 1 >= config.keep_alive_max_requests;
  if (!c.output) {
    c.output = std::make_unique<StreamOutput>(c, config.max_stream_buffered_bytes, stopping, busy,
                                              [this](Connection& to) { notify_output(to); });
  } else {
    c.output->reset();
  }
  c.streaming = false;
  c.stream_lost = false;
  c.stalled_since.reset();
  request.output = c.output.get();
  c.phase = Phase::Queued;  // (disarmed: it is not armed again before the answer, see watch)
  ready_jobs.push_back({this, &c, c.fd, std::move(request), now});
}

// The requests made whole in one turn of the loop go to the workers together: one lock of the
// queue, and no worker woken while the front still holds it.
// Front thread, every turn of the loop: one more worker for the oldest request if it has waited
// kWakeAfter (the loop turns at least every kWakeAfter while requests wait).
bool Loop::wake_for_waiting(Clock::time_point now) {
  bool waiting = false, late = false;
  {
    std::lock_guard lock(jobs_mutex);
    waiting = !jobs.empty();
    late = waiting && now - jobs.front().queued >= kWakeAfter;
  }
  if (late) jobs_ready.notify_one();
  return waiting;
}

void Loop::flush_jobs(Clock::time_point now) {
  if (ready_jobs.empty()) return;
  std::size_t added = 0;
  std::vector<Job> full;
  {
    std::lock_guard lock(jobs_mutex);
    for (Job& job : ready_jobs) {
      if (jobs.size() < config.max_queued_requests) {
        jobs.push_back(std::move(job));
        ++added;
      } else {
        full.push_back(std::move(job));
      }
    }
  }
  ready_jobs.clear();
  // A sleeping worker is woken only while fewer workers than cores are busy: beyond, the busy ones
  // take the queued requests as they finish (a wake-up, a context switch and a sleep per request
  // cost more than a tiny request; with 64 workers each request used to wake another, cold one).
  // A request that waits over kWakeAfter all the same gets a worker (wake_for_waiting), so a long
  // computation holding the cores does not hold up a short request.
  const int idle_cores = std::max(cores - busy.load(), 0);
  const auto workers = static_cast<std::size_t>(std::max(config.workers, 1));
  for (std::size_t i = 0; i < std::min({added, workers, static_cast<std::size_t>(idle_cores)}); ++i) jobs_ready.notify_one();
  for (Job& job : full) {
    refuse(*job.connection, {503, "every worker is busy and " + std::to_string(config.max_queued_requests) + " requests wait; retry later",
                             "", "", job.connection->remote_ip, 1, job.request.bytes},
           now);
  }
}

void Loop::refuse(Connection& c, FrontRefusal r, Clock::time_point now) {
  c.out = render(r);
  c.out_pos = 0;
  c.close_after = true;
  c.refused = true;
  c.phase = Phase::Writing;
  c.deadline = now + config.write_timeout;
  reset_request(c);
  write_to(c, now);
}

void Loop::write_to(Connection& c, Clock::time_point now) {
  while (c.out_pos < c.out.size()) {
    const ssize_t n = ::send(c.fd, c.out.data() + c.out_pos, c.out.size() - c.out_pos, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      c.out_pos += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      watch(c, EPOLLOUT);
      return;
    }
    if (n < 0 && errno == EINTR) continue;
    return close(c);
  }
  std::string().swap(c.out);
  c.out_pos = 0;
  if (c.close_after && stopping) return close(c);  // (no lingering: the process is on its way out)
  if (c.close_after) {
    // Lingering close: no more writes, read what is still coming, close on its end or the deadline.
    ::shutdown(c.fd, SHUT_WR);
    c.phase = Phase::Lingering;
    c.deadline = now + std::min(kLingerTime, config.request_timeout);
    std::string().swap(c.in);
    account(c);
    watch(c, EPOLLIN | EPOLLRDHUP);
    return read_from(c, now);
  }
  c.phase = Phase::Reading;
  c.deadline = now + config.keep_alive_timeout;
  watch(c, EPOLLIN | EPOLLRDHUP);
  if (!c.in.empty()) {
    // A pipelined request already here: its deadline runs from now.
    c.in_request = true;
    c.deadline = now + config.request_timeout;
    advance(c, now);
  }
  // (otherwise epoll reports the next request: reading now would mostly find nothing)
}

void Loop::pump(Connection& c, Clock::time_point now) {
  for (;;) {
    if (c.out_pos == c.out.size()) {
      std::string more = c.output->take();
      if (more.empty()) {
        std::string().swap(c.out);
        c.out_pos = 0;
        c.stalled_since.reset();
        // (disarmed, see watch, until the worker writes again)
        return;
      }
      c.out = std::move(more);
      c.out_pos = 0;
    }
    const ssize_t n = ::send(c.fd, c.out.data() + c.out_pos, c.out.size() - c.out_pos, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      c.out_pos += static_cast<std::size_t>(n);
      c.stalled_since.reset();
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (!c.stalled_since) c.stalled_since = now;
      watch(c, EPOLLOUT);
      return;
    }
    if (n < 0 && errno == EINTR) continue;
    return lose_stream(c);  // the client is gone
  }
}

// The client of a stream is gone or stopped reading: the worker's writes fail from now on, and the
// connection is closed once the worker has returned (it still refers to it).
void Loop::lose_stream(Connection& c) {
  c.stream_lost = true;
  c.output->lose();
  unwatch(c);
  ::shutdown(c.fd, SHUT_RDWR);
  std::string().swap(c.out);
  c.out_pos = 0;
  c.stalled_since.reset();
}

void Loop::check_deadlines(Clock::time_point now) {
  // Whole requests that waited too long for a worker are refused (503), oldest first.
  // (The queue is in the order requests were made whole: the late ones are at its head; each loop
  // takes out its own, whose connections only it may touch.)
  std::vector<Job> late;
  {
    std::lock_guard lock(jobs_mutex);
    for (auto it = jobs.begin(); it != jobs.end() && now - it->queued > config.queue_timeout;) {
      if (it->loop != this) {
        ++it;
        continue;
      }
      late.push_back(std::move(*it));
      it = jobs.erase(it);
    }
  }
  for (Job& job : late) {
    refuse(*job.connection, {503, "no worker was free within " + std::to_string(config.queue_timeout.count()) + " ms; retry later", "",
                             "", job.connection->remote_ip, 1, job.request.bytes},
           now);
  }
  std::vector<Connection*> expired;
  for (auto& [fd, c] : connections) {
    // A stream is not bound by the request timeout, but by its client's reading: dropped when it
    // has taken nothing of what waits for write_timeout.
    if (c->phase == Phase::Queued && c->streaming && !c->stream_lost && c->stalled_since &&
        now - *c->stalled_since >= config.write_timeout) {
      lose_stream(*c);
    }
    if ((c->phase == Phase::Reading || c->phase == Phase::Writing || c->phase == Phase::Lingering) && now >= c->deadline) {
      expired.push_back(c.get());
    }
  }
  for (Connection* c : expired) {
    if (c->phase == Phase::Reading && c->in_request) {
      const std::string method = c->head ? c->head->method : "", target = c->head ? c->head->target : "";
      refuse(*c, {408, "the request did not arrive within " + std::to_string(config.request_timeout.count()) + " ms", method,
                  target, c->remote_ip, 0, c->in},
             now);
    } else {
      close(*c);  // idle past the keep-alive timeout, a response not taken, or the linger over
    }
  }
}

}  // namespace heave::server
