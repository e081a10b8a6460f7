// The body shared by the isolated loader's helpers (core/isolated_loader.hpp). Started
// by the library as `HELPER KIND FILE TIME_S MEMORY_BYTES ARGS...`, a helper limits its
// own resources, parses one file with the third-party parser and writes one reply frame
// to descriptor 3. Whatever the file does to the parser ends this process only.
#include "loader/loader_main.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "core/isolated_loader.hpp"
#include "core/sanitizers.hpp"

namespace {

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit l{soft, hard};
  setrlimit(resource, &l);
}

// CPU time one second above the caller's wall clock (a backstop should the caller die),
// no core files of hostile input, and the address space. ASan reserves terabytes of
// shadow memory at start, so under ASan an address-space limit would fail every
// allocation: there the caller sets ASan's RSS and allocation limits instead. TSan's
// shadow memory is as large, and TSan builds only run the thread tests: no limit there.
void apply_limits(double time_s, unsigned long long memory_bytes) {
  const auto cpu = static_cast<rlim_t>(std::ceil(time_s)) + 1;
  set_limit(RLIMIT_CPU, cpu, cpu + 1);
  set_limit(RLIMIT_CORE, 0, 0);
#if !defined(DP_ASAN) && !defined(DP_TSAN)
  set_limit(RLIMIT_AS, memory_bytes, memory_bytes);
#else
  (void)memory_bytes;
#endif
}

}  // namespace

int dp::loader_main(int argc, char **argv, const LoaderRun &run) {
  // Only the reply descriptor is ours; anything else the host leaked in is closed.
  close_range(dp::loader_reply_fd + 1, ~0u, 0);
  if (argc < 5) return 2;
  apply_limits(std::strtod(argv[3], nullptr), std::strtoull(argv[4], nullptr, 10));
  // Exit at once when memory runs out: parsers catch bad_alloc and report it as
  // something else, and unwinding may need memory too.
  std::set_new_handler([] { _exit(dp::loader_exit_out_of_memory); });
  // The caller's size caps (dp_set_input_limit), for the files a helper reads itself.
  if (const char *caps = std::getenv(dp::input_limits_variable)) dp::apply_input_limits(caps);
  dp_status status = DP_OK;
  std::string message, payload;
  try {
    payload = run(argv[1], argv[2], std::vector<std::string>(argv + 5, argv + argc));
  } catch (const dp::Error &e) {
    status = e.status();
    message = e.what();
  } catch (const std::bad_alloc &) {
    _exit(dp::loader_exit_out_of_memory);
  } catch (const std::exception &e) {
    status = DP_ERR_PARSE;
    message = std::string(argv[2]) + ": " + e.what();
  }
  // _exit: no static destructors or leak checks of a process that parsed hostile data.
  _exit(dp::write_loader_reply(status, message, payload) ? 0 : 4);
}
