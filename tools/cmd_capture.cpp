// `demoplan capture --rig RIG.json --objects OBJECTS.json --moving L --fixed G
//  --out DEMO.csv [--smooth SECONDS] [--json]`: a recording to a demonstration CSV that
//  `demoplan rank` reads.
#include <cstdio>
#include <fstream>
#include <memory>

#include "cli_util.hpp"

namespace {

struct CaptureOptions {
  std::string rig, objects, moving, fixed, out;
  double smooth = 0;
  bool json = false;
};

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
  if (total > 0) std::fprintf(stderr, "\rcapture: frame %lld of %lld", static_cast<long long>(done), static_cast<long long>(total));
  else std::fprintf(stderr, "\rcapture: frame %lld", static_cast<long long>(done));
  std::fflush(stderr);
}

void run(const CaptureOptions &o) {
  bool show = cli::progress_enabled();
  TrackerHandle tracker;
  cli::check(dp_capture(o.rig.c_str(), o.objects.c_str(), nullptr, progress, nullptr, &show, &tracker.t));
  if (show) std::fprintf(stderr, "\n");
  DemoHandle demo;
  cli::check(dp_tracker_demo(tracker.t, o.moving.c_str(), o.fixed.c_str(), o.smooth, &demo.d));
  size_t n = 0;
  cli::check(dp_demo_poses(demo.d, nullptr, 0, &n));
  std::vector<double> poses(7 * n), times(n);
  cli::check(dp_demo_poses(demo.d, poses.data(), n, &n));
  cli::check(dp_demo_times(demo.d, times.data(), n, &n));
  {
    std::ofstream f(o.out);
    if (!f) throw cli::CallError(DP_ERR_IO, "cannot write '" + o.out + "'");
    f.precision(17);
    f << "t,x,y,z,qw,qx,qy,qz\n";
    for (size_t i = 0; i < n; ++i) {
      f << times[i];
      for (int k = 0; k < 7; ++k) f << ',' << poses[7 * i + k];
      f << '\n';
    }
    if (!f) throw cli::CallError(DP_ERR_IO, "error while writing '" + o.out + "'");
  }

  const size_t frames = dp_tracker_frame_count(tracker.t), cameras = dp_tracker_camera_count(tracker.t);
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
    for (size_t c = 0; c < cameras; ++c) cli::check(dp_tracker_sightings(tracker.t, c, ob, &seen[c]));
    per_object.push_back({{"name", dp_tracker_object_name(tracker.t, ob)}, {"frames_found", found},
                          {"mean_rms_px", found ? rms / static_cast<double>(found) : 0.0}, {"sightings_per_camera", seen}});
  }
  if (o.json) {
    cli::print_json({{"out", o.out}, {"frames", frames}, {"cameras", cameras}, {"poses", n},
                     {"missing", frames - n}, {"moving", o.moving}, {"fixed", o.fixed}, {"objects", per_object}});
    return;
  }
  std::printf("%zu frames from %zu cameras -> %zu poses of %s relative to %s in %s (%zu frames missing)\n", frames,
              cameras, n, o.moving.c_str(), o.fixed.c_str(), o.out.c_str(), frames - n);
  for (const auto &j : per_object) {
    std::printf("  %-12s found in %zu frames, mean RMS %.2f px, sightings per camera:", j["name"].get<std::string>().c_str(),
                j["frames_found"].get<size_t>(), j["mean_rms_px"].get<double>());
    for (size_t s : j["sightings_per_camera"]) std::printf(" %zu", s);
    std::printf("\n");
  }
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<CaptureOptions>();
  auto *cmd = app.add_subcommand("capture", "Track marker objects through a recording into a demonstration CSV");
  cmd->add_option("--rig", o->rig, "Rig JSON: cameras (calibration, world_T_camera, images or video)")->required();
  cmd->add_option("--objects", o->objects, "Marker objects JSON")->required();
  cmd->add_option("--moving", o->moving, "The moving object's name")->required();
  cmd->add_option("--fixed", o->fixed, "The fixed object's name")->required();
  cmd->add_option("--out", o->out, "Output pose CSV (t,x,y,z,qw,qx,qy,qz)")->required();
  cmd->add_option("--smooth", o->smooth, "Gaussian smoothing sigma in seconds (0: none)")->capture_default_str();
  cmd->add_flag("--json", o->json, "Machine-readable output");
  cmd->callback([o] { run(*o); });
});

}  // namespace
