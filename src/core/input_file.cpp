#include "core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace dp {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string where(const std::string &path, const std::string &what) {
  return what + " '" + path + "'";
}

void check_stat(const struct stat &st, const std::string &path, const std::string &what,
                std::uint64_t max_bytes) {
  require(S_ISREG(st.st_mode), DP_ERR_IO,
          where(path, what) + ": is " + kind_of(st.st_mode) + ", not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  require(size <= max_bytes, DP_ERR_IO,
          where(path, what) + ": is " + std::to_string(size) + " bytes, more than the " +
              std::to_string(max_bytes) + "-byte limit of a " + what);
}

void stat_path(const std::string &path, const std::string &what, std::uint64_t max_bytes) {
  require(path.find('\0') == std::string::npos, DP_ERR_IO, what + ": the path contains a NUL byte");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    require(e != ENOENT && e != ENOTDIR, DP_ERR_IO, where(path, what) + ": file not found");
    throw Error(DP_ERR_IO, where(path, what) + ": " + std::strerror(e));
  }
  check_stat(st, path, what, max_bytes);
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd &) = delete;
  Fd &operator=(const Fd &) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

void require_input_file(const std::string &path, const std::string &what, std::uint64_t max_bytes) {
  stat_path(path, what, max_bytes);
  // Readable? Safe to open now: a regular file never blocks, O_NONBLOCK covers a swap.
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  require(fd.get() >= 0, DP_ERR_IO,
          where(path, what) + ": cannot be opened for reading: " + std::strerror(errno));
}

std::string read_input_file(const std::string &path, const std::string &what,
                            std::uint64_t max_bytes) {
  stat_path(path, what, max_bytes);
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  require(fd.get() >= 0, DP_ERR_IO,
          where(path, what) + ": cannot be opened for reading: " + std::strerror(errno));
  struct stat st {};
  require(::fstat(fd.get(), &st) == 0, DP_ERR_IO, where(path, what) + ": " + std::strerror(errno));
  check_stat(st, path, what, max_bytes);  // what was opened, not what was looked at
  std::string text;
  text.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      // The file may have grown since fstat: read on, up to the cap.
      if (text.size() >= max_bytes) {
        char probe;
        const ssize_t r = ::read(fd.get(), &probe, 1);
        require(r <= 0, DP_ERR_IO,
                where(path, what) + ": grew beyond the " + std::to_string(max_bytes) +
                    "-byte limit of a " + what + " while being read");
        break;
      }
      text.resize(std::min<std::uint64_t>(max_bytes, text.size() + 65536));
    }
    const ssize_t r = ::read(fd.get(), &text[got], text.size() - got);
    if (r < 0 && errno == EINTR) continue;
    require(r >= 0, DP_ERR_IO, where(path, what) + ": read error: " + std::strerror(errno));
    if (r == 0) break;
    got += static_cast<size_t>(r);
  }
  text.resize(got);
  return text;
}

}  // namespace dp
