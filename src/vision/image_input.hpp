// Images into the tracker: files, raw caller buffers (with stride), and colour
// conversion to the 8-bit grey that marker detection works on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "core/deadline.hpp"

namespace dp::vision {

enum class PixelFormat { gray8, bgr8, rgb8 };

// Reads an image file as 8-bit grey. Throws IO (missing, unreadable) or PARSE (a file
// that no OpenCV codec can decode).
cv::Mat load_gray_image(const std::string &path);

// Copies a caller's buffer (rows `stride` bytes apart) into an 8-bit grey image.
// Throws NULL_POINTER, OUT_OF_RANGE (zero or huge size, stride < row bytes), TIMEOUT /
// CANCELLED (limits, polled between bands of about 4 MB of the buffer; null: none).
cv::Mat gray_from_buffer(const uint8_t *data, int width, int height, size_t stride,
                         PixelFormat format, CallLimits *limits = nullptr);

// 8-bit grey from an 8-bit 1-, 3- (BGR) or 4-channel (BGRA) image; no copy for grey.
// Throws INVALID_ARGUMENT for other types.
cv::Mat to_gray(const cv::Mat &image, const std::string &what);

}  // namespace dp::vision
