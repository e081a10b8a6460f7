#include "vision/image_input.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "core/stop.hpp"
#include "vision/files.hpp"

namespace dp::vision {

cv::Mat load_gray_image(const std::string &path) {
  require_readable_file(path, "image", input_limit(DP_INPUT_IMAGE));
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception &e) {
    throw Error(DP_ERR_PARSE, "image '" + path + "' cannot be decoded: " + e.err);
  }
  require(!img.empty(), DP_ERR_PARSE,
          "image '" + path +
              "' cannot be decoded (corrupt, truncated or not an image format "
              "OpenCV reads)");
  return img;
}

cv::Mat gray_from_buffer(const uint8_t *data, int width, int height, size_t stride,
                         PixelFormat format, CallLimits *limits) {
  require(data != nullptr, DP_ERR_NULL_POINTER, "image data is NULL");
  require(width > 0 && height > 0 && width <= 65536 && height <= 65536, DP_ERR_OUT_OF_RANGE,
          "image size " + std::to_string(width) + "x" + std::to_string(height) +
              " is not 1..65536 on each side");
  const size_t channels = format == PixelFormat::gray8 ? 1 : 3;
  const size_t row = static_cast<size_t>(width) * channels;
  require(stride >= row, DP_ERR_OUT_OF_RANGE,
          "image stride " + std::to_string(stride) + " is less than a row (" + std::to_string(row) +
              " bytes)");
  const cv::Mat view(height, width, channels == 1 ? CV_8UC1 : CV_8UC3, const_cast<uint8_t *>(data),
                     stride);
  cv::Mat gray(height, width, CV_8UC1);
  // In bands of rows (each pixel on its own, so the bands give the whole image's result).
  const int band = static_cast<int>(std::max<size_t>(1, (size_t{4} << 20) / row));
  for (int r0 = 0; r0 < height; r0 += band) {
    stop_if(limits, "copying the image");
    const cv::Range rows(r0, std::min(height, r0 + band));
    cv::Mat out = gray.rowRange(rows);
    if (format == PixelFormat::gray8)
      view.rowRange(rows).copyTo(out);
    else
      cv::cvtColor(view.rowRange(rows), out,
                   format == PixelFormat::bgr8 ? cv::COLOR_BGR2GRAY : cv::COLOR_RGB2GRAY);
  }
  return gray;
}

cv::Mat to_gray(const cv::Mat &image, const std::string &what) {
  require(!image.empty(), DP_ERR_INVALID_ARGUMENT, what + " is empty");
  require(image.depth() == CV_8U, DP_ERR_INVALID_ARGUMENT, what + " must have 8-bit channels");
  if (image.channels() == 1) return image;
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else
    throw Error(DP_ERR_INVALID_ARGUMENT, what + " has " + std::to_string(image.channels()) +
                                             " channels; expected 1, 3 or 4");
  return gray;
}

}  // namespace dp::vision
