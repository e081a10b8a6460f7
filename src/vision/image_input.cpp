#include "vision/image_input.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/input_limits.hpp"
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
          "image '" + path + "' cannot be decoded (corrupt, truncated or not an image format "
          "OpenCV reads)");
  return img;
}

cv::Mat gray_from_buffer(const uint8_t *data, int width, int height, size_t stride,
                         PixelFormat format) {
  require(data != nullptr, DP_ERR_NULL_POINTER, "image data is NULL");
  require(width > 0 && height > 0 && width <= 65536 && height <= 65536, DP_ERR_OUT_OF_RANGE,
          "image size " + std::to_string(width) + "x" + std::to_string(height) +
              " is not 1..65536 on each side");
  const size_t channels = format == PixelFormat::gray8 ? 1 : 3;
  const size_t row = static_cast<size_t>(width) * channels;
  require(stride >= row, DP_ERR_OUT_OF_RANGE,
          "image stride " + std::to_string(stride) + " is less than a row (" + std::to_string(row) +
              " bytes)");
  const cv::Mat view(height, width, channels == 1 ? CV_8UC1 : CV_8UC3, const_cast<uint8_t *>(data), stride);
  cv::Mat gray;
  if (format == PixelFormat::gray8) view.copyTo(gray);
  else cv::cvtColor(view, gray, format == PixelFormat::bgr8 ? cv::COLOR_BGR2GRAY : cv::COLOR_RGB2GRAY);
  return gray;
}

cv::Mat to_gray(const cv::Mat &image, const std::string &what) {
  require(!image.empty(), DP_ERR_INVALID_ARGUMENT, what + " is empty");
  require(image.depth() == CV_8U, DP_ERR_INVALID_ARGUMENT, what + " must have 8-bit channels");
  if (image.channels() == 1) return image;
  cv::Mat gray;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4) cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else throw Error(DP_ERR_INVALID_ARGUMENT, what + " has " + std::to_string(image.channels()) +
                                                " channels; expected 1, 3 or 4");
  return gray;
}

}  // namespace dp::vision
