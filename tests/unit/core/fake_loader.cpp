// A helper program for isolated_loader_test: the real helper body (loader_main, its
// limits and reply) with kinds that misbehave the ways a parser does on hostile input.
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/isolated_loader.hpp"
#include "loader/loader_main.hpp"

namespace {

volatile char sink;

std::string misbehave(const std::string &kind, const std::string &file) {
  if (kind == "echo") return "payload of " + file;
  if (kind == "reject") throw dp::Error(DP_ERR_BAD_MESH, file + ": rejected by the parser");
  if (kind == "odd_status") throw dp::Error(DP_ERR_INTERNAL, "not a file status");
  if (kind == "segv") raise(SIGSEGV);
  if (kind == "abort") abort();
  if (kind == "sleep" || kind == "close_and_sleep") {
    if (kind == "close_and_sleep") close(dp::loader_reply_fd);
    for (;;) pause();
  }
  if (kind == "spin")
    for (;;) sink = sink + 1;
  if (kind == "alloc") {
    // Touched chunks, so the address-space limit is what stops it; capped at 8 GiB so
    // a build without the limit (ASan) cannot take the machine's memory.
    std::vector<char *> keep;
    for (int i = 0; i < 128; ++i) {
      keep.push_back(new char[64 << 20]);
      std::memset(keep.back(), 1, 64 << 20);
    }
    return "allocated 8 GiB";
  }
  if (kind == "garbage") {
    const char junk[] = "not a frame at all, longer than a header";
    if (write(dp::loader_reply_fd, junk, sizeof junk)) _exit(0);
    _exit(0);
  }
  if (kind == "exit7") _exit(7);
  throw dp::Error(DP_ERR_INVALID_ARGUMENT, "unknown kind " + kind);
}

}  // namespace

int main(int argc, char **argv) {
  return dp::loader_main(argc, argv,
                         [](const std::string &kind, const std::string &file,
                            const std::vector<std::string> &) { return misbehave(kind, file); });
}
