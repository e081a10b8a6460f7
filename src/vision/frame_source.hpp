// Frames of one camera from an image folder (files in name order) or a video file.
// Times are index / fps (so several cameras recorded at the same rate line up) or, for a
// video, the container's.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace dp::vision {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame as 8-bit grey and its time (s); false at the end. Throws IO/PARSE
  // for a file that cannot be read (naming it).
  virtual bool next(cv::Mat &gray, double &t) = 0;
  // Frames in the source, or -1 when unknown (some video containers).
  virtual long count() const = 0;
  virtual std::string name() const = 0;
};

// The image files (png, jpg, jpeg, bmp, tif, tiff, pgm, ppm; case-insensitive) of a
// folder in name order. Throws IO (missing folder) or INVALID_ARGUMENT (no image in it).
std::vector<std::string> image_files(const std::string &folder);

// The frames of image_files(folder), timed index / fps.
std::unique_ptr<FrameSource> open_image_folder(const std::string &folder, double fps);

// A video file, timed index / fps or, with container_times, by the container's
// presentation time of each frame (which must increase: BAD_TIMESTAMPS otherwise). Throws
// IO (missing) or PARSE (no codec can open it).
std::unique_ptr<FrameSource> open_video(const std::string &path, double fps,
                                        bool container_times = false);

}  // namespace dp::vision
