// Overshoot of the time limit (issue 16): how long after its time_limit_s, or after
// should_stop first says stop, a call returns, on large input (10^6 poses, 2*10^5 joint
// waypoints, a 3*10^5-triangle mesh, robots with such link meshes, a robot motion sampled
// 3*10^5 times, a textured 1024 px image with 2*10^4 marker candidates, a rendered
// 3-camera ChArUco rig). Prints JSON: per case the limit, the status and the median and
// worst overshoot over the repetitions (target: 10 ms). On a loaded machine the
// wall-clock overshoot includes waiting for a core, so the cancelled cases also report
// cpu_overshoot: the calling thread's CPU time from its last should_stop call before the
// due time to the return, an upper bound of the work done past the due time (it counts
// the work since that call too, so a call that polls rarely cannot hide behind it).
// Marker detection and rig calibration under a limit run on a worker that the call
// stops waiting for; their cases also report background_ms, how long the abandoned
// worker ran on after the return. Calibration is measured at several due times spread over its
// phases. Uses the C API only, but for the count of worker threads (core/worker.hpp) and the tests'
// rendered ChArUco views. usage: bench_limits [repetitions >= 1]
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "board_frames.hpp"
#include "core/worker.hpp"
#include "demoplan.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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
  std::vector<double> background_ms;     // detection: the abandoned worker's run after the return
};

// Runs `call` (which returns its status) `reps` times; the overshoot is the time past
// limit_s at which it returned. With `workers`, also waits for the detection workers to
// end and records how long that took.
Case measure(const std::string &name, double limit_s, int reps,
             const std::function<dp_status()> &call, bool workers = false) {
  Case c{name, limit_s, {}, "", {}, {}};
  for (int r = 0; r < reps; ++r) {
    cpu_at_stop = -1;
    const Clock::time_point t0 = Clock::now();
    cancel_at =
        t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
    const dp_status s = call();
    c.overshoot_ms.push_back(1e3 * (seconds_since(t0) - limit_s));
    if (cpu_at_stop >= 0) c.cpu_overshoot_ms.push_back(1e3 * (thread_cpu_s() - cpu_at_stop));
    if (workers) {
      const Clock::time_point returned = Clock::now();
      dp::wait_for_workers();
      c.background_ms.push_back(1e3 * seconds_since(returned));
    }
    c.status = dp_status_string(s);
    c.status = c.status.substr(0, c.status.find(':'));
  }
  return c;
}

// dp_plan_robot's status, a trajectory's timeout or cancel outcome counted as that status.
dp_status plan_robot_status(const dp_robot *robot, const dp_scene *scene, const double *poses,
                            size_t n, const dp_robot_plan_def &def) {
  dp_trajectory *traj = nullptr;
  const dp_status s = dp_plan_robot(robot, scene, poses, n, &def, &traj);
  dp_robot_plan_report rep{};
  if (s == DP_OK) dp_trajectory_plan_report(traj, &rep);
  dp_trajectory_destroy(traj);
  if (s != DP_OK) return s;
  return rep.outcome == DP_ROBOT_PLAN_TIMEOUT     ? DP_ERR_TIMEOUT
         : rep.outcome == DP_ROBOT_PLAN_CANCELLED ? DP_ERR_CANCELLED
                                                  : s;
}

// A call that runs on a worker, stopped at 10, 40 and 70 % of one unlimited run of it, by
// its time limit and by should_stop: call(limit_s, should_stop) runs it once.
void add_stopped_at_fractions(std::vector<Case> &cases, const std::string &what, int reps,
                              const std::function<dp_status(double, dp_should_stop_fn)> &call) {
  const Clock::time_point t0 = Clock::now();
  const dp_status whole = call(DP_NO_TIME_LIMIT, nullptr);
  const double full_s = seconds_since(t0);
  std::fprintf(stderr, "%s without a limit: %s in %.0f ms\n", what.c_str(), dp_status_string(whole),
               1e3 * full_s);
  if (whole != DP_OK) return;
  for (double fraction : {0.1, 0.4, 0.7})
    for (bool cancel : {false, true}) {
      const double due = fraction * full_s;
      char name[200];
      std::snprintf(name, sizeof name, "%s, stopped at %.0f %% of its %.0f ms, %s", what.c_str(),
                    100 * fraction, 1e3 * full_s, cancel ? "cancelled" : "time limit");
      cases.push_back(measure(
          name, due, reps,
          [&] { return cancel ? call(DP_NO_TIME_LIMIT, cancel_when_due) : call(due, nullptr); },
          true));
    }
}

// A URDF of two links joined by a revolute joint, each with the collision mesh `mesh`.
void write_two_link_urdf(const char *path, const char *mesh) {
  FILE *f = std::fopen(path, "w");
  if (!f) return;
  std::fprintf(
      f,
      "<robot name=\"two\">\n"
      "  <link name=\"base\"><collision><geometry><mesh "
      "filename=\"%s\"/></geometry></collision></link>\n"
      "  <link name=\"tip\"><collision><origin xyz=\"0 0 500\"/><geometry><mesh filename=\"%s\"/>"
      "</geometry></collision></link>\n"
      "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"tip\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n"
      "</robot>\n",
      mesh, mesh);
  std::fclose(f);
}

// The 50-byte pixel pattern of issue 15's fuzz finding, rows side + 7 bytes apart: small
// squares everywhere (2*10^4 marker candidates at 1024 px; OpenCV's detectMarkers took
// 85 s on it).
std::vector<uint8_t> textured_squares(int side, size_t &stride) {
  static const uint8_t pattern[50] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x29, 0xff, 0xff, 0xff,
                                      0xff, 0xff, 0xff, 0xff, 0x69, 0x4d, 0x72, 0x97, 0xbc, 0x00,
                                      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                      0x00, 0x00, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73,
                                      0x73, 0x73, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xff};
  stride = static_cast<size_t>(side) + 7;
  std::vector<uint8_t> px(stride * static_cast<size_t>(side));
  for (size_t i = 0; i < px.size(); ++i) px[i] = pattern[i % 50];
  return px;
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
  // The files it writes (a grid mesh, a URDF, board images) go to a scratch folder,
  // not to wherever the bench was started (once, the repository's root).
  char scratch[] = "/tmp/demoplan_bench_limits.XXXXXX";
  if (!mkdtemp(scratch) || chdir(scratch) != 0) {
    std::perror("bench_limits: scratch folder");
    return 1;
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
        if (cancel)
          def.should_stop = cancel_when_due;
        else
          def.time_limit_s = limit;
        const std::string name = std::string("dp_demo_rank ") +
                                 (fit == DP_FIT_SPLINE ? "spline" : "polynomial") +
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
  if (dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene) ==
      DP_OK) {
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
        const std::string name = "dp_plan_object, 1e6 poses, max_candidates " +
                                 std::to_string(candidates) +
                                 (cancel ? ", cancelled" : ", time limit");
        cases.push_back(measure(name, 0.1, reps, [&] {
          dp_path *path = nullptr;
          const dp_status s = dp_plan_object(scene, demo, &def, &path);
          const int outcome = dp_path_status(path);
          dp_path_destroy(path);
          // The planner reports a stop as its outcome; map it to the status an
          // integrator compares against.
          if (s != DP_OK) return s;
          return outcome == DP_PLAN_TIMEOUT     ? DP_ERR_TIMEOUT
                 : outcome == DP_PLAN_CANCELLED ? DP_ERR_CANCELLED
                                                : s;
        }));
      }
    dp_scene_destroy(scene);
  }
  dp_demo_destroy(demo);

  write_grid_obj("bench_limits_grid.obj", 400);

  dp_robot_def rdef;
  dp_robot_def_init(&rdef);
  rdef.base_link = "base";
  rdef.tip_link = "tool0";
  dp_robot *robot = nullptr;
  if (dp_robot_load_urdf(DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf", &rdef, &robot) ==
      DP_OK) {
    const size_t m = 200000;
    std::vector<double> w(6 * m);
    for (size_t i = 0; i < m; ++i)
      for (int j = 0; j < 6; ++j)
        w[6 * i + j] = 0.5 * std::sin(0.001 * static_cast<double>(i) * (j + 1));
    const double acc[6] = {2, 2, 2, 4, 4, 4};
    for (bool cancel : {false, true}) {
      dp_timing_def def;
      dp_timing_def_init(&def);
      def.max_acceleration = acc;
      if (cancel)
        def.should_stop = cancel_when_due;
      else
        def.time_limit_s = 0.02;
      cases.push_back(measure(std::string("dp_robot_time_parameterize, 2e5 waypoints, ") +
                                  (cancel ? "cancelled" : "time limit"),
                              0.02, reps, [&] {
                                dp_trajectory *t = nullptr;
                                const dp_status s =
                                    dp_robot_time_parameterize(robot, w.data(), m, &def, &t);
                                dp_trajectory_destroy(t);
                                return s;
                              }));
    }
    dp_robot_destroy(robot);
  }

  for (bool cancel : {false, true}) {
    dp_mesh_load_def def;
    dp_mesh_load_def_init(&def);
    if (cancel)
      def.should_stop = cancel_when_due;
    else
      def.time_limit_s = 0.02;
    cases.push_back(measure(std::string("dp_mesh_load, 3.2e5-triangle OBJ (isolated), ") +
                                (cancel ? "cancelled" : "time limit"),
                            0.02, reps, [&] {
                              dp_mesh *mesh = nullptr;
                              const dp_status s =
                                  dp_mesh_load("bench_limits_grid.obj", &def, &mesh);
                              dp_mesh_destroy(mesh);
                              return s;
                            }));
  }

  // The robot's collision model at load: two links with the 3.2e5-triangle grid.
  write_two_link_urdf("bench_limits_grid_robot.urdf", "bench_limits_grid.obj");
  for (bool cancel : {false, true}) {
    dp_robot_def def;
    dp_robot_def_init(&def);
    def.tip_link = "tip";
    def.collision_at_load = 1;
    if (cancel)
      def.should_stop = cancel_when_due;
    else
      def.time_limit_s = 0.02;
    cases.push_back(measure(
        std::string("dp_robot_load_urdf, collision_at_load, two 3.2e5-triangle link meshes, ") +
            (cancel ? "cancelled" : "time limit"),
        0.02, reps, [&] {
          dp_robot *r = nullptr;
          const dp_status s = dp_robot_load_urdf("bench_limits_grid_robot.urdf", &def, &r);
          dp_robot_destroy(r);
          return s;
        }));
  }

  // dp_plan_robot: the Nextage-like robot carrying L between two poses of the L
  // insertion's path 1 s apart, sampled 3e5 times, so that the limit falls in the timing; then a
  // robot whose collision model (the grid meshes) is built by the call itself.
  {
    const char *rest_names[2] = {"LARM_JOINT1", "LARM_JOINT2"};
    const double rest_values[2] = {-0.01, -1.57};
    const double base[7] = {-0.45, 0.2, 0, 1, 0, 0, 0}, grasp[7] = {-0.046, 0, 0.15, 1, 0, 0, 0};
    dp_robot_def_init(&rdef);
    rdef.base_link = "WAIST";
    rdef.tip_link = "RARM_JOINT5_Link";
    rdef.rest_joint_names = rest_names;
    rdef.rest_joint_values = rest_values;
    rdef.rest_joint_count = 2;
    dp_robot *nextage = nullptr, *grid = nullptr;
    dp_scene *l_scene = nullptr;
    dp_demo *path = nullptr;
    double two[14];
    dp_robot_def gdef;
    dp_robot_def_init(&gdef);
    gdef.tip_link = "tip";
    if (dp_robot_load_urdf(DEMOPLAN_SOURCE_DIR "/examples/robots/nextage_like.urdf", &rdef,
                           &nextage) == DP_OK &&
        dp_robot_load_urdf("bench_limits_grid_robot.urdf", &gdef, &grid) == DP_OK &&
        dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &l_scene) ==
            DP_OK &&
        dp_demo_load_csv(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/true_path.csv", &path) ==
            DP_OK &&
        dp_demo_pose(path, 0, two, nullptr) == DP_OK &&
        dp_demo_pose(path, 30, two + 7, nullptr) == DP_OK) {
      dp_robot_plan_def def;
      dp_robot_plan_def_init(&def);
      std::copy(base, base + 7, def.world_T_base);
      std::copy(grasp, grasp + 7, def.object_T_tool);
      dp_trajectory *t = nullptr;
      double duration = 0;
      if (dp_plan_robot(nextage, l_scene, two, 2, &def, &t) == DP_OK)
        duration = dp_trajectory_duration(t);
      dp_trajectory_destroy(t);
      def.rate_hz = duration > 0 ? std::min(1e6, 3e5 / duration) : 1e6;
      for (bool cancel : {false, true}) {
        def.time_limit_s = cancel ? DP_NO_TIME_LIMIT : 0.02;
        def.should_stop = cancel ? cancel_when_due : nullptr;
        cases.push_back(measure(
            std::string("dp_plan_robot, 2 poses timed into 3e5 samples (stops in the timing), ") +
                (cancel ? "cancelled" : "time limit"),
            0.02, reps, [&] { return plan_robot_status(nextage, l_scene, two, 2, def); }));
      }
      dp_robot_plan_def_init(&def);
      const double above[7] = {0.05, 0, 0.05, 1, 0, 0, 0};
      for (bool cancel : {false, true}) {
        def.time_limit_s = cancel ? DP_NO_TIME_LIMIT : 0.02;
        def.should_stop = cancel ? cancel_when_due : nullptr;
        cases.push_back(measure(
            std::string("dp_plan_robot, first use builds two 3.2e5-triangle link meshes, ") +
                (cancel ? "cancelled" : "time limit"),
            0.02, reps, [&] { return plan_robot_status(grid, l_scene, above, 1, def); }));
      }
    }
    dp_demo_destroy(path);
    dp_scene_destroy(l_scene);
    dp_robot_destroy(grid);
    dp_robot_destroy(nextage);
  }

  // dp_detect_markers on the textured 1024 px image: OpenCV's search (edge and AprilTag
  // refinement), and the AprilTag library's (one call that cannot be cut: the worker runs
  // on after the return), stopped within its run.
  {
    size_t stride = 0;
    const std::vector<uint8_t> px = textured_squares(1024, stride);
    const dp_image im{px.data(), 1024, 1024, stride, DP_PIXEL_GRAY8};
    for (int32_t refinement : {DP_CORNERS_EDGES, DP_CORNERS_APRILTAG, -1})
      for (bool cancel : {false, true}) {
        dp_detect_def def;
        dp_detect_def_init(&def);
        def.dictionary = "DICT_APRILTAG_36h11";
        def.refinement = refinement < 0 ? DP_CORNERS_EDGES : refinement;
        def.detector = refinement < 0 ? DP_DETECTOR_APRILTAG : DP_DETECTOR_OPENCV;
        const double limit = refinement < 0 ? 0.005 : 0.02;
        if (cancel)
          def.should_stop = cancel_when_due;
        else
          def.time_limit_s = limit;
        const char *what = refinement < 0                   ? "AprilTag library, edges"
                           : refinement == DP_CORNERS_EDGES ? "OpenCV's search, edges"
                                                            : "OpenCV's search, apriltag";
        cases.push_back(measure(
            std::string("dp_detect_markers, textured 1024 px image, ") + what + ", " +
                (cancel ? "cancelled" : "time limit"),
            limit, reps,
            [&] {
              size_t n = 0;
              return dp_detect_markers(&im, &def, nullptr, 0, &n);
            },
            true));
      }
  }

  // dp_calibrate_rig on the tests' rendered rig (3 cameras x 12 ChArUco views, 800x600),
  // stopped at 10 %, 40 % and 70 % of its whole run: while reading the views, in the
  // intrinsic calibrations and in the bundle adjustment.
  {
    const auto &b = dp::vision::test::board_frames();
    std::vector<std::string> folders;
    for (size_t c = 0; c < b.images.size(); ++c) {
      folders.push_back("bench_limits_board" + std::to_string(c));
      mkdir(folders.back().c_str(), 0755);
      for (size_t f = 0; f < b.images[c].size(); ++f)
        cv::imwrite(folders.back() + "/view_" + std::to_string(10 + f) + ".png", b.images[c][f]);
    }
    std::vector<const char *> paths;
    for (const std::string &f : folders) paths.push_back(f.c_str());
    std::vector<dp_camera_calibration> out(paths.size());
    add_stopped_at_fractions(cases, "dp_calibrate_rig, 3 cameras x 12 views", reps,
                             [&](double limit_s, dp_should_stop_fn stop) {
                               dp_calibration_def def;
                               dp_calibration_def_init(&def);
                               def.time_limit_s = limit_s;
                               def.should_stop = stop;
                               return dp_calibrate_rig(paths.data(), paths.size(), &def, nullptr,
                                                       nullptr, nullptr, out.data());
                             });
  }

  // dp_capture of the shipped two-camera recording, stopped at 10 %, 40 % and 70 % of
  // its whole run (while decoding and searching its images).
  {
    const char *rig = DEMOPLAN_SOURCE_DIR "/examples/recordings/l_insertion/rig.json";
    const char *objects = DEMOPLAN_SOURCE_DIR "/examples/recordings/l_insertion/objects.json";
    add_stopped_at_fractions(
        cases, "dp_capture, 2 cameras", reps, [&](double limit_s, dp_should_stop_fn stop) {
          dp_tracker_def def;
          dp_tracker_def_init(&def);
          def.time_limit_s = limit_s;
          dp_tracker *t = nullptr;
          const dp_status st = dp_capture(rig, objects, &def, nullptr, stop, nullptr, &t);
          dp_tracker_destroy(t);
          return st;
        });
  }

  std::printf(
      "{\n  \"benchmark\": \"limits\",\n  \"repetitions\": %d,\n  \"target_overshoot_ms\": 10,\n  "
      "\"cases\": [\n",
      reps);
  for (size_t i = 0; i < cases.size(); ++i) {
    std::vector<double> v = cases[i].overshoot_ms;
    std::sort(v.begin(), v.end());
    std::string cpu;
    std::vector<double> u = cases[i].cpu_overshoot_ms;
    if (!u.empty()) {
      std::sort(u.begin(), u.end());
      char buf[128];
      std::snprintf(buf, sizeof buf,
                    ", \"median_cpu_overshoot_ms\": %.2f, \"max_cpu_overshoot_ms\": %.2f",
                    u[u.size() / 2], u.back());
      cpu = buf;
    }
    std::vector<double> w = cases[i].background_ms;
    if (!w.empty()) {
      std::sort(w.begin(), w.end());
      char buf[128];
      std::snprintf(buf, sizeof buf,
                    ", \"median_background_ms\": %.1f, \"max_background_ms\": %.1f",
                    w[w.size() / 2], w.back());
      cpu += buf;
    }
    std::printf(
        "    {\"call\": \"%s\", \"limit_ms\": %.0f, \"status\": \"%s\", \"median_overshoot_ms\": "
        "%.2f, "
        "\"max_overshoot_ms\": %.2f%s}%s\n",
        cases[i].name.c_str(), 1e3 * cases[i].limit_s, cases[i].status.c_str(), v[v.size() / 2],
        v.back(), cpu.c_str(), i + 1 < cases.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  std::error_code ignored;
  std::filesystem::remove_all(scratch, ignored);
  return 0;
}
