// A camera rig file for capture: per camera its calibration, its pose in the world and
// where its frames come from (an image folder or a video file).
//
//   {"units": "m",                                   optional: m, cm, mm (poses)
//    "cameras": [{"calibration": "cam0.yml",         relative to the rig file
//                 "world_T_camera": {"xyz": [...], "quat_wxyz": [...]},
//                 "images": "cam0/",                 a folder of images, or
//                 "video": "cam0.mp4",               a video file (cv::VideoCapture)
//                 "fps": 30,                         frame rate for the times (default 30)
//                 "timestamps": "cam0_times.txt"}]}  or per-frame times (timestamps.hpp),
//                 or {"from": "file_names", "unit": "ms"}  the images' names (file_name_times.hpp),
//                 or {"from": "video"}               the video container's times
#pragma once

#include <string>
#include <vector>

#include "vision/camera.hpp"

namespace dp::vision {

struct RigCamera {
  Camera camera;       // calibration + world_T_camera
  std::string images;  // folder, or "" when video
  std::string video;   // file, or ""
  double fps = 30.0;
  std::vector<double> timestamps;  // s, one per frame; empty: index / fps
  bool video_times = false;        // the video container's times instead
};

// Throws IO, PARSE (naming the field), UNKNOWN_NAME (units), and the calibration
// and timestamps loaders' errors (naming the camera).
std::vector<RigCamera> load_rig(const std::string &path);

}  // namespace dp::vision
