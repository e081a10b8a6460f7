// The example recording of the L insertion (examples/scenes/l_insertion): the
// demonstration's poses of L relative to G, rendered by up to three cameras as a user's
// recording would look on disk, for `demoplan capture` and its tests.
//
// The scene's parts are too small to carry 30-50 mm markers, so, as in a real capture
// set-up, they carry marker fixtures: L a 40 mm cube on top of its leg (markers on four
// sides and the top), G a base plate it is fixed to (four markers) with a back board
// (two upright markers), so that no object's markers are all coplanar. G is drawn as its
// bounding box (its groove is hidden by L's fixture anyway), L as its foot and leg.
// Object frames are the scene's: G's frame is the scene frame, L's the object's, so the
// recovered fixed_T_moving = G_T_L is directly comparable with demo.csv.
#pragma once

#include <string>
#include <vector>

#include "vision/marker_objects.hpp"
#include "vision/render/renderer.hpp"

namespace dp::vision::render {

struct RecordingOptions {
  size_t every = 3;  // use every n-th pose of the demonstration (30 Hz / 3)
  cv::Size image{1280, 720};
  int supersampling = 2;
  double noise_sigma = 2.0;  // grey levels
  double blur_sigma_px = 0.7;
  uint64_t seed = 11;
  size_t cameras = 3;     // the first 1..3 of the rig's cameras
  int jpeg_quality = 95;  // 1..100
};

struct Recording {
  RecordingOptions options;
  std::vector<Camera> cameras;  // options.cameras (default three), about 0.5 m from G
  MarkerLayout layout;          // "L" (index 0), "G" (index 1); DICT_5X5_100
  std::vector<double> times;    // s, those of the demonstration's poses used
  std::vector<Isometry> G_T_L;  // ground truth = the demonstration's poses used
  Isometry world_T_G = Isometry::Identity();
  double fps = 10;  // frame rate of the recording (30 / every)

  std::vector<Plane> planes(size_t frame) const;
  RenderOptions render_options(size_t frame, size_t camera) const;

  std::vector<Plane> marker_planes;  // per layout marker (objects in order), at identity
  Plane table;
};

// The small recording of the capture checks (tests/unit/vision, tests/cli): every 24th
// pose (11 frames), 640x360, no supersampling; rendered in about a second.
RecordingOptions small_recording_options();

// The recording shipped in examples/recordings/l_insertion (`make demo`): every 3rd
// pose (10 Hz), two cameras at 640x360, JPEG quality 60: about 2.8 MB, small enough to
// commit.
RecordingOptions shipped_recording_options();

// From a demonstration CSV (L's poses in G's frame at 30 Hz, with times). Throws as
// load_pose_csv, OUT_OF_RANGE for options, TOO_FEW_POSES for fewer than 2 frames.
Recording l_insertion_recording(const std::string &demo_csv, const RecordingOptions &options = {});

// Writes the recording to `dir` (created): rig.json, objects.json, camera<i>.yml,
// camera<i>/frame_<n>.jpg and truth.csv (t, G_T_L). Throws IO.
void write_recording(const Recording &recording, const std::string &dir);

}  // namespace dp::vision::render
