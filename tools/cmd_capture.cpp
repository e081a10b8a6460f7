// `demoplan capture --rig RIG.json --objects OBJECTS.json --moving L --fixed G
//  --out DEMO.csv [--smooth SECONDS] [--gate PX] [--sync-tolerance S]
//  [--max-marker-distance M] [--time-limit S] [--json]`: a recording to a demonstration CSV that
//  `demoplan rank` reads, with per-frame quality columns (other readers ignore them).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli_util.hpp"

namespace {

struct CaptureOptions {
  std::string rig, objects, moving, fixed, out;
  double smooth = 0;
  double gate_px = 4.0, sync_tolerance_s = 0.008, max_marker_distance_m = 10.0;
  double time_limit_s = DP_NO_TIME_LIMIT;
  bool json = false;
};

// Library messages name dp_tracker_def's fields; the user gave these flags.
const cli::Renames flag_names = {{"def->moving", "--moving"},
                                 {"def->fixed", "--fixed"},
                                 {"def->reprojection_gate_px", "--gate"},
                                 {"reprojection_gate_px", "--gate"},
                                 {"def->sync_tolerance_s", "--sync-tolerance"},
                                 {"sync_tolerance_s", "--sync-tolerance"},
                                 {"def->max_marker_distance_m", "--max-marker-distance"},
                                 {"max_marker_distance_m", "--max-marker-distance"},
                                 {"def->time_limit_s", "--time-limit"}};

// The output's folder must exist and be writable before the capture runs for minutes.
void check_output(const std::string &out) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::path(out).has_parent_path() ? fs::path(out).parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw cli::CallError(DP_ERR_IO,
                         "--out '" + out + "': folder '" + dir.string() + "' does not exist");
  if (fs::is_directory(out, ec)) throw cli::CallError(DP_ERR_IO, "--out '" + out + "' is a folder");
  if (access(dir.c_str(), W_OK) != 0)
    throw cli::CallError(DP_ERR_IO,
                         "--out '" + out + "': folder '" + dir.string() + "' is not writable");
}

struct TrackerHandle {
  dp_tracker *t = nullptr;
  ~TrackerHandle() { dp_tracker_destroy(t); }
};
struct DemoHandle {
  dp_demo *d = nullptr;
  ~DemoHandle() { dp_demo_destroy(d); }
};

// A progress line on stderr, rewritten in place; only when stderr is a terminal (and
// not --json) or with --progress, so pipes get clean output.
void progress(int64_t done, int64_t total, void *user) {
  if (!*static_cast<bool *>(user) || done % 10 != 0) return;
  if (total > 0)
    std::fprintf(stderr, "\rcapture: frame %lld of %lld", static_cast<long long>(done),
                 static_cast<long long>(total));
  else
    std::fprintf(stderr, "\rcapture: frame %lld", static_cast<long long>(done));
  std::fflush(stderr);
}

// Per demonstration pose: the quality of both objects' poses in its frame.
struct Quality {
  int moving_cameras = 0, fixed_cameras = 0;
  double moving_rms = 0, fixed_rms = 0, confidence = 0;
};

std::vector<Quality> pose_quality(dp_tracker *t, const std::string &moving,
                                  const std::string &fixed) {
  size_t m = 0, f = 0;
  for (size_t i = 0; i < dp_tracker_object_count(t); ++i) {
    if (moving == dp_tracker_object_name(t, i)) m = i;
    if (fixed == dp_tracker_object_name(t, i)) f = i;
  }
  // The demonstration holds the frames where both were found, in frame order.
  std::vector<Quality> out;
  for (size_t k = 0; k < dp_tracker_frame_count(t); ++k) {
    dp_object_pose a, b;
    cli::check(dp_tracker_object_pose(t, k, m, nullptr, &a));
    cli::check(dp_tracker_object_pose(t, k, f, nullptr, &b));
    if (a.found && b.found)
      out.push_back(
          {a.cameras, b.cameras, a.rms_px, b.rms_px, std::min(a.confidence, b.confidence)});
  }
  return out;
}

void run_checked(const CaptureOptions &o);

void run(const CaptureOptions &o) {
  cli::user_terms(flag_names, [&] { run_checked(o); });
}

void run_checked(const CaptureOptions &o) {
  check_output(o.out);
  bool show = cli::progress_enabled();
  dp_tracker_def def;
  dp_tracker_def_init(&def);
  def.moving = o.moving.c_str();
  def.fixed = o.fixed.c_str();
  def.reprojection_gate_px = o.gate_px;
  def.sync_tolerance_s = o.sync_tolerance_s;
  def.max_marker_distance_m = o.max_marker_distance_m;
  def.time_limit_s = o.time_limit_s;
  TrackerHandle tracker;
  cli::check(
      dp_capture(o.rig.c_str(), o.objects.c_str(), &def, progress, nullptr, &show, &tracker.t));
  if (show) std::fprintf(stderr, "\n");
  DemoHandle demo;
  cli::check(dp_tracker_demo(tracker.t, o.moving.c_str(), o.fixed.c_str(), o.smooth, &demo.d));
  size_t n = 0;
  cli::check(dp_demo_poses(demo.d, nullptr, 0, &n));
  std::vector<double> poses(7 * n), times(n);
  cli::check(dp_demo_poses(demo.d, poses.data(), n, &n));
  cli::check(dp_demo_times(demo.d, times.data(), n, &n));
  const std::vector<Quality> quality = pose_quality(tracker.t, o.moving, o.fixed);
  if (quality.size() != n)
    throw cli::CallError(DP_ERR_INTERNAL, "capture: demonstration and frames disagree in count");
  {
    std::ofstream f(o.out);
    if (!f) throw cli::CallError(DP_ERR_IO, "cannot write '" + o.out + "'");
    f.precision(17);
    f << "t,x,y,z,qw,qx,qy,qz,moving_cameras,fixed_cameras,moving_rms_px,fixed_rms_px,confidence\n";
    for (size_t i = 0; i < n; ++i) {
      f << times[i];
      for (int k = 0; k < 7; ++k) f << ',' << poses[7 * i + k];
      const Quality &q = quality[i];
      f << ',' << q.moving_cameras << ',' << q.fixed_cameras << ',' << q.moving_rms << ','
        << q.fixed_rms << ',' << q.confidence << '\n';
    }
    if (!f) throw cli::CallError(DP_ERR_IO, "error while writing '" + o.out + "'");
  }

  const size_t frames = dp_tracker_frame_count(tracker.t),
               cameras = dp_tracker_camera_count(tracker.t);
  const size_t objects = dp_tracker_object_count(tracker.t);
  nlohmann::json per_object = nlohmann::json::array();
  for (size_t ob = 0; ob < objects; ++ob) {
    size_t found = 0;
    double rms = 0;
    for (size_t f = 0; f < frames; ++f) {
      dp_object_pose p;
      cli::check(dp_tracker_object_pose(tracker.t, f, ob, nullptr, &p));
      if (p.found) ++found, rms += p.rms_px;
    }
    std::vector<size_t> seen(cameras);
    for (size_t c = 0; c < cameras; ++c)
      cli::check(dp_tracker_sightings(tracker.t, c, ob, &seen[c]));
    per_object.push_back({{"name", dp_tracker_object_name(tracker.t, ob)},
                          {"frames_found", found},
                          {"mean_rms_px", found ? rms / static_cast<double>(found) : 0.0},
                          {"sightings_per_camera", seen}});
  }
  nlohmann::json per_camera = nlohmann::json::array();
  for (size_t c = 0; c < cameras; ++c) {
    dp_camera_report r;
    cli::check(dp_tracker_camera_report(tracker.t, c, &r));
    per_camera.push_back({{"images", r.images},
                          {"frames_without", r.frames_without},
                          {"compared", r.compared},
                          {"disagreed", r.disagreed},
                          {"lone", r.lone},
                          {"lone_rejected", r.lone_rejected},
                          {"implausible_markers", r.implausible_markers}});
  }
  if (o.json) {
    cli::print_json({{"out", o.out},
                     {"frames", frames},
                     {"cameras", cameras},
                     {"poses", n},
                     {"missing", frames - n},
                     {"moving", o.moving},
                     {"fixed", o.fixed},
                     {"objects", per_object},
                     {"camera_reports", per_camera}});
    return;
  }
  std::printf(
      "%zu frames from %zu cameras -> %zu poses of %s relative to %s in %s (%zu frames missing)\n",
      frames, cameras, n, o.moving.c_str(), o.fixed.c_str(), o.out.c_str(), frames - n);
  for (const auto &j : per_object) {
    std::printf("  %-12s found in %zu frames, mean RMS %.2f px, sightings per camera:",
                j["name"].get<std::string>().c_str(), j["frames_found"].get<size_t>(),
                j["mean_rms_px"].get<double>());
    for (size_t s : j["sightings_per_camera"]) std::printf(" %zu", s);
    std::printf("\n");
  }
  for (size_t c = 0; c < cameras; ++c) {
    const auto &r = per_camera[c];
    std::printf(
        "  camera %zu: %lld images, absent from %lld frames, dropped by the gate in %lld of %lld "
        "shared sightings\n",
        c, r["images"].get<long long>(), r["frames_without"].get<long long>(),
        r["disagreed"].get<long long>(), r["compared"].get<long long>());
  }
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<CaptureOptions>();
  auto *cmd = app.add_subcommand(
      "capture", "Track marker objects through a recording into a demonstration CSV");
  cmd->add_option("--rig", o->rig,
                  "Rig JSON: cameras (calibration, world_T_camera, images or video)")
      ->required();
  cmd->add_option("--objects", o->objects, "Marker objects JSON")->required();
  cmd->add_option("--moving", o->moving, "The moving object's name")->required();
  cmd->add_option("--fixed", o->fixed, "The fixed object's name")->required();
  cmd->add_option("--out", o->out, "Output pose CSV (t,x,y,z,qw,qx,qy,qz)")->required();
  cmd->add_option("--smooth", o->smooth, "Gaussian smoothing sigma in seconds (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--gate", o->gate_px,
                  "Consistency gate: a camera whose markers reproject worse than this (px) "
                  "at the fused pose is dropped for the frame")
      ->capture_default_str();
  cmd->add_option("--sync-tolerance", o->sync_tolerance_s,
                  "Images of different cameras this close (s) are one frame")
      ->capture_default_str();
  cmd->add_option("--max-marker-distance", o->max_marker_distance_m,
                  "Markers whose size puts them farther (m) from the camera are implausible")
      ->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s,
                  "Wall-clock limit of the capture (s; default: none)");
  cmd->add_flag("--json", o->json, "Machine-readable output");
  cmd->callback([o] { run(*o); });
});

}  // namespace
