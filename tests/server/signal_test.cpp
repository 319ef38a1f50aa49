// The heave executable as a container runs it: `heave serve` logs where it listens, answers, and on
// SIGTERM or SIGINT finishes the request in flight and exits 0.
#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/http_client.hpp"
#include "support/requests.hpp"

namespace heave::server::test {
namespace {

// `heave serve --port 0 --log-format json` with its standard error on a pipe.
class ServeProcess {
 public:
  ServeProcess() {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDERR_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execl(HEAVE_BINARY, HEAVE_BINARY, "serve", "--host", "127.0.0.1", "--port", "0", "--threads", "4",
              "--log-format", "json", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    err_ = fds[0];
    // The startup line names the ephemeral port.
    for (const json& line : read_lines_until("listening", 10000)) {
      if (line["event"] == "listening") port_ = line["port"];
    }
  }
  ~ServeProcess() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (err_ >= 0) ::close(err_);
  }

  int port() const { return port_; }
  void signal(int sig) const { ::kill(pid_, sig); }

  // The exit status, or -1 when the process did not exit normally within the timeout.
  int wait_exit(int timeout_ms) {
    for (int waited = 0; waited < timeout_ms; ++waited) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      ::usleep(1000);
    }
    return -1;
  }

  // JSON log lines read until one has event `event` (or the timeout, or the end of the stream).
  std::vector<json> read_lines_until(const std::string& event, int timeout_ms) {
    std::vector<json> lines;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < deadline) {
      for (std::size_t nl = pending_.find('\n'); nl != std::string::npos; nl = pending_.find('\n')) {
        lines.push_back(json::parse(pending_.substr(0, nl)));
        pending_.erase(0, nl + 1);
        if (lines.back()["event"] == event) return lines;
      }
      pollfd p{err_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::read(err_, buf, sizeof buf);
      if (n <= 0) break;
      pending_.append(buf, static_cast<std::size_t>(n));
    }
    return lines;
  }

 private:
  pid_t pid_ = -1;
  int err_ = -1;
  int port_ = 0;
  bool reaped_ = false;
  std::string pending_;
};

bool has_event(const std::vector<json>& lines, const std::string& event) {
  for (const json& l : lines) {
    if (l["event"] == event) return true;
  }
  return false;
}

TEST(Signals, SigtermFinishesTheRequestInFlightAndExitsZero) {
  ServeProcess heave;
  ASSERT_GT(heave.port(), 0);
  // Headers and half the body of a plan: the request is in flight, the server waits for the rest.
  const std::string body = plan_request().dump();
  RawConnection slow(heave.port());
  ASSERT_TRUE(slow.send("POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
                        std::to_string(body.size()) + "\r\n\r\n" + body.substr(0, body.size() / 2)));
  // The connection front holds it (the scrape sees two connections, its own included).
  ASSERT_TRUE(eventually([&] {
    return HttpClient(heave.port()).get("/metrics", {{"Connection", "close"}}).body.find("heave_http_connections_open 2\n") !=
           std::string::npos;
  }));

  heave.signal(SIGTERM);
  const std::vector<json> drain = heave.read_lines_until("draining", 5000);
  ASSERT_TRUE(has_event(drain, "draining"));
  ASSERT_TRUE(slow.send(body.substr(body.size() / 2)));
  const std::string answer = slow.receive(10000, [](const std::string& r) { return r.find("\"samples\"") != std::string::npos && r.ends_with("}}"); });
  EXPECT_EQ(answer.rfind("HTTP/1.1 200 ", 0), 0u) << answer.substr(0, 300);
  EXPECT_EQ(heave.wait_exit(15000), 0);
  EXPECT_TRUE(has_event(heave.read_lines_until("stopped", 2000), "stopped"));
}

TEST(Signals, SigintExitsZero) {
  ServeProcess heave;
  ASSERT_GT(heave.port(), 0);
  EXPECT_EQ(HttpClient(heave.port()).get("/healthz", {{"Connection", "close"}}).status, 200);
  heave.signal(SIGINT);
  EXPECT_EQ(heave.wait_exit(15000), 0);
}

TEST(Signals, ABusyPortExitsOne) {
  ServeProcess first;
  ASSERT_GT(first.port(), 0);
  const std::string cmd = std::string(HEAVE_BINARY) + " serve --port " + std::to_string(first.port()) + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
}

// Standard output and error of a shell command.
std::string shell_output(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen((command + " 2>&1").c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

std::string heave_output(const std::string& args) { return shell_output(std::string(HEAVE_BINARY) + " " + args); }

TEST(Options, ServeHelpNamesEveryEnvironmentVariable) {
  const std::string help = heave_output("serve --help");
  for (const char* var : {"HEAVE_HOST", "HEAVE_PORT", "HEAVE_THREADS", "HEAVE_WEB_ROOT", "HEAVE_LOG_LEVEL",
                          "HEAVE_LOG_FORMAT", "HEAVE_DRAIN_DELAY"}) {
    EXPECT_NE(help.find(std::string("(Env:") + var + ")"), std::string::npos) << var << "\n" << help;
  }
  EXPECT_NE(help.find("1048576 bytes"), std::string::npos);
  EXPECT_EQ(heave_output("--version"), std::string("heave ") + HEAVE_VERSION + "\n");
}

TEST(Options, EnvironmentVariablesConfigureTheServer) {
  // Refused values prove the variables are read: a log format that does not exist, a busy port.
  EXPECT_NE(shell_output("HEAVE_LOG_FORMAT=xml " + std::string(HEAVE_BINARY) + " serve").find("--log-format"),
            std::string::npos);
  ServeProcess first;
  ASSERT_GT(first.port(), 0);
  const std::string busy = "HEAVE_PORT=" + std::to_string(first.port()) + " HEAVE_LOG_FORMAT=json " + HEAVE_BINARY + " serve";
  const std::string out = shell_output(busy);
  EXPECT_NE(out.find(R"("event":"bind_failed")"), std::string::npos) << out;
  std::string address = "127.0.0.1:";
  address += std::to_string(first.port());
  EXPECT_NE(out.find(address), std::string::npos) << out;
}

}  // namespace
}  // namespace heave::server::test
