// Overshoot of the time limit (issue 16): how long after its time_limit_s, or after
// should_stop first says stop, a call returns, on large input (10^6 poses, 2*10^5 joint
// waypoints, a 3*10^5-triangle mesh). Prints JSON: per case the limit, the status and the
// median and worst overshoot over the repetitions (target: 10 ms). On a loaded machine the
// wall-clock overshoot includes waiting for a core, so the cancelled cases also report
// cpu_overshoot: the calling thread's CPU time from its last should_stop call before the
// due time to the return, an upper bound of the work done past the due time (it counts
// the work since that call too, so a call that polls rarely cannot hide behind it).
// Uses the C API only.
// usage: bench_limits [repetitions >= 1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "demoplan.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Clock::time_point cancel_at;
double cpu_at_stop = -1;  // thread CPU time at the last should_stop call before cancel_at
int cancel_when_due(void *) {
  if (Clock::now() < cancel_at) {
    cpu_at_stop = thread_cpu_s();
    return 0;
  }
  return 1;
}

struct Case {
  std::string name;
  double limit_s;
  std::vector<double> overshoot_ms;
  std::string status;
  std::vector<double> cpu_overshoot_ms;  // cancelled cases only
};

// Runs `call` (which returns its status) `reps` times; the overshoot is the time past
// limit_s at which it returned.
Case measure(const std::string &name, double limit_s, int reps, const std::function<dp_status()> &call) {
  Case c{name, limit_s, {}, "", {}};
  for (int r = 0; r < reps; ++r) {
    cpu_at_stop = -1;
    const Clock::time_point t0 = Clock::now();
    cancel_at = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
    const dp_status s = call();
    c.overshoot_ms.push_back(1e3 * (seconds_since(t0) - limit_s));
    if (cpu_at_stop >= 0) c.cpu_overshoot_ms.push_back(1e3 * (thread_cpu_s() - cpu_at_stop));
    c.status = dp_status_string(s);
    c.status = c.status.substr(0, c.status.find(':'));
  }
  return c;
}

std::vector<double> demo_poses(size_t n) {
  std::vector<double> p(7 * n);
  for (size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    const double a = 0.6 * std::tanh(8 * (f - 0.5));  // a sharp turn about z mid-way
    double *q = &p[7 * i];
    q[0] = 0.044 + 0.02 * f;
    q[1] = 0;
    q[2] = 0.04 - 0.039 * f + 0.01 * std::sin(20 * f);
    q[3] = std::cos(a / 2);
    q[4] = 0;
    q[5] = 0;
    q[6] = std::sin(a / 2);
  }
  return p;
}

void write_grid_obj(const char *path, int side) {
  FILE *f = std::fopen(path, "w");
  if (!f) return;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) std::fprintf(f, "v %d %d %d\n", i, j, (i * j) % 7);
  for (int i = 0; i + 1 < side; ++i)
    for (int j = 0; j + 1 < side; ++j) {
      const int a = i * side + j + 1, b = a + 1, c = a + side, d = c + 1;
      std::fprintf(f, "f %d %d %d\nf %d %d %d\n", a, b, d, a, d, c);
    }
  std::fclose(f);
}

}  // namespace

int main(int argc, char **argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  if (reps < 1) {
    std::fprintf(stderr, "usage: bench_limits [repetitions >= 1]\n");
    return 2;
  }
  std::vector<Case> cases;
  const size_t n = 1000000;
  const std::vector<double> poses = demo_poses(n);
  dp_demo *demo = nullptr;
  if (dp_demo_from_poses(poses.data(), nullptr, n, &demo) != DP_OK) return 1;

  for (int fit : {DP_FIT_SPLINE, DP_FIT_POLYNOMIAL})
    for (double limit : {0.01, 0.05}) {
      for (bool cancel : {false, true}) {
        dp_rank_def def;
        dp_rank_def_init(&def);
        def.fit = fit;
        def.coordinate = DP_COORD_AUTO;
        if (cancel) def.should_stop = cancel_when_due;
        else def.time_limit_s = limit;
        const std::string name = std::string("dp_demo_rank ") + (fit == DP_FIT_SPLINE ? "spline" : "polynomial") +
                                 " auto, 1e6 poses, " + (cancel ? "cancelled" : "time limit");
        cases.push_back(measure(name, limit, reps, [&] {
          dp_ranking *r = nullptr;
          const dp_status s = dp_demo_rank(demo, &def, &r);
          dp_ranking_destroy(r);
          return s;
        }));
      }
    }

  dp_scene *scene = nullptr;
  if (dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene) == DP_OK) {
    for (uint32_t candidates : {10u, 0u})
      for (bool cancel : {false, true}) {
        dp_plan_def def;
        dp_plan_def_init(&def);
        def.max_candidates = candidates;
        if (cancel) {
          def.time_limit = INFINITY;
          def.should_stop = cancel_when_due;
        } else {
          def.time_limit = 0.1;
        }
        const std::string name = "dp_plan_object, 1e6 poses, max_candidates " + std::to_string(candidates) +
                                 (cancel ? ", cancelled" : ", time limit");
        cases.push_back(measure(name, 0.1, reps, [&] {
          dp_path *path = nullptr;
          const dp_status s = dp_plan_object(scene, demo, &def, &path);
          const int outcome = dp_path_status(path);
          dp_path_destroy(path);
          // The planner reports a stop as its outcome; map it to the status an
          // integrator compares against.
          if (s != DP_OK) return s;
          return outcome == DP_PLAN_TIMEOUT ? DP_ERR_TIMEOUT : outcome == DP_PLAN_CANCELLED ? DP_ERR_CANCELLED : s;
        }));
      }
    dp_scene_destroy(scene);
  }
  dp_demo_destroy(demo);

  dp_robot_def rdef;
  dp_robot_def_init(&rdef);
  rdef.base_link = "base";
  rdef.tip_link = "tool0";
  dp_robot *robot = nullptr;
  if (dp_robot_load_urdf(DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf", &rdef, &robot) == DP_OK) {
    const size_t m = 200000;
    std::vector<double> w(6 * m);
    for (size_t i = 0; i < m; ++i)
      for (int j = 0; j < 6; ++j) w[6 * i + j] = 0.5 * std::sin(0.001 * static_cast<double>(i) * (j + 1));
    const double acc[6] = {2, 2, 2, 4, 4, 4};
    for (bool cancel : {false, true}) {
      dp_timing_def def;
      dp_timing_def_init(&def);
      def.max_acceleration = acc;
      if (cancel) def.should_stop = cancel_when_due;
      else def.time_limit_s = 0.02;
      cases.push_back(measure(std::string("dp_robot_time_parameterize, 2e5 waypoints, ") +
                                  (cancel ? "cancelled" : "time limit"),
                              0.02, reps, [&] {
                                dp_trajectory *t = nullptr;
                                const dp_status s = dp_robot_time_parameterize(robot, w.data(), m, &def, &t);
                                dp_trajectory_destroy(t);
                                return s;
                              }));
    }
    dp_robot_destroy(robot);
  }

  write_grid_obj("bench_limits_grid.obj", 400);
  for (bool cancel : {false, true}) {
    dp_mesh_load_def def;
    dp_mesh_load_def_init(&def);
    if (cancel) def.should_stop = cancel_when_due;
    else def.time_limit_s = 0.02;
    cases.push_back(measure(std::string("dp_mesh_load, 3.2e5-triangle OBJ (isolated), ") +
                                (cancel ? "cancelled" : "time limit"),
                            0.02, reps, [&] {
                              dp_mesh *mesh = nullptr;
                              const dp_status s = dp_mesh_load("bench_limits_grid.obj", &def, &mesh);
                              dp_mesh_destroy(mesh);
                              return s;
                            }));
  }

  std::printf("{\n  \"benchmark\": \"limits\",\n  \"repetitions\": %d,\n  \"target_overshoot_ms\": 10,\n  \"cases\": [\n",
              reps);
  for (size_t i = 0; i < cases.size(); ++i) {
    std::vector<double> v = cases[i].overshoot_ms;
    std::sort(v.begin(), v.end());
    std::string cpu;
    std::vector<double> u = cases[i].cpu_overshoot_ms;
    if (!u.empty()) {
      std::sort(u.begin(), u.end());
      char buf[128];
      std::snprintf(buf, sizeof buf, ", \"median_cpu_overshoot_ms\": %.2f, \"max_cpu_overshoot_ms\": %.2f",
                    u[u.size() / 2], u.back());
      cpu = buf;
    }
    std::printf("    {\"call\": \"%s\", \"limit_ms\": %.0f, \"status\": \"%s\", \"median_overshoot_ms\": %.2f, "
                "\"max_overshoot_ms\": %.2f%s}%s\n",
                cases[i].name.c_str(), 1e3 * cases[i].limit_s, cases[i].status.c_str(), v[v.size() / 2], v.back(),
                cpu.c_str(), i + 1 < cases.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
