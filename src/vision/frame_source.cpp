#include "vision/frame_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.hpp"
#include "vision/files.hpp"
#include "vision/image_input.hpp"
#include "vision/video_backend.hpp"

namespace dp::vision {

namespace {

bool is_image(const std::filesystem::path &p) {
  std::string ext = p.extension().string();
  for (char &c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char *e : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm"})
    if (ext == e) return true;
  return false;
}

class FolderSource : public FrameSource {
 public:
  FolderSource(const std::string &folder, double fps)
      : folder_(folder), fps_(fps), files_(image_files(folder)) {}
  bool next(cv::Mat &gray, double &t) override {
    if (index_ >= files_.size()) return false;
    gray = load_gray_image(files_[index_]);
    t = static_cast<double>(index_) / fps_;
    ++index_;
    return true;
  }
  long count() const override { return static_cast<long>(files_.size()); }
  std::string name() const override { return folder_; }

 private:
  std::string folder_;
  double fps_;
  std::vector<std::string> files_;
  size_t index_ = 0;
};

class VideoSource : public FrameSource {
 public:
  VideoSource(const std::string &path, double fps, bool container_times)
      : path_(path), fps_(fps), container_times_(container_times) {
    require_readable_file(path, "video", UINT64_MAX);  // streamed: no cap
    require(open_video_quietly(capture_, path), DP_ERR_PARSE,
            "video '" + path +
                "' cannot be opened by OpenCV's FFmpeg backend (not a video, or a codec it lacks)");
    count_ = static_cast<long>(capture_.get(cv::CAP_PROP_FRAME_COUNT));
    if (count_ <= 0) count_ = -1;
  }
  bool next(cv::Mat &gray, double &t) override {
    cv::Mat frame;
    if (!capture_.read(frame) || frame.empty()) return false;
    if (frame.channels() == 1)
      gray = frame;
    else
      cv::cvtColor(frame, gray, frame.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    if (container_times_) {
      // The presentation time of the frame just read.
      t = capture_.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
      require(std::isfinite(t) && (index_ == 0 || t > last_t_), DP_ERR_BAD_TIMESTAMPS,
              "video '" + path_ + "': frame " + std::to_string(index_) + " has container time " +
                  std::to_string(t) + " s, not after the previous frame's " +
                  std::to_string(last_t_) +
                  " s (give the camera a timestamps file or an fps instead)");
      last_t_ = t;
      ++index_;
    } else {
      t = static_cast<double>(index_++) / fps_;
    }
    return true;
  }
  long count() const override { return count_; }
  std::string name() const override { return path_; }

 private:
  std::string path_;
  double fps_;
  bool container_times_;
  double last_t_ = 0;
  cv::VideoCapture capture_;
  long count_ = -1;
  size_t index_ = 0;
};

}  // namespace

std::vector<std::string> image_files(const std::string &folder) {
  std::error_code ec;
  require(std::filesystem::is_directory(folder, ec), DP_ERR_IO,
          "image folder '" + folder + "' does not exist");
  std::vector<std::string> files;
  for (const auto &e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file() && is_image(e.path())) files.push_back(e.path().string());
  require(!ec, DP_ERR_IO, "cannot list image folder '" + folder + "': " + ec.message());
  require(!files.empty(), DP_ERR_INVALID_ARGUMENT,
          "image folder '" + folder + "' holds no image files");
  std::sort(files.begin(), files.end());
  return files;
}

std::unique_ptr<FrameSource> open_image_folder(const std::string &folder, double fps) {
  return std::make_unique<FolderSource>(folder, fps);
}

std::unique_ptr<FrameSource> open_video(const std::string &path, double fps, bool container_times) {
  return std::make_unique<VideoSource>(path, fps, container_times);
}

}  // namespace dp::vision
