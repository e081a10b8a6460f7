#include "vision/calibration.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <queue>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "vision/frame_source.hpp"

namespace dp::vision {

namespace {

struct CameraViews {
  std::vector<size_t> frames;            // frames whose view is used
  std::vector<Isometry> camera_T_board;  // per used frame, from cv::calibrateCamera
};

// Intrinsics of camera c from its usable views.
CameraCalibration calibrate_intrinsics(const std::vector<CharucoView> &views, cv::Size size,
                                       size_t c, const RigCalibrationOptions &o,
                                       CameraViews &used) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  size_t corners = 0, found = 0;
  for (size_t f = 0; f < views.size(); ++f) {
    if (!views[f].pixels.empty()) ++found;
    if (views[f].pixels.size() < o.min_corners) continue;
    object.emplace_back();
    image.emplace_back();
    for (size_t i = 0; i < views[f].pixels.size(); ++i) {
      const auto &p = views[f].object_points[i];
      object.back().emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                 static_cast<float>(p.z()));
      image.back().emplace_back(static_cast<float>(views[f].pixels[i].x()),
                                static_cast<float>(views[f].pixels[i].y()));
    }
    corners += views[f].pixels.size();
    used.frames.push_back(f);
  }
  require(used.frames.size() >= o.min_views, DP_ERR_TOO_FEW_POSES,
          "camera " + std::to_string(c) + ": the board was found in " + std::to_string(found) +
              " of " + std::to_string(views.size()) + " images, " +
              std::to_string(used.frames.size()) + " with at least " +
              std::to_string(o.min_corners) + " corners; its calibration needs at least " +
              std::to_string(o.min_views));
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  CameraCalibration out;
  try {
    out.intrinsic_rms_px = cv::calibrateCamera(
        object, image, size, K, dist, rvecs, tvecs, 0,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  } catch (const cv::Exception &e) {
    throw Error(DP_ERR_INVALID_ARGUMENT,
                "camera " + std::to_string(c) + ": OpenCV calibration failed: " + e.err);
  }
  out.camera.name = "camera " + std::to_string(c);
  out.camera.size = size;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) out.camera.K(r, k) = K.at<double>(r, k);
  out.camera.dist.assign(dist.ptr<double>(), dist.ptr<double>() + dist.total());
  out.views = used.frames.size();
  out.corners = corners;
  validate_camera(out.camera);  // a degenerate solve (NaN, fx <= 0) ends here
  for (size_t i = 0; i < rvecs.size(); ++i)
    used.camera_T_board.push_back(isometry_from_rvec_tvec(rvecs[i], tvecs[i]));
  return out;
}

}  // namespace

RigCalibration calibrate_rig(const std::vector<std::vector<CharucoView>> &views,
                             const std::vector<cv::Size> &sizes, const RigCalibrationOptions &o) {
  require(!views.empty() && views.size() == sizes.size(), DP_ERR_INVALID_ARGUMENT,
          "rig calibration needs views and an image size for every camera");
  require(o.min_corners >= 6 && o.min_views >= 2, DP_ERR_OUT_OF_RANGE,
          "rig calibration: min_corners must be >= 6 and min_views >= 2");
  const size_t n = views.size();
  RigCalibration rig;
  std::vector<CameraViews> used(n);
  for (size_t c = 0; c < n; ++c) {
    stop_if(o.limits, "calibrating the cameras' intrinsics");
    rig.cameras.push_back(calibrate_intrinsics(views[c], sizes[c], c, o, used[c]));
  }

  // camera_T_board of camera c in frame f, and its corner count; null if unused.
  auto pose_in = [&](size_t c, size_t f, size_t &corners) -> const Isometry * {
    const auto it = std::find(used[c].frames.begin(), used[c].frames.end(), f);
    if (it == used[c].frames.end()) return nullptr;
    corners = views[c][f].pixels.size();
    return &used[c].camera_T_board[static_cast<size_t>(it - used[c].frames.begin())];
  };

  // Seeds: a breadth-first walk from camera 0 over cameras that saw the board in the
  // same frame; each new camera from the shared frame with the most corners.
  std::vector<bool> placed(n, false);
  placed[0] = true;
  rig.cameras[0].camera.world_T_camera = Isometry::Identity();
  std::queue<size_t> todo;
  todo.push(0);
  while (!todo.empty()) {
    const size_t a = todo.front();
    todo.pop();
    for (size_t b = 0; b < n; ++b) {
      if (placed[b]) continue;
      size_t best = 0;
      Isometry a_T_b = Isometry::Identity();
      for (size_t f : used[b].frames) {
        size_t na = 0, nb = 0;
        const Isometry *pa = pose_in(a, f, na), *pb = pose_in(b, f, nb);
        if (!pa || std::min(na, nb) <= best) continue;
        best = std::min(na, nb);
        a_T_b = *pa * pb->inverse();
      }
      if (best == 0) continue;
      rig.cameras[b].camera.world_T_camera = rig.cameras[a].camera.world_T_camera * a_T_b;
      placed[b] = true;
      todo.push(b);
    }
  }
  for (size_t c = 0; c < n; ++c)
    require(placed[c], DP_ERR_INVALID_ARGUMENT,
            "camera " + std::to_string(c) +
                " never sees the board in the same frame as camera 0 or a camera "
                "linked to it: its pose in the rig cannot be found");

  // Board poses: every frame some camera used, seeded from its camera with most corners.
  std::vector<size_t> frames;
  for (const CameraViews &u : used) frames.insert(frames.end(), u.frames.begin(), u.frames.end());
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  std::vector<BoardObservation> obs;
  for (size_t k = 0; k < frames.size(); ++k) {
    size_t best = 0;
    Isometry seed = Isometry::Identity();
    for (size_t c = 0; c < n; ++c) {
      size_t corners = 0;
      const Isometry *p = pose_in(c, frames[k], corners);
      if (!p) continue;
      if (corners > best) best = corners, seed = rig.cameras[c].camera.world_T_camera * *p;
      const CharucoView &v = views[c][frames[k]];
      obs.push_back({c, k, v.object_points, v.pixels});
    }
    rig.board_frames.push_back(frames[k]);
    rig.world_T_boards.push_back(seed);
  }

  std::vector<Camera> cams;
  for (const CameraCalibration &cc : rig.cameras) cams.push_back(cc.camera);
  BundleOptions bundle = o.bundle;
  if (!bundle.limits) bundle.limits = o.limits;
  rig.bundle = adjust_rig(cams, rig.world_T_boards, obs, bundle);
  for (size_t c = 0; c < n; ++c) {
    rig.cameras[c].camera.world_T_camera = cams[c].world_T_camera;
    rig.cameras[c].rig_rms_px = rig.bundle.rms_px[c];
  }
  return rig;
}

RigCalibration calibrate_rig_folders(const std::vector<std::string> &folders,
                                     const RigCalibrationOptions &o,
                                     const std::function<void(long, long)> &progress) {
  require(!folders.empty(), DP_ERR_INVALID_ARGUMENT,
          "rig calibration needs at least one image folder");
  std::vector<std::unique_ptr<FrameSource>> sources;
  long total = 0, done = 0;
  for (const std::string &f : folders) {
    sources.push_back(open_image_folder(f, 1.0));
    total += sources.back()->count();
  }
  std::vector<std::vector<CharucoView>> views(folders.size());
  std::vector<cv::Size> sizes(folders.size());
  for (size_t c = 0; c < folders.size(); ++c) {
    cv::Mat gray;
    double t = 0;
    for (;;) {
      stop_if(o.limits, "reading the calibration images");
      if (!sources[c]->next(gray, t)) break;
      if (views[c].empty()) sizes[c] = gray.size();
      require(gray.size() == sizes[c], DP_ERR_INVALID_ARGUMENT,
              "camera " + std::to_string(c) + " ('" + folders[c] + "'): image " +
                  std::to_string(views[c].size()) + " is " + std::to_string(gray.cols) + "x" +
                  std::to_string(gray.rows) + ", the first one " + std::to_string(sizes[c].width) +
                  "x" + std::to_string(sizes[c].height));
      views[c].push_back(detect_charuco(gray, o.board, nullptr));
      if (progress) progress(++done, total);
    }
  }
  return calibrate_rig(views, sizes, o);
}

}  // namespace dp::vision
