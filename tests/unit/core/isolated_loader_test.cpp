// The isolated loader's supervisor (core/isolated_loader.hpp) against a helper that
// misbehaves on purpose (fake_loader.cpp): every crash, hang, limit and malformed reply
// is DP_ERR_PARSE naming the file and what happened, and this process carries on.
#include "core/isolated_loader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/sanitizers.hpp"

namespace {

// Generous: an ASan build of the helper takes over a second to start on a loaded machine.
const dp::LoaderLimits quick{20.0, 512ull << 20};

struct Outcome {
  dp_status status = DP_OK;
  std::string text;  // the payload, or the message
};

Outcome run(const std::string &kind, dp::LoaderLimits limits = quick) {
  Outcome o;
  try {
    o.text =
        dp::run_isolated(FAKE_LOADER, limits, kind, "/data/part.ply", {}, "mesh file 'part.ply'");
  } catch (const dp::Error &e) {
    o.status = e.status();
    o.text = e.what();
  }
  return o;
}

bool has(const std::string &text, const std::string &part) {
  return text.find(part) != std::string::npos;
}

TEST(IsolatedLoader, HandsBackThePayload) {
  const Outcome o = run("echo");
  EXPECT_EQ(o.status, DP_OK);
  EXPECT_EQ(o.text, "payload of /data/part.ply");
}

TEST(IsolatedLoader, HandsBackTheParsersOwnError) {
  const Outcome o = run("reject");
  EXPECT_EQ(o.status, DP_ERR_BAD_MESH);
  EXPECT_EQ(o.text, "/data/part.ply: rejected by the parser");
}

TEST(IsolatedLoader, AStatusNoFileCanHaveIsAParseError) {
  const Outcome o = run("odd_status");
  EXPECT_EQ(o.status, DP_ERR_PARSE);
  EXPECT_TRUE(has(o.text, "status -10")) << o.text;
}

TEST(IsolatedLoader, ACrashIsAParseErrorNamingTheSignal) {
  Outcome o = run("abort");
  EXPECT_EQ(o.status, DP_ERR_PARSE);
  EXPECT_TRUE(has(o.text, "mesh file 'part.ply': the loader crashed with SIGABRT")) << o.text;
  // ASan catches SIGSEGV itself and reports; its report is the helper's exit code.
  o = run("segv");
  EXPECT_EQ(o.status, DP_ERR_PARSE);
  EXPECT_TRUE(has(o.text, dp::built_with_asan
                              ? "mesh file 'part.ply': the loader was stopped by AddressSanitizer"
                              : "mesh file 'part.ply': the loader crashed with SIGSEGV"))
      << o.text;
}

TEST(IsolatedLoader, AHangIsKilledAtTheTimeLimit) {
  for (const char *kind : {"sleep", "spin", "close_and_sleep"}) {
    const Outcome o = run(kind, {0.3, 512ull << 20});
    EXPECT_EQ(o.status, DP_ERR_PARSE) << kind;
    EXPECT_TRUE(has(o.text, "mesh file 'part.ply': the loader was killed after 0.3 s")) << o.text;
  }
}

TEST(IsolatedLoader, RunningOutOfMemoryNamesTheLimit) {
  // Under ASan the limit is ASan's RSS limit (no address-space limit: its shadow memory).
  const Outcome o = run("alloc", {10.0, 256ull << 20});
  EXPECT_EQ(o.status, DP_ERR_PARSE);
  EXPECT_TRUE(has(
      o.text,
      dp::built_with_asan
          ? "stopped by AddressSanitizer (a crash, a memory error or its memory limit of 256 MiB)"
          : "the loader ran out of memory (limit 256 MiB"))
      << o.text;
}

TEST(IsolatedLoader, AMalformedReplyOrAnExitWithoutOneIsAParseError) {
  Outcome o = run("garbage");
  EXPECT_EQ(o.status, DP_ERR_PARSE);
  EXPECT_TRUE(has(o.text, "larger than it declared or allowed") || has(o.text, "malformed reply"))
      << o.text;
  o = run("exit7");
  EXPECT_EQ(o.status, DP_ERR_PARSE);
  EXPECT_TRUE(has(o.text, "the loader exited with status 7 without a reply")) << o.text;
}

TEST(IsolatedLoader, AMissingHelperIsAnIoError) {
  std::string msg;
  try {
    dp::run_isolated("/nonexistent/demoplan-mesh-loader", quick, "echo", "f", {}, "f");
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_IO);
    msg = e.what();
  }
  EXPECT_TRUE(has(msg, "cannot start the isolated loader '/nonexistent/demoplan-mesh-loader'"))
      << msg;
}

TEST(IsolatedLoader, SettingsComeFromTheEnvironment) {
  setenv("DEMOPLAN_ISOLATION", "off", 1);
  EXPECT_FALSE(dp::isolation_enabled());
  setenv("DEMOPLAN_ISOLATION", "1", 1);
  EXPECT_TRUE(dp::isolation_enabled());
  unsetenv("DEMOPLAN_ISOLATION");
  EXPECT_TRUE(dp::isolation_enabled());

  setenv("DEMOPLAN_LOADER_TIME_LIMIT_S", "2.5", 1);
  setenv("DEMOPLAN_LOADER_MEMORY_LIMIT_MB", "1024", 1);
  EXPECT_EQ(dp::loader_limits().time_s, 2.5);
  EXPECT_EQ(dp::loader_limits().memory_bytes, 1ull << 30);
  setenv("DEMOPLAN_LOADER_TIME_LIMIT_S", "soon", 1);
  try {
    dp::loader_limits();
    ADD_FAILURE() << "a malformed limit was accepted";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE);
    EXPECT_TRUE(has(e.what(), "DEMOPLAN_LOADER_TIME_LIMIT_S = 'soon'")) << e.what();
  }
  unsetenv("DEMOPLAN_LOADER_TIME_LIMIT_S");
  unsetenv("DEMOPLAN_LOADER_MEMORY_LIMIT_MB");
}

TEST(IsolatedLoader, HelpersAreFoundInTheFolderNamedByTheEnvironment) {
  setenv("DEMOPLAN_LOADER_DIR", "/nonexistent", 1);
  try {
    dp::find_loader(dp::mesh_loader);
    ADD_FAILURE() << "found a helper in /nonexistent";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_UNSUPPORTED);
    EXPECT_TRUE(has(e.what(), "/nonexistent/demoplan-mesh-loader")) << e.what();
    EXPECT_TRUE(has(e.what(), "DEMOPLAN_ISOLATION=off")) << e.what();
  }
  unsetenv("DEMOPLAN_LOADER_DIR");
  // The build tree's helpers, for this statically linked test program.
  EXPECT_TRUE(has(dp::find_loader(dp::mesh_loader), "demoplan-mesh-loader"));
}

}  // namespace
