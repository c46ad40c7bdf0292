#include "gnuplot_session.hpp"

#include <cerrno>
#include <cmath>
#include <chrono>
#include <csignal>
#include <poll.h>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "moto/bridge/gnuplot.hpp"

extern char** environ;

namespace moto::bridge::detail {

namespace {

/// [bytes] The most of gnuplot's messages one figure keeps (a figure's error is a few lines).
constexpr std::size_t kMaxMessages = 1 << 16;

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

GnuplotSession::GnuplotSession() {
  // Every descriptor is close-on-exec, so a gnuplot started by another thread never holds this
  // one's input open (which would keep it from seeing the end of its input).
  int in[2], out[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0)
    throw std::runtime_error(std::string("cannot create a socket for gnuplot: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(in[0]), ::close(in[1]);
    throw std::runtime_error(std::string("cannot create a pipe for gnuplot: ") + std::strerror(e));
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[1], 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, out[1], 2);
  // Nothing else reaches gnuplot: a descriptor another thread opened without close-on-exec (an
  // std::ofstream's) would otherwise stay open in it for the thread's whole life.
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);
  char name[] = "gnuplot";
  char* argv[] = {name, nullptr};
  const int rc = ::posix_spawnp(&pid_, name, &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(in[1]), ::close(out[1]);
  in_ = in[0], out_ = out[0];
  if (rc != 0) {
    pid_ = -1;
    close_fd(in_), close_fd(out_);
    throw std::runtime_error(std::string("cannot run gnuplot: ") + std::strerror(rc));
  }
}

GnuplotSession::~GnuplotSession() {
  close_fd(in_);  // gnuplot exits at the end of its input
  close_fd(out_);
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

int GnuplotSession::run(const std::string& script, std::string& messages, int& died_status, double timeout_s,
                        bool& timed_out) {
  const std::string marker = "moto-end-of-script-" + std::to_string(++scripts_) + " ";
  // `load` stops at a script's first error (the rest of it is skipped); gnuplot, reading commands
  // from a non-terminal, then goes on with the next line: the marker with the error number, on
  // stderr (`set print` without a file) whatever the script did with `set print`.
  const std::string cmd = "load " + gnuplot_quote(script) + "\nset print\nprint sprintf('" + marker + "%d', GPVAL_ERRNO)\n";
  messages.clear();
  died_status = 0;
  timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto died = [&] {
    close_fd(in_), close_fd(out_);
    int status = 0;
    while (pid_ > 0 && ::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    died_status = status;
    return -1;
  };
  for (std::size_t sent = 0; sent < cmd.size();) {
    const ssize_t n = ::send(in_, cmd.data() + sent, cmd.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return died();
    sent += static_cast<std::size_t>(n);
  }
  char buf[4096];
  for (;;) {
    for (std::size_t eol; (eol = pending_.find('\n')) != std::string::npos;) {
      const std::string line = pending_.substr(0, eol);
      pending_.erase(0, eol + 1);
      if (line.compare(0, marker.size(), marker) == 0) return std::stoi(line.substr(marker.size()));
      messages += line + "\n";
    }
    // Wait for gnuplot's output no longer than the deadline: a hung gnuplot is killed, not waited on.
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    pollfd pfd{out_, POLLIN, 0};
    const int ready = left > 0.0 ? ::poll(&pfd, 1, static_cast<int>(std::ceil(left * 1e3))) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {  // the bound reached, or poll itself failed: never fall back to a blocking read
      timed_out = ready == 0;
      ::kill(pid_, SIGKILL);
      return died();
    }
    const ssize_t n = ::read(out_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      messages += pending_;
      pending_.clear();
      return died();
    }
    pending_.append(buf, static_cast<std::size_t>(n));
    // A gnuplot printing without end (a script in a loop of prints) must not grow the messages
    // without bound either: keep the first kMaxMessages bytes of them.
    if (messages.size() > kMaxMessages) messages.resize(kMaxMessages);
    if (pending_.size() > kMaxMessages) pending_.erase(0, pending_.size() - kMaxMessages);  // a line without end: its tail
  }
}

}  // namespace moto::bridge::detail
