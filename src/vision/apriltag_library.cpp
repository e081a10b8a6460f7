#include "vision/apriltag_library.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "core/error.hpp"

namespace dp::vision {

namespace {

struct Family {
  const char *dictionary;  // vision/dictionary.hpp's canonical name
  apriltag_family_t *(*create)();
  int min_hamming;  // the family's minimum distance between codes
};

const Family kFamilies[] = {
    {"DICT_APRILTAG_16h5", tag16h5_create, 5},
    {"DICT_APRILTAG_25h9", tag25h9_create, 9},
    {"DICT_APRILTAG_36h10", tag36h10_create, 10},
    {"DICT_APRILTAG_36h11", tag36h11_create, 11},
};

const Family *family_of(const std::string &name) {
  for (const Family &f : kFamilies)
    if (name == f.dictionary) return &f;
  return nullptr;
}

// A detector with its family. The library keeps the family's decode table in the
// family and lets one detector own it; building it costs milliseconds (tens of MB for
// tag36h11), so detectors are kept for reuse, never freed: a worker abandoned at exit may
// still be inside one, and the memory goes with the process.
struct Detector {
  apriltag_family_t *family = nullptr;
  apriltag_detector_t *detector = nullptr;
};

struct Pool {
  std::mutex mutex;
  std::vector<Detector> idle;
};

Pool &pool_of(const Family &f) {
  static Pool *pools = new Pool[sizeof kFamilies / sizeof kFamilies[0]];
  return pools[&f - kFamilies];
}

Detector acquire(const Family &f) {
  Pool &p = pool_of(f);
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    if (!p.idle.empty()) {
      Detector d = p.idle.back();
      p.idle.pop_back();
      return d;
    }
  }
  Detector d;
  d.family = f.create();
  d.detector = apriltag_detector_create();
  if (!d.family || !d.detector)
    throw Error(DP_ERR_OUT_OF_MEMORY, "could not create an AprilTag detector");
  // As many bits corrected as OpenCV's default error correction rate (0.6) allows,
  // within the library's limit of 2: tag16h5 1, the others 2.
  const int bits = std::min(2, static_cast<int>(std::floor(0.6 * (f.min_hamming - 1) / 2)));
  apriltag_detector_add_family_bits(d.detector, d.family, bits);
  d.detector->nthreads = 1;  // the caller's thread only: deterministic, and workers stay ours
  d.detector->quad_sigma =
      0;  // no blur (with decimate 1 the library would blur the caller's image)
  return d;
}

void release(const Family &f, Detector d) {
  Pool &p = pool_of(f);
  std::lock_guard<std::mutex> lock(p.mutex);
  p.idle.push_back(d);
}

}  // namespace

bool apriltag_library_detects(const std::string &dictionary_name) {
  return family_of(dictionary_name) != nullptr;
}

std::vector<AprilTagDetection> detect_apriltags(const cv::Mat &gray,
                                                const std::string &dictionary_name,
                                                const AprilTagSettings &settings,
                                                const DetectionStop &stop) {
  require(gray.type() == CV_8UC1, DP_ERR_INVALID_ARGUMENT,
          "AprilTag detection needs an 8-bit single-channel image");
  const Family *f = family_of(dictionary_name);
  require(f != nullptr, DP_ERR_INVALID_ARGUMENT,
          "the AprilTag library has no family for '" + dictionary_name + "'");
  require(settings.decimate >= 1 && std::isfinite(settings.decimate), DP_ERR_OUT_OF_RANGE,
          "AprilTag decimation must be >= 1");
  if (stop && stop()) throw Error(DP_ERR_CANCELLED, "marker detection abandoned");
  std::vector<AprilTagDetection> out;
  if (gray.cols < 8 || gray.rows < 8) return out;  // no room for a tag's 6 x 6 cells at the least
  Detector d = acquire(*f);
  d.detector->quad_decimate = settings.decimate;
  d.detector->refine_edges = settings.refine_edges;
  // The library reads the pixels through its own struct (rows `step` bytes apart); with
  // quad_sigma 0 it writes nothing into them.
  image_u8_t im{gray.cols, gray.rows, static_cast<int32_t>(gray.step),
                const_cast<uint8_t *>(gray.ptr<uint8_t>())};
  zarray_t *found = apriltag_detector_detect(d.detector, &im);
  release(*f, d);
  if (!found)
    throw Error(DP_ERR_OUT_OF_MEMORY, "the AprilTag library could not allocate its detections");
  const std::unique_ptr<zarray_t, void (*)(zarray_t *)> guard(found, apriltag_detections_destroy);
  out.reserve(static_cast<size_t>(zarray_size(found)));
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t *det = nullptr;
    zarray_get(found, i, &det);
    AprilTagDetection a;
    a.id = det->id;
    a.hamming = det->hamming;
    a.decision_margin = det->decision_margin;
    // The library's corners wrap the other way round from OpenCV's, starting elsewhere:
    // OpenCV's corner k is the library's (5 - k) % 4. The library puts pixel centres at
    // x + 0.5 (OpenCV at integers): 0.5 px off in both axes.
    a.corners.resize(4);
    for (int k = 0; k < 4; ++k) {
      const double *p = det->p[(5 - k) % 4];
      a.corners[k] = cv::Point2f(static_cast<float>(p[0] - 0.5), static_cast<float>(p[1] - 0.5));
    }
    out.push_back(std::move(a));
  }
  if (stop && stop()) throw Error(DP_ERR_CANCELLED, "marker detection abandoned");
  return out;
}

}  // namespace dp::vision
