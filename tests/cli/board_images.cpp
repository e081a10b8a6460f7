// cli_board_images OUT_DIR: writes the rendered ChArUco views of the calibration tests
// (tests/unit/vision/board_frames.cpp: three cameras, a 5x7 board of 40 mm squares,
// DICT_6X6_250, 12 poses) as OUT_DIR/camera<i>/view_<f>.png, and the true intrinsics
// and poses (in camera 0's frame) as OUT_DIR/truth.json, for test_calibrate.py.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "board_frames.hpp"
#include "core/pose.hpp"

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const auto &b = dp::vision::test::board_frames();
  std::filesystem::create_directories(out);
  std::ofstream truth(out / "truth.json");
  truth.precision(17);
  truth << "{\"square_m\": " << b.spec.square << ", \"cameras\": [";
  for (size_t c = 0; c < b.cameras.size(); ++c) {
    const std::filesystem::path dir = out / ("camera" + std::to_string(c));
    std::filesystem::create_directories(dir);
    for (size_t f = 0; f < b.images[c].size(); ++f) {
      // Two digits, so that the folders' name order is the frame order.
      char name[32];
      std::snprintf(name, sizeof name, "view_%02zu.png", f);
      if (!cv::imwrite((dir / name).string(), b.images[c][f])) {
        std::fprintf(stderr, "cannot write %s\n", (dir / name).c_str());
        return 1;
      }
    }
    const cv::Matx33d &K = b.cameras[c].K;
    // The calibration's world is camera 0.
    double camera0_T_camera[7];
    dp::pose_to7(b.cameras[0].world_T_camera.inverse() * b.cameras[c].world_T_camera,
                 camera0_T_camera);
    truth << (c ? ", " : "") << "{\"width\": " << b.cameras[c].size.width
          << ", \"height\": " << b.cameras[c].size.height << ", \"fx\": " << K(0, 0)
          << ", \"fy\": " << K(1, 1) << ", \"cx\": " << K(0, 2) << ", \"cy\": " << K(1, 2)
          << ", \"camera0_T_camera\": [";
    for (int i = 0; i < 7; ++i) truth << (i ? ", " : "") << camera0_T_camera[i];
    truth << "]}";
  }
  truth << "]}\n";
  truth.close();
  if (!truth) {
    std::fprintf(stderr, "cannot write %s\n", (out / "truth.json").c_str());
    return 1;
  }
  std::printf("%s: %zu cameras x %zu views\n", out.c_str(), b.cameras.size(), b.images[0].size());
  return 0;
}
