#include "core/isolated_loader.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "core/sanitizers.hpp"

extern char **environ;

namespace dp {
namespace {

// Frame: magic, status, message length, payload length, message, payload.
constexpr char reply_magic[4] = {'D', 'P', 'L', '1'};
constexpr size_t reply_header_bytes = 4 + 4 + 4 + 8;
constexpr uint32_t max_reply_message = 4096;

const char *env(const char *name) {
  const char *v = std::getenv(name);
  return v && *v ? v : nullptr;
}

double env_number(const char *name, double fallback, double min, double max) {
  const char *v = env(name);
  if (!v) return fallback;
  char *end = nullptr;
  const double x = std::strtod(v, &end);
  require(end != v && *end == '\0' && std::isfinite(x) && x >= min && x <= max, DP_ERR_OUT_OF_RANGE,
          std::string("environment variable ") + name + " = '" + excerpt(v) +
              "' is not a number in " + std::to_string(min) + ".." + std::to_string(max));
  return x;
}

std::string bytes_text(uint64_t b) {
  if (b % (1ull << 30) == 0) return std::to_string(b >> 30) + " GiB";
  return std::to_string(b >> 20) + " MiB";
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

std::string signal_name(int sig) {
  const char *abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

bool write_all(int fd, const char *p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// Statuses the helper may hand back; anything else from it is a malformed reply.
bool known_file_status(int32_t s) {
  switch (s) {
    case DP_ERR_IO:
    case DP_ERR_PARSE:
    case DP_ERR_BAD_MESH:
    case DP_ERR_UNSUPPORTED:
    case DP_ERR_OUT_OF_RANGE:
    case DP_ERR_UNKNOWN_NAME:
    case DP_ERR_NOT_FINITE:
    case DP_ERR_INVALID_ARGUMENT:
    case DP_ERR_OUT_OF_MEMORY:
      return true;
    default:
      return false;
  }
}

// Owns the spawned helper: kills and reaps it on every path, so no zombie is left.
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait(true);
    }
  }
  Child(const Child &) = delete;
  Child &operator=(const Child &) = delete;
  void kill() { ::kill(pid_, SIGKILL); }
  // True when the child has ended (status() is then valid, or unknown when the host
  // reaps children itself, SIGCHLD ignored).
  bool wait(bool block) {
    for (;;) {
      const pid_t r = ::waitpid(pid_, &status_, block ? 0 : WNOHANG);
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) return false;
      known_ = r == pid_;
      pid_ = -1;
      return true;
    }
  }
  bool status_known() const { return known_; }
  int status() const { return status_; }

 private:
  pid_t pid_;
  int status_ = 0;
  bool known_ = false;
};

class Pipe {
 public:
  Pipe() {
    if (::pipe2(fd_, O_CLOEXEC) != 0)
      throw Error(DP_ERR_IO, std::string("cannot create a pipe for the isolated loader: ") +
                                 std::strerror(errno));
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe &) = delete;
  Pipe &operator=(const Pipe &) = delete;
  int read_end() const { return fd_[0]; }
  int write_end() const { return fd_[1]; }
  void close_read() { close_one(fd_[0]); }
  void close_write() { close_one(fd_[1]); }

 private:
  static void close_one(int &fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  int fd_[2] = {-1, -1};
};

// The helper's environment: the caller's, and under ASan the limits ASan can keep (RSS
// and single allocations) with its reports turned into one exit code.
std::vector<std::string> helper_environment(uint64_t memory_bytes) {
  std::vector<std::string> env;
  const std::string limits_var = std::string(input_limits_variable) + "=";
  for (char **e = environ; *e; ++e)
    if (std::strncmp(*e, limits_var.c_str(), limits_var.size()) != 0) env.emplace_back(*e);
  env.push_back(limits_var + encode_input_limits());  // dp_set_input_limit's caps
  if (!built_with_asan) return env;
  const std::string mb = std::to_string(memory_bytes >> 20);
  const std::string limits = "hard_rss_limit_mb=" + mb + ":max_allocation_size_mb=" + mb +
                             ":abort_on_error=0:exitcode=" + std::to_string(loader_exit_sanitizer);
  for (const char *name : {"ASAN_OPTIONS=", "UBSAN_OPTIONS="}) {
    auto it = std::find_if(env.begin(), env.end(),
                           [&](const std::string &v) { return v.rfind(name, 0) == 0; });
    if (it == env.end())
      env.push_back(std::string(name) + limits);
    else
      *it += ":" + limits;  // later options win
  }
  return env;
}

pid_t spawn(const std::string &loader, const std::vector<std::string> &argv_s, int reply_fd,
            uint64_t memory_bytes) {
  std::vector<std::string> env_s = helper_environment(memory_bytes);
  std::vector<char *> envp;
  for (const std::string &e : env_s) envp.push_back(const_cast<char *>(e.c_str()));
  envp.push_back(nullptr);
  std::vector<char *> argv;
  for (const std::string &a : argv_s) argv.push_back(const_cast<char *>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&fa);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_adddup2(&fa, reply_fd, loader_reply_fd);
  // The parsers may print; nothing of theirs reaches the host's terminal or logs.
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  // The host may block or catch signals; the helper starts with the defaults, so the
  // limits' SIGXCPU and a crash's SIGSEGV end it as they should.
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  sigdelset(&all, SIGKILL);
  sigdelset(&all, SIGSTOP);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, loader.c_str(), &fa, &attr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0)
    throw Error(DP_ERR_IO,
                "cannot start the isolated loader '" + loader + "': " + std::strerror(rc));
  return pid;
}

struct Reply {
  std::string bytes;
  bool timed_out = false;
  bool too_large = false;
  dp_status stopped = DP_OK;  // the caller's limits: TIMEOUT or CANCELLED
};

// Expected frame size once the header is in, 0 before; too_large when the header
// declares more than `cap`.
uint64_t frame_size(const std::string &b, uint64_t cap, bool &too_large) {
  if (b.size() < reply_header_bytes) return 0;
  uint32_t msg = 0;
  uint64_t payload = 0;
  std::memcpy(&msg, b.data() + 8, 4);
  std::memcpy(&payload, b.data() + 12, 8);
  too_large = msg > max_reply_message || payload > cap;
  return too_large ? 0 : reply_header_bytes + msg + payload;
}

Reply read_reply(int fd, Child &child, std::chrono::steady_clock::time_point deadline, uint64_t cap,
                 CallLimits *call) {
  Reply r;
  char buf[1 << 16];
  for (;;) {
    if (call && (r.stopped = call->poll()) != DP_OK) {
      child.kill();
      return r;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      r.timed_out = true;
      child.kill();
      return r;
    }
    // With the caller's limits to keep, wake every millisecond to poll them.
    pollfd p{fd, POLLIN, 0};
    const long long wait_ms = call ? 1 : 1000;
    const int n = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count() + 1, wait_ms)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) continue;
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (got <= 0) return r;  // end of file: the helper closed its end or ended
    r.bytes.append(buf, static_cast<size_t>(got));
    const uint64_t expected = frame_size(r.bytes, cap, r.too_large);
    if (r.too_large || (expected && r.bytes.size() > expected)) {
      r.too_large = true;
      child.kill();
      return r;
    }
  }
}

// After the pipe closed, the helper gets the rest of the time limit to exit.
bool reap(Child &child, std::chrono::steady_clock::time_point deadline, CallLimits *call) {
  while (!child.wait(false)) {
    if (std::chrono::steady_clock::now() >= deadline || (call && call->poll() != DP_OK)) {
      child.kill();
      child.wait(true);
      return false;
    }
    const timespec ms{0, 1000000};
    ::nanosleep(&ms, nullptr);
  }
  return true;
}

[[noreturn]] void fail(const std::string &what, const std::string &happened) {
  throw Error(DP_ERR_PARSE, what + ": " + happened +
                                " (the file is read in an isolated process; "
                                "DEMOPLAN_ISOLATION=off reads trusted files in-process)");
}

std::string decode(const std::string &b, const std::string &what) {
  bool too_large = false;
  const uint64_t expected = frame_size(b, ~0ull, too_large);
  if (expected == 0 || b.size() != expected || std::memcmp(b.data(), reply_magic, 4) != 0)
    fail(what, "the loader ended with a malformed reply of " + std::to_string(b.size()) + " bytes");
  int32_t status = 0;
  uint32_t msg_len = 0;
  std::memcpy(&status, b.data() + 4, 4);
  std::memcpy(&msg_len, b.data() + 8, 4);
  if (status == DP_OK) return b.substr(reply_header_bytes + msg_len);
  const std::string msg = excerpt(b.substr(reply_header_bytes, msg_len), max_reply_message);
  if (!known_file_status(status))
    fail(what, "the loader failed with status " + std::to_string(status) + ": " + msg);
  throw Error(status, msg);
}

}  // namespace

bool isolation_enabled() {
  const char *v = env("DEMOPLAN_ISOLATION");
  if (!v) return true;
  for (const char *off : {"0", "off", "OFF", "no", "NO", "false", "FALSE"})
    if (std::strcmp(v, off) == 0) return false;
  return true;
}

LoaderLimits loader_limits() {
  LoaderLimits l;
  l.time_s = env_number("DEMOPLAN_LOADER_TIME_LIMIT_S", l.time_s, 0.001, 1e6);
  const double mb = env_number("DEMOPLAN_LOADER_MEMORY_LIMIT_MB",
                               static_cast<double>(l.memory_bytes >> 20), 64, 1 << 24);
  l.memory_bytes = static_cast<uint64_t>(mb) << 20;
  return l;
}

std::string run_isolated(const std::string &loader, const LoaderLimits &limits,
                         const std::string &kind, const std::string &file,
                         const std::vector<std::string> &args, const std::string &what,
                         CallLimits *call) {
  std::vector<std::string> argv = {loader, kind, file, std::to_string(limits.time_s),
                                   std::to_string(limits.memory_bytes)};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<int64_t>(limits.time_s * 1e6));
  Pipe pipe;
  Child child(spawn(loader, argv, pipe.write_end(), limits.memory_bytes));
  pipe.close_write();  // so the read end sees end-of-file when the helper is gone
  // The helper's address space bounds what it can send; the frame may not claim more.
  const Reply reply = read_reply(pipe.read_end(), child, deadline, limits.memory_bytes, call);
  pipe.close_read();
  const bool killed = reply.timed_out || reply.too_large || reply.stopped != DP_OK;
  const bool ended = killed ? child.wait(true) : reap(child, deadline, call);
  const dp_status stopped = call ? call->status() : DP_OK;
  if (stopped != DP_OK)
    throw Error(stopped, what + ": " +
                             (stopped == DP_ERR_CANCELLED ? "cancelled by should_stop"
                                                          : "the call's time limit ran out") +
                             " while the isolated loader was reading it (the loader was killed)");
  if (reply.timed_out || !ended)
    fail(what, "the loader was killed after " + seconds_text(limits.time_s) +
                   " (its time limit; DEMOPLAN_LOADER_TIME_LIMIT_S sets it)");
  if (reply.too_large) fail(what, "the loader's reply was larger than it declared or allowed");
  if (child.status_known()) {
    const int st = child.status();
    if (WIFSIGNALED(st)) {
      const int sig = WTERMSIG(st);
      if (sig == SIGXCPU || sig == SIGKILL)
        fail(what, "the loader was killed by " + signal_name(sig) +
                       " after using its CPU-time limit of " +
                       seconds_text(std::ceil(limits.time_s) + 1) + " or exhausting memory");
      fail(what, "the loader crashed with " + signal_name(sig));
    }
    if (built_with_asan && WIFEXITED(st) && WEXITSTATUS(st) == loader_exit_sanitizer)
      fail(what,
           "the loader was stopped by AddressSanitizer (a crash, a memory error or its "
           "memory limit of " +
               bytes_text(limits.memory_bytes) + ")");
    if (WIFEXITED(st) && WEXITSTATUS(st) == loader_exit_out_of_memory)
      fail(what, "the loader ran out of memory (limit " + bytes_text(limits.memory_bytes) +
                     "; DEMOPLAN_LOADER_MEMORY_LIMIT_MB sets it)");
    if (WIFEXITED(st) && WEXITSTATUS(st) != 0)
      fail(what,
           "the loader exited with status " + std::to_string(WEXITSTATUS(st)) + " without a reply");
  }
  return decode(reply.bytes, what);
}

std::string run_isolated(const char *loader, const std::string &kind, const std::string &file,
                         const std::vector<std::string> &args, const std::string &what,
                         CallLimits *call) {
  return run_isolated(find_loader(loader), loader_limits(), kind, file, args, what, call);
}

bool write_loader_reply(dp_status status, const std::string &message, const std::string &payload) {
  const uint32_t msg_len =
      static_cast<uint32_t>(std::min<size_t>(message.size(), max_reply_message));
  const uint64_t payload_len = payload.size();
  char header[reply_header_bytes];
  std::memcpy(header, reply_magic, 4);
  std::memcpy(header + 4, &status, 4);
  std::memcpy(header + 8, &msg_len, 4);
  std::memcpy(header + 12, &payload_len, 8);
  return write_all(loader_reply_fd, header, sizeof header) &&
         write_all(loader_reply_fd, message.data(), msg_len) &&
         write_all(loader_reply_fd, payload.data(), payload.size());
}

}  // namespace dp
