// Input files (issue 16): only regular files are read, a FIFO without a writer never
// blocks, devices and directories are DP_ERR_IO naming the file, and the size cap is
// checked before reading.
#include "core/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace {

std::string temp_dir() {
  char tmpl[] = "/tmp/dp_input_file_XXXXXX";
  const char *d = mkdtemp(tmpl);
  return d ? d : "/tmp";
}

// The status and message of f(), which must throw dp::Error.
template <class F>
dp_status status_of(F f, std::string *message) {
  try {
    f();
  } catch (const dp::Error &e) {
    *message = e.what();
    return e.status();
  }
  return DP_OK;
}

TEST(InputFile, FifoWithoutWriterIsIoAtOnce) {
  const std::string dir = temp_dir(), fifo = dir + "/demo.csv";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::string msg;
  // No timing asserted: opening the FIFO for reading would block, and hang this test.
  EXPECT_EQ(status_of([&] { dp::read_input_file(fifo, "pose CSV", 1 << 20); }, &msg), DP_ERR_IO);
  EXPECT_NE(msg.find(fifo), std::string::npos) << msg;
  EXPECT_NE(msg.find("a FIFO, not a regular file"), std::string::npos) << msg;
  EXPECT_EQ(status_of([&] { dp::require_input_file(fifo, "mesh file", 1 << 20); }, &msg),
            DP_ERR_IO);
  EXPECT_NE(msg.find("a FIFO, not a regular file"), std::string::npos) << msg;
  unlink(fifo.c_str());
  rmdir(dir.c_str());
}

TEST(InputFile, DevicesAndDirectoriesAreIo) {
  std::string msg;
  EXPECT_EQ(status_of([&] { dp::read_input_file("/dev/zero", "scene file", 1 << 20); }, &msg),
            DP_ERR_IO);
  EXPECT_NE(msg.find("scene file '/dev/zero': is a character device"), std::string::npos) << msg;
  EXPECT_EQ(status_of([&] { dp::read_input_file("/tmp", "path file", 1 << 20); }, &msg), DP_ERR_IO);
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  EXPECT_EQ(
      status_of([&] { dp::read_input_file("/nonexistent/x.json", "path file", 1 << 20); }, &msg),
      DP_ERR_IO);
  EXPECT_NE(msg.find("file not found"), std::string::npos) << msg;
}

TEST(InputFile, SizeCapIsCheckedBeforeReading) {
  const std::string dir = temp_dir(), file = dir + "/big.csv";
  std::ofstream(file) << std::string(1000, 'a');
  std::string msg;
  EXPECT_EQ(status_of([&] { dp::read_input_file(file, "pose CSV", 999); }, &msg), DP_ERR_IO);
  EXPECT_NE(msg.find("1000 bytes, more than the 999-byte limit of a pose CSV"), std::string::npos)
      << msg;
  EXPECT_EQ(status_of([&] { dp::require_input_file(file, "pose CSV", 999); }, &msg), DP_ERR_IO);
  EXPECT_EQ(dp::read_input_file(file, "pose CSV", 1000), std::string(1000, 'a'));
  EXPECT_NO_THROW(dp::require_input_file(file, "pose CSV", 1000));
  unlink(file.c_str());
  rmdir(dir.c_str());
}

TEST(Excerpt, CutsAndEscapes) {
  EXPECT_EQ(dp::excerpt("short"), "short");
  EXPECT_EQ(dp::excerpt(std::string("a\0b\n", 4)), "a\\x00b\\x0a");
  EXPECT_EQ(dp::excerpt(std::string(100, 'x'), 4), "xxxx... (100 bytes)");
}

}  // namespace
