#include "vision/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "vision/marker_objects.hpp"

namespace dp::vision::render {

namespace {

constexpr int kTile = 16;

// A plane expressed in the camera frame, ready for ray tests.
struct CameraPlane {
  Eigen::Vector3d origin, ex, ey, n;
  double d = 0, half_w = 0, half_h = 0;
  double x0 = -HUGE_VAL, x1 = HUGE_VAL, y0 = -HUGE_VAL, y1 = HUGE_VAL;  // normalised bounds
  const Plane *plane = nullptr;
};

CameraPlane to_camera(const Plane &p, const Isometry &camera_T_world) {
  CameraPlane c;
  const Isometry T = camera_T_world * p.world_T_plane;
  c.origin = T.translation();
  c.ex = T.linear().col(0);
  c.ey = T.linear().col(1);
  c.n = T.linear().col(2);
  c.d = c.n.dot(c.origin);
  c.half_w = 0.5 * p.width;
  c.half_h = 0.5 * p.height;
  c.plane = &p;
  bool all_front = true;
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Eigen::Vector3d q = c.origin + sx * c.half_w * c.ex + sy * c.half_h * c.ey;
      if (q.z() <= 1e-6)
        all_front = false;
      else {
        x0 = std::min(x0, q.x() / q.z()), x1 = std::max(x1, q.x() / q.z());
        y0 = std::min(y0, q.y() / q.z()), y1 = std::max(y1, q.y() / q.z());
      }
    }
  // A plane crossing the camera's z = 0 plane has unbounded projection: test every tile.
  if (all_front) c.x0 = x0, c.x1 = x1, c.y0 = y0, c.y1 = y1;
  return c;
}

float sample(const Plane &p, double lx, double ly, bool front) {
  if (!front) return p.back_albedo;
  if (p.texture.empty()) return p.albedo;
  const cv::Mat &t = p.texture;
  const double tx = std::clamp((lx / p.width + 0.5) * t.cols - 0.5, 0.0, t.cols - 1.0);
  const double ty = std::clamp((0.5 - ly / p.height) * t.rows - 0.5, 0.0, t.rows - 1.0);
  const int x = std::min(static_cast<int>(tx), t.cols - 1),
            y = std::min(static_cast<int>(ty), t.rows - 1);
  const int x1 = std::min(x + 1, t.cols - 1), y1 = std::min(y + 1, t.rows - 1);
  const double fx = tx - x, fy = ty - y;
  const float *r0 = t.ptr<float>(y), *r1 = t.ptr<float>(y1);
  return static_cast<float>((1 - fy) * ((1 - fx) * r0[x] + fx * r0[x1]) +
                            fy * ((1 - fx) * r1[x] + fx * r1[x1]));
}

}  // namespace

Renderer::Renderer(const Camera &camera) : camera_(camera) {
  validate_camera(camera_);
  const int w = camera_.size.width, h = camera_.size.height;
  // Undistorting every pixel costs seconds at 1080p; the inverse lens map is smooth, so
  // it is undistorted on a 4 px grid and interpolated with Catmull-Rom splines, exact
  // for quadratics (error < 0.001 px here). Not cv::remap's INTER_CUBIC: its Keys
  // kernel (a = -0.75) is off by up to 0.375 px even on a linear map.
  constexpr int step = 4;
  const int gw = w / step + 4, gh = h / step + 4;  // one extra node before, two after
  std::vector<Eigen::Vector2d> nodes;
  nodes.reserve(static_cast<size_t>(gw) * gh);
  for (int j = 0; j < gh; ++j)
    for (int i = 0; i < gw; ++i) nodes.emplace_back((i - 1) * step, (j - 1) * step);
  const std::vector<Eigen::Vector2d> n = undistort(camera_, nodes);
  auto node = [&](int i, int j) -> const Eigen::Vector2d & {
    return n[static_cast<size_t>(j) * gw + i];
  };
  std::array<std::array<double, 4>, step> weights;
  for (int k = 0; k < step; ++k) {
    const double t = static_cast<double>(k) / step, t2 = t * t, t3 = t2 * t;
    weights[k] = {0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2),
                  0.5 * (-3 * t3 + 4 * t2 + t), 0.5 * (t3 - t2)};
  }
  rays_.create(h, w, CV_64FC2);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = u / step + 1, j = v / step + 1;  // node at or left of / above the pixel
      const auto &wu = weights[u % step], &wv = weights[v % step];
      Eigen::Vector2d r = Eigen::Vector2d::Zero();
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) r += wv[b] * wu[a] * node(i - 1 + a, j - 1 + b);
      rays_.at<cv::Vec2d>(v, u) = {r.x(), r.y()};
    }
}

cv::Mat Renderer::render(const std::vector<Plane> &planes, const RenderOptions &o) const {
  require(o.supersampling >= 1 && o.supersampling <= 8, DP_ERR_OUT_OF_RANGE,
          "supersampling must be 1..8");
  const int w = camera_.size.width, h = camera_.size.height, ss = o.supersampling;
  const Isometry camera_T_world = camera_.world_T_camera.inverse();
  std::vector<CameraPlane> cp;
  for (const Plane &p : planes) cp.push_back(to_camera(p, camera_T_world));

  // Planes that may appear in each tile, from the normalised bounds of its rays.
  const int tiles_x = (w + kTile - 1) / kTile, tiles_y = (h + kTile - 1) / kTile;
  std::vector<std::vector<int>> tile_planes(static_cast<size_t>(tiles_x) * tiles_y);
  cv::parallel_for_(cv::Range(0, tiles_y), [&](const cv::Range &range) {
    for (int ty = range.start; ty < range.end; ++ty)
      for (int tx = 0; tx < tiles_x; ++tx) {
        double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
        // One pixel wider than the tile: subsamples reach half a pixel out.
        for (int v = std::max(0, ty * kTile - 1); v < std::min(h, ty * kTile + kTile + 1); ++v)
          for (int u = std::max(0, tx * kTile - 1); u < std::min(w, tx * kTile + kTile + 1); ++u) {
            const cv::Vec2d r = rays_.at<cv::Vec2d>(v, u);
            x0 = std::min(x0, r[0]), x1 = std::max(x1, r[0]);
            y0 = std::min(y0, r[1]), y1 = std::max(y1, r[1]);
          }
        auto &list = tile_planes[static_cast<size_t>(ty) * tiles_x + tx];
        for (size_t i = 0; i < cp.size(); ++i)
          if (cp[i].x1 >= x0 && cp[i].x0 <= x1 && cp[i].y1 >= y0 && cp[i].y0 <= y1)
            list.push_back(static_cast<int>(i));
      }
  });

  // Nearest plane along a ray; returns its value and index (-1: background).
  auto cast = [&](double x, double y, const std::vector<int> &list, int &hit) {
    const Eigen::Vector3d ray(x, y, 1.0);
    double best_t = HUGE_VAL;
    float value = o.background;
    hit = -1;
    for (int i : list) {
      const CameraPlane &c = cp[static_cast<size_t>(i)];
      const double denom = c.n.dot(ray);
      if (std::abs(denom) < 1e-12) continue;
      const double t = c.d / denom;
      if (t <= 1e-6 || t >= best_t) continue;
      const Eigen::Vector3d rel = t * ray - c.origin;
      const double lx = c.ex.dot(rel), ly = c.ey.dot(rel);
      if (std::abs(lx) > c.half_w || std::abs(ly) > c.half_h) continue;
      best_t = t;
      hit = i;
      value = sample(*c.plane, lx, ly, denom < 0);
    }
    return value;
  };

  // Pass 1: one ray per pixel centre.
  cv::Mat centre(h, w, CV_32FC1), plane(h, w, CV_32SC1);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range &range) {
    for (int v = range.start; v < range.end; ++v)
      for (int u = 0; u < w; ++u) {
        const cv::Vec2d r = rays_.at<cv::Vec2d>(v, u);
        int hit;
        centre.at<float>(v, u) = cast(
            r[0], r[1], tile_planes[static_cast<size_t>(v / kTile) * tiles_x + u / kTile], hit);
        plane.at<int>(v, u) = hit;
      }
  });

  // Pass 2: pixels next to a change of plane or of texture get ss x ss rays (an edge
  // within a pixel always separates its centre from one of its 8 neighbours).
  cv::Mat albedo(h, w, CV_32FC1);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range &range) {
    for (int v = range.start; v < range.end; ++v)
      for (int u = 0; u < w; ++u) {
        const float c = centre.at<float>(v, u);
        const int id = plane.at<int>(v, u);
        bool edge = !o.adaptive;
        for (int dv = -1; dv <= 1 && !edge; ++dv)
          for (int du = -1; du <= 1 && !edge; ++du) {
            const int uu = std::clamp(u + du, 0, w - 1), vv = std::clamp(v + dv, 0, h - 1);
            edge = plane.at<int>(vv, uu) != id || std::abs(centre.at<float>(vv, uu) - c) > 0.02f;
          }
        double value = c;
        if (edge && ss > 1) {
          const cv::Vec2d r = rays_.at<cv::Vec2d>(v, u);
          const int ul = std::max(u - 1, 0), ur = std::min(u + 1, w - 1);
          const int vu = std::max(v - 1, 0), vd = std::min(v + 1, h - 1);
          const cv::Vec2d du = (rays_.at<cv::Vec2d>(v, ur) - rays_.at<cv::Vec2d>(v, ul)) /
                               static_cast<double>(ur - ul);
          const cv::Vec2d dv = (rays_.at<cv::Vec2d>(vd, u) - rays_.at<cv::Vec2d>(vu, u)) /
                               static_cast<double>(vd - vu);
          const auto &list = tile_planes[static_cast<size_t>(v / kTile) * tiles_x + u / kTile];
          double sum = 0;
          for (int sy = 0; sy < ss; ++sy)
            for (int sx = 0; sx < ss; ++sx) {
              const double ou = (sx + 0.5) / ss - 0.5, ov = (sy + 0.5) / ss - 0.5;
              int hit;
              sum +=
                  cast(r[0] + ou * du[0] + ov * dv[0], r[1] + ou * du[1] + ov * dv[1], list, hit);
            }
          value = sum / (ss * ss);
        }
        const double gx = o.lighting.gradient_x * (static_cast<double>(u) / w - 0.5);
        const double gy = o.lighting.gradient_y * (static_cast<double>(v) / h - 0.5);
        albedo.at<float>(v, u) =
            static_cast<float>(value * o.lighting.gain * (1 + gx + gy) + o.lighting.offset);
      }
  });

  if (o.blur_sigma_px > 0) cv::GaussianBlur(albedo, albedo, cv::Size(0, 0), o.blur_sigma_px);
  albedo *= 255.0;
  if (o.noise_sigma > 0) {
    cv::Mat noise(h, w, CV_32FC1);
    cv::RNG rng(o.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, o.noise_sigma);
    albedo += noise;
  }
  cv::Mat out;
  albedo.convertTo(out, CV_8UC1);  // rounds and saturates
  return out;
}

Plane marker_plane(const Dictionary &dictionary, int id, double side,
                   const Isometry &world_T_marker, int quiet_zone_bits, int pixels_per_bit) {
  const int bits = dictionary.dict->markerSize + 2;  // code plus the black border
  cv::Mat marker;
  cv::aruco::drawMarker(dictionary.dict, id, bits * pixels_per_bit, marker, 1);
  const int pad = quiet_zone_bits * pixels_per_bit;
  cv::Mat padded;
  cv::copyMakeBorder(marker, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(255));
  Plane p;
  p.world_T_plane = world_T_marker;
  p.width = p.height = side * (bits + 2.0 * quiet_zone_bits) / bits;
  padded.convertTo(p.texture, CV_32FC1, 1.0 / 255.0);
  // Printed black is not 0 and white paper is not 1.
  p.texture = p.texture * 0.8 + 0.1;
  return p;
}

Plane charuco_plane(const cv::Ptr<cv::aruco::CharucoBoard> &board, const Isometry &world_T_board,
                    double margin, int pixels_per_square) {
  const cv::Size squares = board->getChessboardSize();
  const double square = board->getSquareLength();
  const double w = squares.width * square, h = squares.height * square;
  const int pad = static_cast<int>(std::lround(margin / square * pixels_per_square));
  cv::Mat drawn, padded;
  board->draw(cv::Size(squares.width * pixels_per_square, squares.height * pixels_per_square),
              drawn, 0, 1);
  cv::copyMakeBorder(drawn, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(255));
  Plane p;
  p.width = w + 2.0 * pad * square / pixels_per_square;
  p.height = h + 2.0 * pad * square / pixels_per_square;
  padded.convertTo(p.texture, CV_32FC1, 0.8 / 255.0, 0.1);  // printed black and white
  // The plane's frame (centre, x right, y up, z out of the printed face) in the board's
  // frame: half a board along x and y, y and z flipped.
  Isometry board_T_plane = Isometry::Identity();
  board_T_plane.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  board_T_plane.translation() = Eigen::Vector3d(w / 2, h / 2, 0);
  p.world_T_plane = world_T_board * board_T_plane;
  return p;
}

Plane solid_plane(const Isometry &world_T_plane, double width, double height, float albedo) {
  Plane p;
  p.world_T_plane = world_T_plane;
  p.width = width;
  p.height = height;
  p.albedo = albedo;
  p.back_albedo = albedo;
  return p;
}

cv::Mat clutter_texture(int size, uint64_t seed, double contrast) {
  cv::Mat coarse(size / 16 + 2, size / 16 + 2, CV_32FC1), out;
  cv::RNG rng(seed);
  rng.fill(coarse, cv::RNG::UNIFORM, 0.5 - contrast, 0.5 + contrast);
  cv::resize(coarse, out, cv::Size(size, size), 0, 0, cv::INTER_CUBIC);
  return out;
}

std::array<Eigen::Vector2d, 4> project_marker(const Camera &camera, const Isometry &world_T_marker,
                                              double side) {
  const Isometry camera_T_marker = camera.world_T_camera.inverse() * world_T_marker;
  std::vector<Eigen::Vector3d> pts;
  for (const auto &c : marker_corners(side)) pts.push_back(camera_T_marker * c);
  const auto px = project(camera, pts);
  return {px[0], px[1], px[2], px[3]};
}

}  // namespace dp::vision::render
