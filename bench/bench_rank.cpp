// Key-pose ranking of a long demonstration: 100,000 poses of an L-insertion-like motion
// (1 kHz tracking for 100 s, with noise), ranked on pitch with the smoothing spline
// (CHOLMOD) and, as peers in the same run on the same data, with the degree-7 Legendre
// polynomial (QR) and with numpy.polyfit + polyder + polyval + argsort timed inside
// python (tests/reference/numpy_rank.py; skipped if python3/numpy is missing).
// Prints one JSON object: milliseconds per ranking (median of the repetitions) and the
// ratios. Usage: bench_rank [poses] [repetitions]
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "demo/ranking.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

double sigmoid(double u) { return 1.0 / (1.0 + std::exp(-u)); }

// Deterministic Gaussian (Box-Muller over mt19937_64, which the standard fully specifies).
struct Gaussian {
  std::mt19937_64 rng{20240607};
  double operator()(double sigma) {
    const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
};

// Tilt and slide, a sharp pitch rotation about the contact point, a push down in z;
// 0.5 mm and 5 mrad of tracking noise.
dp::Demo l_insertion(size_t n) {
  const double rate_hz = 1000.0, duration = static_cast<double>(n - 1) / rate_hz;
  Gaussian g;
  std::vector<double> poses(7 * n), times(n);
  for (size_t i = 0; i < n; ++i) {
    times[i] = static_cast<double>(i) / rate_hz;
    const double u = times[i] / duration;
    const double roll = 0.02 * u + g(0.005);
    const double pitch = 0.6 * (1.0 - sigmoid((u - 0.43) / 0.08)) + 0.05 * u * u + g(0.005);
    const double yaw = 0.3 + 0.01 * u + g(0.005);
    const Eigen::Quaterniond q(dp::rpy_to_matrix(roll, pitch, yaw));
    double *p = &poses[7 * i];
    p[0] = 0.08 * u + 0.01 * u * u + g(0.0005);
    p[1] = 0.004 * std::sin(1.3 * u) + g(0.0005);
    p[2] = 0.03 - 0.025 * sigmoid((u - 0.72) / 0.15) + g(0.0005);
    p[3] = q.w(), p[4] = q.x(), p[5] = q.y(), p[6] = q.z();
  }
  return dp::make_demo(poses.data(), times.data(), n);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Timing {
  double ms;      // median wall time of one run
  double faults;  // minor page faults per run (fresh memory; costly on some VMs)
};

// Runs fn `reps` times: median wall time and mean minor page faults per run.
template <class F>
Timing time_median(int reps, F &&fn) {
  std::vector<double> ms;
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    const auto stop = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  getrusage(RUSAGE_SELF, &after);
  return {median(ms), static_cast<double>(after.ru_minflt - before.ru_minflt) / reps};
}

// Times full rankings (coordinate series, fit, D_n, sort); `first` gets the best pose.
Timing time_rank(const dp::Demo &demo, const dp_rank_def &def, int reps, size_t *first) {
  return time_median(reps, [&] { *first = dp::rank_demo(demo, def).keyposes.front().index; });
}

// Runs the numpy reference with --repeat and returns its median ms, or a negative value
// with `why` set when python3/numpy is unavailable or the run fails.
double time_numpy(const dp::Demo &demo, int reps, size_t *first, std::string *why) {
  // $DEMOPLAN_PYTHON, else the first of python3 on PATH and the system one with numpy.
  const char *env = std::getenv("DEMOPLAN_PYTHON");
  std::vector<std::string> candidates{"python3", "/usr/bin/python3"};
  if (env && *env) candidates = {env};
  std::string python;
  for (const std::string &c : candidates) {
    if (std::system(("'" + c + "' -c 'import numpy' >/dev/null 2>&1").c_str()) == 0) {
      python = c;
      break;
    }
  }
  if (python.empty()) {
    *why = "no python3 with numpy (tried " + candidates.front() +
           (candidates.size() > 1 ? ", " + candidates.back() : std::string()) +
           "; set DEMOPLAN_PYTHON)";
    return -1;
  }
  const auto csv = std::filesystem::temp_directory_path() /
                   ("demoplan_bench_rank_" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream f(csv);
    f.precision(17);
    f << "t,x,y,z,qw,qx,qy,qz\n";
    for (size_t i = 0; i < demo.size(); ++i) {
      f << demo.times[i];
      for (int k = 0; k < 7; ++k) f << ',' << demo.poses7[7 * i + k];
      f << '\n';
    }
  }
  const std::string cmd =
      "'" + python + "' '" DEMOPLAN_SOURCE_DIR "/tests/reference/numpy_rank.py' '" + csv.string() +
      "' --coordinate pitch --degree 7 --derivative 1 --repeat " + std::to_string(reps);
  std::string out;
  if (FILE *pipe = popen(cmd.c_str(), "r")) {
    char buf[1 << 16];
    for (size_t got; (got = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, got);
    if (pclose(pipe) != 0) out.clear();
  }
  std::filesystem::remove(csv);
  // The JSON starts with "order": [first, ...] and ends with "ms_median": value}.
  const size_t order = out.find("\"order\": [");
  const size_t ms = out.rfind("\"ms_median\": ");
  if (order == std::string::npos || ms == std::string::npos) {
    *why = "numpy reference run failed: " + cmd;
    return -1;
  }
  *first = std::strtoull(out.c_str() + order + 10, nullptr, 10);
  return std::strtod(out.c_str() + ms + 13, nullptr);
}

}  // namespace

int main(int argc, char **argv) {
  const size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 15;
  if (n < 10 || reps < 1) {
    std::fprintf(stderr, "usage: bench_rank [poses >= 10] [repetitions >= 1]\n");
    return 2;
  }
  try {
    const dp::Demo demo = l_insertion(n);
    dp_rank_def def;
    dp_rank_def_init(&def);
    def.coordinate = DP_COORD_PITCH;
    def.derivative = 1;

    def.fit = DP_FIT_SPLINE;
    def.smoothing = 1e-3;
    size_t spline_first = 0, poly_first = 0, auto_first = 0, numpy_first = 0;
    const Timing spline = time_rank(demo, def, reps, &spline_first);
    def.fit = DP_FIT_POLYNOMIAL;
    def.degree = 7;
    const Timing poly = time_rank(demo, def, reps, &poly_first);
    def.coordinate = DP_COORD_AUTO;  // fits all six coordinates, then ranks
    const Timing autoc = time_rank(demo, def, reps, &auto_first);
    // The fits alone, on the same pitch series.
    const std::vector<double> pitch = dp::coordinate_series(demo, DP_COORD_PITCH);
    const Timing spline_fit =
        time_median(reps, [&] { dp::fit_smoothing_spline(demo.times, pitch, 1e-3); });
    const Timing poly_fit = time_median(reps, [&] { dp::fit_polynomial(demo.times, pitch, 7); });
    std::string why;
    const double numpy_ms = time_numpy(demo, reps, &numpy_first, &why);

    std::printf("{\n  \"benchmark\": \"rank\",\n  \"poses\": %zu,\n  \"repetitions\": %d,\n", n,
                reps);
    std::printf("  \"coordinate\": \"pitch\",\n  \"derivative\": 1,\n");
    std::printf("  \"spline_ms\": %.3f,\n  \"spline_smoothing\": 1e-3,\n", spline.ms);
    std::printf("  \"polynomial_ms\": %.3f,\n  \"polynomial_degree\": 7,\n", poly.ms);
    std::printf("  \"polynomial_auto_coordinate_ms\": %.3f,\n", autoc.ms);
    std::printf("  \"spline_fit_only_ms\": %.3f,\n  \"polynomial_fit_only_ms\": %.3f,\n",
                spline_fit.ms, poly_fit.ms);
    std::printf(
        "  \"page_faults_per_run\": {\"spline\": %.0f, \"polynomial\": %.0f, "
        "\"spline_fit_only\": %.0f},\n",
        spline.faults, poly.faults, spline_fit.faults);
    std::printf("  \"first_keypose\": {\"spline\": %zu, \"polynomial\": %zu", spline_first,
                poly_first);
    if (numpy_ms >= 0) std::printf(", \"numpy\": %zu", numpy_first);
    std::printf("},\n");
    std::printf("  \"ratio_polynomial_over_spline\": %.3f,\n", poly.ms / spline.ms);
    if (numpy_ms >= 0) {
      std::printf("  \"numpy_polyfit_ms\": %.3f,\n", numpy_ms);
      std::printf("  \"ratio_numpy_over_spline\": %.3f,\n", numpy_ms / spline.ms);
      std::printf("  \"ratio_numpy_over_polynomial\": %.3f\n}\n", numpy_ms / poly.ms);
    } else {
      std::printf("  \"numpy_polyfit_ms\": null,\n  \"numpy_skipped\": \"%s\"\n}\n", why.c_str());
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "bench_rank: %s\n", e.what());
    return 1;
  }
  return 0;
}
