// Marker detection on a caller's raw image (dp_detect_markers). The first 6 bytes pick
// the width and height (1..256), the pixel format, the dictionary, the refinement and
// the detector; the rest are the pixels, repeated to fill the image.
#include <vector>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 7) return 0;
  static const char *const dictionaries[] = {
      "DICT_6X6_250",       "DICT_5X5_100",        "DICT_4X4_50", "DICT_APRILTAG_36h11",
      "DICT_APRILTAG_16h5", "DICT_ARUCO_ORIGINAL", "tag25h9",     "DICT_7X7_1000"};
  dp_image image;
  image.width = 1 + data[0];
  image.height = 1 + data[1];
  image.format = 1 + data[2] % 3;  // DP_PIXEL_GRAY8, _BGR8, _RGB8
  const size_t channels = image.format == DP_PIXEL_GRAY8 ? 1 : 3;
  image.stride = image.width * channels + data[3] % 4;  // padded rows too
  dp_detect_def def;
  dp_detect_def_init(&def);
  def.dictionary = dictionaries[data[4] % 8];
  def.refinement = data[5] % 5;      // DP_CORNERS_*
  def.detector = (data[5] / 5) % 3;  // DP_DETECTOR_*
  const uint8_t *pixels = data + 6;
  const size_t n_pixels = size - 6;
  std::vector<uint8_t> buffer(image.stride * image.height);
  for (size_t i = 0; i < buffer.size(); ++i) buffer[i] = pixels[i % n_pixels];
  image.data = buffer.data();
  dp_marker markers[64];
  size_t count = 0;
  const dp_status s = dp_detect_markers(&image, &def, markers, 64, &count);
  // APRILTAG with another dictionary, or with OpenCV's refinements, is documented as refused.
  fuzz::require_expected(s, "dp_detect_markers");
  if (s == DP_OK)
    for (size_t i = 0; i < count; ++i)
      for (int k = 0; k < 4; ++k) {
        // Refined corners may sit a little past the border; never far from the image.
        const double x = markers[i].corners[2 * k], y = markers[i].corners[2 * k + 1];
        fuzz::require(x > -5 && x < image.width + 5 && y > -5 && y < image.height + 5,
                      "a corner far outside the image");
      }
  return 0;
}
