#include "vision/quad_refine.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace dp::vision {

namespace {

// Bilinear grey value; NaN outside the image.
double pixel(const cv::Mat &g, double x, double y) {
  if (x < 0 || y < 0 || x > g.cols - 1 || y > g.rows - 1) return NAN;
  const int x0 = std::min(static_cast<int>(x), g.cols - 2),
            y0 = std::min(static_cast<int>(y), g.rows - 2);
  const double fx = x - x0, fy = y - y0;
  const uint8_t *r0 = g.ptr<uint8_t>(y0), *r1 = g.ptr<uint8_t>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
         fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

struct Line {
  Eigen::Vector2d point, dir;  // through point, unit direction
};

// Total least squares line; false if fewer than 3 points.
bool fit_line(const std::vector<Eigen::Vector2d> &pts, Line &line) {
  if (pts.size() < 3) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto &p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const auto &p : pts) C += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  line.point = mean;
  line.dir = es.eigenvectors().col(1);
  return true;
}

double distance(const Line &l, const Eigen::Vector2d &p) {
  const Eigen::Vector2d d = p - l.point;
  return std::abs(d.x() * l.dir.y() - d.y() * l.dir.x());
}

bool intersect(const Line &a, const Line &b, Eigen::Vector2d &out) {
  const double den = a.dir.x() * b.dir.y() - a.dir.y() * b.dir.x();
  if (std::abs(den) < 1e-6) return false;
  const Eigen::Vector2d d = b.point - a.point;
  const double t = (d.x() * b.dir.y() - d.y() * b.dir.x()) / den;
  out = a.point + t * a.dir;
  return true;
}

// Plateau distance: levels are read this far either side of the edge, beyond the ramp
// of any blur up to sigma ~1 px and short of the next edge (one bit, >= 4 px away).
constexpr double kPlateau = 2.5;
constexpr double kStep = 0.25;

// Edge points of the edge a->b. Each is where the profile along the outward normal
// crosses the mean of its dark and bright plateaus: unbiased for any symmetric blur,
// where the gradient peak alone is off by up to half a pixel on sharp edges.
std::vector<Eigen::Vector2d> edge_points(const cv::Mat &g, const Eigen::Vector2d &a,
                                         const Eigen::Vector2d &b, double search, size_t &tried) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d n(d.y(), -d.x());  // outward for a clockwise quad (image y down)
  const double len = (b - a).norm();
  const int samples = std::max(8, static_cast<int>(len / 2.5));
  const int half = static_cast<int>(std::ceil((search + kPlateau + 1.0) / kStep));
  const int reach = static_cast<int>(std::ceil(search / kStep));
  std::vector<double> prof(static_cast<size_t>(2 * half + 1));
  auto at = [&](double s) {  // profile value at offset s (px), linear between samples
    const double x = s / kStep + half;
    const int i = std::clamp(static_cast<int>(std::floor(x)), 0, 2 * half - 1);
    const double f = x - i;
    return (1 - f) * prof[static_cast<size_t>(i)] + f * prof[static_cast<size_t>(i) + 1];
  };
  std::vector<Eigen::Vector2d> out;
  tried = 0;
  for (int k = 0; k < samples; ++k) {
    // Stay clear of the corners, where the other edge's step mixes in.
    const double t = 0.15 + 0.7 * (k + 0.5) / samples;
    const Eigen::Vector2d p = a + t * (b - a);
    ++tried;
    bool inside = true;
    for (int i = 0; i <= 2 * half && inside; ++i) {
      const Eigen::Vector2d q = p + (i - half) * kStep * n;
      prof[static_cast<size_t>(i)] = pixel(g, q.x(), q.y());
      inside = !std::isnan(prof[static_cast<size_t>(i)]);
    }
    if (!inside) continue;
    // Locate the strongest rise over one pixel within the search range...
    const int span = static_cast<int>(0.5 / kStep);
    int best = 0;
    double rise = 0;
    for (int i = -reach; i <= reach; ++i) {
      const int above = half + i + span, below = half + i - span;
      const double r = prof[static_cast<size_t>(above)] - prof[static_cast<size_t>(below)];
      if (r > rise) rise = r, best = i;
    }
    if (rise < 8.0 || best == -reach || best == reach) continue;
    // ...then refine it twice to the crossing of the mean plateau level.
    double s = best * kStep;
    bool ok = true;
    for (int it = 0; it < 2 && ok; ++it) {
      const double dark = at(s - kPlateau), bright = at(s + kPlateau);
      if (bright - dark < 20.0) {
        ok = false;
        break;
      }
      const double mid = 0.5 * (dark + bright);
      // The rising crossing nearest to s, within 1.5 px.
      double found = NAN;
      for (double u = -1.5; u < 1.5; u += kStep) {
        const double v0 = at(s + u) - mid, v1 = at(s + u + kStep) - mid;
        if (v0 <= 0 && v1 > 0) {
          const double c = s + u + kStep * v0 / (v0 - v1);
          if (std::isnan(found) || std::abs(c - s) < std::abs(found - s)) found = c;
        }
      }
      ok = !std::isnan(found);
      if (ok) s = found;
    }
    if (ok) out.push_back(p + s * n);
  }
  return out;
}

}  // namespace

EdgeFit refine_quad(const cv::Mat &gray, const Quad &quad, double search_px) {
  EdgeFit fit;
  std::array<Eigen::Vector2d, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = {quad[i].x, quad[i].y};
  // Two passes: the first finds the edges within search_px, the second re-samples along
  // the fitted lines with a short radius.
  for (double radius : {search_px, 1.5}) {
    std::array<Line, 4> lines;
    size_t found = 0, tried = 0;
    double sq = 0;
    size_t used = 0;
    for (int e = 0; e < 4; ++e) {
      size_t t = 0;
      std::vector<Eigen::Vector2d> pts = edge_points(gray, c[e], c[(e + 1) % 4], radius, t);
      tried += t;
      found += pts.size();
      if (!fit_line(pts, lines[e])) return fit;
      // One round of outlier removal: points more than 3x the median distance (and > 0.3 px).
      std::vector<double> dist;
      for (const auto &p : pts) dist.push_back(distance(lines[e], p));
      std::vector<double> sorted = dist;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double limit = std::max(0.3, 3.0 * sorted[sorted.size() / 2]);
      std::vector<Eigen::Vector2d> kept;
      for (size_t i = 0; i < pts.size(); ++i)
        if (dist[i] <= limit) kept.push_back(pts[i]);
      if (!fit_line(kept, lines[e])) return fit;
      for (const auto &p : kept) sq += distance(lines[e], p) * distance(lines[e], p);
      used += kept.size();
    }
    for (int i = 0; i < 4; ++i)
      if (!intersect(lines[(i + 3) % 4], lines[i], c[i])) return fit;
    fit.residual_px = std::sqrt(sq / std::max<size_t>(used, 1));
    fit.coverage = tried ? static_cast<double>(found) / static_cast<double>(tried) : 0.0;
  }
  for (int i = 0; i < 4; ++i)
    fit.corners[i] = cv::Point2f(static_cast<float>(c[i].x()), static_cast<float>(c[i].y()));
  // Still a convex, clockwise quad close to where it started.
  bool convex = true;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d u = c[(i + 1) % 4] - c[i], v = c[(i + 2) % 4] - c[(i + 1) % 4];
    convex = convex && u.x() * v.y() - u.y() * v.x() > 0;
  }
  double moved = 0;
  for (int i = 0; i < 4; ++i)
    moved = std::max(moved, std::hypot(c[i].x() - quad[i].x, c[i].y() - quad[i].y));
  fit.ok =
      convex && fit.coverage >= 0.6 && fit.residual_px <= 0.5 && moved <= 2.0 * search_px + 2.0;
  return fit;
}

bool read_marker(const cv::Mat &gray, const Quad &quad, const Dictionary &dictionary, int &id,
                 int &rotation) {
  const int bits = dictionary.dict->markerSize, cells = bits + 2;
  const std::vector<cv::Point2f> src = {{0, 0},
                                        {static_cast<float>(cells), 0},
                                        {static_cast<float>(cells), static_cast<float>(cells)},
                                        {0, static_cast<float>(cells)}};
  const cv::Matx33d H =
      cv::getPerspectiveTransform(src, std::vector<cv::Point2f>(quad.begin(), quad.end()));
  auto at = [&](double u, double v) {
    const cv::Vec3d p = H * cv::Vec3d(u, v, 1.0);
    return pixel(gray, p[0] / p[2], p[1] / p[2]);
  };
  // Mean of a 3x3 pattern in the middle half of each cell.
  cv::Mat value(cells, cells, CV_64FC1);
  for (int r = 0; r < cells; ++r)
    for (int k = 0; k < cells; ++k) {
      double s = 0;
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j) {
          const double v = at(k + 0.5 + 0.25 * j, r + 0.5 + 0.25 * i);
          if (std::isnan(v)) return false;
          s += v;
        }
      value.at<double>(r, k) = s / 9;
    }
  // Black from the border cells, white from the quiet zone just outside the quad.
  std::vector<double> border, outside;
  for (int i = 0; i < cells; ++i) {
    border.insert(border.end(), {value.at<double>(0, i), value.at<double>(cells - 1, i),
                                 value.at<double>(i, 0), value.at<double>(i, cells - 1)});
    for (double v : {at(i + 0.5, -0.35), at(i + 0.5, cells + 0.35), at(-0.35, i + 0.5),
                     at(cells + 0.35, i + 0.5)})
      if (!std::isnan(v)) outside.push_back(v);
  }
  if (outside.size() < border.size() / 2) return false;
  std::nth_element(border.begin(), border.begin() + border.size() / 2, border.end());
  std::nth_element(outside.begin(), outside.begin() + outside.size() / 2, outside.end());
  const double black = border[border.size() / 2], white = outside[outside.size() / 2];
  if (white - black < 20) return false;
  const double threshold = 0.5 * (black + white);
  int bad_border = 0;
  for (int i = 0; i < cells; ++i)
    bad_border +=
        (value.at<double>(0, i) > threshold) + (value.at<double>(cells - 1, i) > threshold) +
        (i > 0 && i < cells - 1
             ? (value.at<double>(i, 0) > threshold) + (value.at<double>(i, cells - 1) > threshold)
             : 0);
  if (bad_border > 1) return false;
  cv::Mat code(bits, bits, CV_8UC1);
  for (int r = 0; r < bits; ++r)
    for (int k = 0; k < bits; ++k)
      code.at<uint8_t>(r, k) = value.at<double>(r + 1, k + 1) > threshold ? 1 : 0;
  return dictionary.dict->identify(code, id, rotation, 0.6);
}

}  // namespace dp::vision
