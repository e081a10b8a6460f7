// dp::rank_demo (Legendre/QR polynomial) against an independent numpy implementation
// (numpy.polyfit/polyder/polyval, tests/reference/numpy_rank.py): the same key-pose
// order on smooth, noisy, non-uniformly timed and z-dominated demonstrations.
//
// Without python3 + numpy the test skips, except under CI=true where it fails. The
// interpreter is the one CMake found, or $DEMOPLAN_PYTHON.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "demo/ranking.hpp"
#include "demo_data.hpp"

namespace {

const char *const coordinate_names[] = {"auto", "x", "y", "z", "roll", "pitch", "yaw", "angle"};

std::string quoted(const std::string &s) { return "'" + s + "'"; }

bool under_ci() {
  const char *ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// The interpreter CMake found; the environment variable DEMOPLAN_PYTHON overrides it.
std::string python() {
  const char *env = std::getenv("DEMOPLAN_PYTHON");
  return env && *env ? env : DEMOPLAN_PYTHON;
}

// Empty if python3 with numpy is usable, else why not.
std::string numpy_problem() {
  const std::string python = ::python();
  if (python.empty() || python.find("NOTFOUND") != std::string::npos)
    return "CMake found no python3 interpreter (Python3_EXECUTABLE)";
  const std::string cmd = quoted(python) + " -c 'import numpy' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return python + " cannot import numpy";
  return "";
}

#define REQUIRE_NUMPY()                                                               \
  do {                                                                                \
    const std::string why = numpy_problem();                                          \
    if (!why.empty()) {                                                               \
      if (under_ci()) FAIL() << why << " (CI=true: the numpy reference must run)";    \
      GTEST_SKIP() << why << "; install python3-numpy to compare with the reference"; \
    }                                                                                 \
  } while (0)

// The CSV the script reads: t,x,y,z,qw,qx,qy,qz with round-trip precision.
std::string write_csv(const dp::Demo &demo, const std::string &name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("demoplan_numpy_ref_" + std::to_string(getpid()) + "_" + name + ".csv");
  std::ofstream f(path);
  f.precision(17);
  f << "t,x,y,z,qw,qx,qy,qz\n";
  for (size_t i = 0; i < demo.size(); ++i) {
    f << demo.times[i];
    for (int k = 0; k < 7; ++k) f << ',' << demo.poses7[7 * i + k];
    f << '\n';
  }
  return path.string();
}

struct Reference {
  std::vector<size_t> order;
  std::vector<double> derivative;
};

Reference run_numpy(const std::string &csv, int coordinate, int degree, int derivative) {
  const std::string script = std::string(DEMOPLAN_SOURCE_DIR) + "/tests/reference/numpy_rank.py";
  const std::string cmd = quoted(python()) + " " + quoted(script) + " " + quoted(csv) +
                          " --coordinate " + coordinate_names[coordinate] + " --degree " +
                          std::to_string(degree) + " --derivative " + std::to_string(derivative);
  FILE *pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed: " + cmd);
  std::string out;
  char buf[4096];
  for (size_t got; (got = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, got);
  const int rc = pclose(pipe);
  if (rc != 0) throw std::runtime_error("'" + cmd + "' exited with " + std::to_string(rc));
  const auto j = nlohmann::json::parse(out);
  return Reference{j.at("order").get<std::vector<size_t>>(),
                   j.at("derivative").get<std::vector<double>>()};
}

struct Case {
  const char *name;
  dp::Demo demo;
  int coordinate;
  int degree;
};

// Two correct double-precision least-squares solvers agree here to ~1e-11 of the peak
// |D| (measured); kAgree allows 100x that. The data must keep consecutive |D| at least
// kGap apart (relative) so that the order cannot flip within that agreement.
constexpr double kAgree = 1e-9;
constexpr double kGap = 1e-7;

// Removes the CSV however compare() returns.
struct RemoveOnExit {
  std::string path;
  ~RemoveOnExit() { std::filesystem::remove(path); }
};

void compare(const Case &c) {
  const std::string csv = write_csv(c.demo, c.name);
  const RemoveOnExit cleanup{csv};
  for (int order : {1, 2}) {
    SCOPED_TRACE(std::string(c.name) + ", derivative " + std::to_string(order));
    dp_rank_def def;
    dp_rank_def_init(&def);
    def.fit = DP_FIT_POLYNOMIAL;
    def.coordinate = c.coordinate;
    def.degree = c.degree;
    def.derivative = order;
    const dp::Ranking ours = dp::rank_demo(c.demo, def);
    const Reference ref = run_numpy(csv, c.coordinate, c.degree, order);
    ASSERT_EQ(ref.order.size(), c.demo.size());
    ASSERT_EQ(ref.derivative.size(), c.demo.size());

    double peak = 0;
    for (const auto &k : ours.keyposes) peak = std::max(peak, std::abs(k.derivative));
    // Precondition on the test data: a well-defined order.
    double min_gap = peak;
    for (size_t i = 1; i < ours.keyposes.size(); ++i)
      min_gap = std::min(min_gap, std::abs(ours.keyposes[i - 1].derivative) -
                                      std::abs(ours.keyposes[i].derivative));
    ASSERT_GT(min_gap, kGap * peak) << "test data has a near-tie; change it";

    for (const auto &k : ours.keyposes)
      EXPECT_NEAR(k.derivative, ref.derivative[k.index], kAgree * peak) << "pose " << k.index;
    std::vector<size_t> mine;
    for (const auto &k : ours.keyposes) mine.push_back(k.index);
    EXPECT_EQ(mine, ref.order);
  }
}

TEST(NumpyReference, SmoothLInsertion) {
  REQUIRE_NUMPY();
  const auto t = dp_test::uniform_times(200);
  compare(
      {"smooth", dp_test::demo_from_profile(t, dp_test::l_insertion(t.back())), DP_COORD_PITCH, 7});
}

TEST(NumpyReference, NoisyLInsertion) {
  REQUIRE_NUMPY();
  // 2 mm and 0.02 rad of seeded Gaussian noise: the raw pitch steps are dominated by
  // noise, the fit is not.
  const auto t = dp_test::uniform_times(240);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back(), 0.002, 0.02, 42));
  compare({"noisy", demo, DP_COORD_PITCH, 9});
}

TEST(NumpyReference, NonUniformTimestamps) {
  REQUIRE_NUMPY();
  const auto t = dp_test::jittered_times(180, 77);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back(), 0.0005, 0.005, 7));
  compare({"jittered", demo, DP_COORD_PITCH, 8});
  compare({"jittered_x", demo, DP_COORD_X, 5});
}

TEST(NumpyReference, ZIsTheFastestCoordinate) {
  REQUIRE_NUMPY();
  const auto t = dp_test::uniform_times(150);
  const auto demo = dp_test::demo_from_profile(t, [&](double x, double c[6]) {
    const double u = x / t.back();
    c[0] = 0.03 * u, c[1] = 0.01 * u * u;
    c[2] = 0.05 * dp_test::sigmoid((0.58 - u) / 0.05) + 0.004 * u;
    c[3] = 0.01, c[4] = 0.15 * u, c[5] = -0.2;
  });
  dp_rank_def def;
  dp_rank_def_init(&def);
  ASSERT_EQ(dp::rank_demo(demo, def).coordinate, DP_COORD_Z);
  compare({"z", demo, DP_COORD_Z, 7});
}

}  // namespace
