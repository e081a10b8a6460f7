// The stages of OpenCV 4.6's cv::aruco::detectMarkers (opencv_contrib 4.6.0,
// modules/aruco/src/aruco.cpp: _detectInitialCandidates, _reorderCandidatesCorners,
// _filterTooCloseCandidates, _identifyCandidates, the SUBPIX and CONTOUR refinements),
// written again from its description so that they can be stopped; the arithmetic is the
// same (float where OpenCV uses float) so that the results are the same bit for bit.
#include "vision/aruco_stages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace dp::vision {

namespace {

using Quad = std::vector<cv::Point2f>;
using Contour = std::vector<cv::Point>;

void stop_if(const DetectionStop &stop) {
  if (stop && stop()) throw Error(DP_ERR_CANCELLED, "marker detection abandoned");
}

bool stopping(const DetectionStop &stop) { return stop && stop(); }

// One threshold scale: the quadrilateral contours that pass OpenCV's shape tests
// (_findMarkerContours with minSize 0, i.e. without Aruco3).
void find_marker_contours(const cv::Mat &thresh, const cv::aruco::DetectorParameters &p,
                          std::vector<Quad> &quads, std::vector<Contour> &contours_out,
                          const DetectionStop &stop) {
  const int longest = std::max(thresh.cols, thresh.rows);
  const auto min_perimeter = static_cast<unsigned int>(p.minMarkerPerimeterRate * longest);
  const auto max_perimeter = static_cast<unsigned int>(p.maxMarkerPerimeterRate * longest);
  std::vector<Contour> contours;
  cv::findContours(thresh, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  // OpenCV squares the longest side in int arithmetic (it wraps past 46340 px).
  const auto longest_sq =
      static_cast<int32_t>(static_cast<uint32_t>(longest) * static_cast<uint32_t>(longest));
  for (size_t i = 0; i < contours.size(); ++i) {
    if ((i & 255) == 0 && stopping(stop)) return;
    const Contour &c = contours[i];
    if (c.size() < min_perimeter || c.size() > max_perimeter) continue;
    Contour approx;
    cv::approxPolyDP(c, approx, static_cast<double>(c.size()) * p.polygonalApproxAccuracyRate,
                     true);
    if (approx.size() != 4 || !cv::isContourConvex(approx)) continue;
    double min_dist_sq = static_cast<double>(longest_sq);
    for (int j = 0; j < 4; ++j) {
      const double dx = static_cast<double>(approx[j].x - approx[(j + 1) % 4].x);
      const double dy = static_cast<double>(approx[j].y - approx[(j + 1) % 4].y);
      min_dist_sq = std::min(min_dist_sq, dx * dx + dy * dy);
    }
    const double min_corner_distance = static_cast<double>(c.size()) * p.minCornerDistanceRate;
    if (min_dist_sq < min_corner_distance * min_corner_distance) continue;
    bool near_border = false;
    for (int j = 0; j < 4; ++j)
      if (approx[j].x < p.minDistanceToBorder || approx[j].y < p.minDistanceToBorder ||
          approx[j].x > thresh.cols - 1 - p.minDistanceToBorder ||
          approx[j].y > thresh.rows - 1 - p.minDistanceToBorder)
        near_border = true;
    if (near_border) continue;
    Quad q(4);
    for (int j = 0; j < 4; ++j)
      q[j] = cv::Point2f(static_cast<float>(approx[j].x), static_cast<float>(approx[j].y));
    quads.push_back(std::move(q));
    contours_out.push_back(c);
  }
}

// _detectInitialCandidates: every threshold scale (in parallel, as OpenCV), joined in
// scale order.
void initial_candidates(const cv::Mat &gray, const cv::aruco::DetectorParameters &p,
                        std::vector<Quad> &quads, std::vector<Contour> &contours,
                        const DetectionStop &stop) {
  require(p.adaptiveThreshWinSizeMin >= 3 && p.adaptiveThreshWinSizeMax >= 3 &&
              p.adaptiveThreshWinSizeMax >= p.adaptiveThreshWinSizeMin &&
              p.adaptiveThreshWinSizeStep > 0,
          DP_ERR_INVALID_ARGUMENT, "detector parameters: bad adaptive threshold window sizes");
  const int scales =
      (p.adaptiveThreshWinSizeMax - p.adaptiveThreshWinSizeMin) / p.adaptiveThreshWinSizeStep + 1;
  std::vector<std::vector<Quad>> quads_at(static_cast<size_t>(scales));
  std::vector<std::vector<Contour>> contours_at(static_cast<size_t>(scales));
  cv::parallel_for_(cv::Range(0, scales), [&](const cv::Range &range) {
    for (int i = range.start; i < range.end; ++i) {
      if (stopping(stop)) return;
      int window = p.adaptiveThreshWinSizeMin + i * p.adaptiveThreshWinSizeStep;
      if (window % 2 == 0) ++window;
      cv::Mat thresh;
      cv::adaptiveThreshold(gray, thresh, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV,
                            window, p.adaptiveThreshConstant);
      if (stopping(stop)) return;
      find_marker_contours(thresh, p, quads_at[i], contours_at[i], stop);
    }
  });
  stop_if(stop);
  for (int i = 0; i < scales; ++i)
    for (size_t j = 0; j < quads_at[i].size(); ++j) {
      quads.push_back(std::move(quads_at[i][j]));
      contours.push_back(std::move(contours_at[i][j]));
    }
}

// _reorderCandidatesCorners: clockwise.
void reorder_corners(std::vector<Quad> &quads) {
  for (Quad &q : quads) {
    const double dx1 = q[1].x - q[0].x, dy1 = q[1].y - q[0].y;
    const double dx2 = q[2].x - q[0].x, dy2 = q[2].y - q[0].y;
    if (dx1 * dy2 - dy1 * dx2 < 0.0) std::swap(q[1], q[3]);
  }
}

// OpenCV's closeness test of candidates i and j: for one of the four corner offsets, the
// mean squared corner distance (terms in float, summed in double) under the squared
// distance that the smaller contour allows.
bool too_close(const Quad &a, const Quad &b, size_t contour_a, size_t contour_b, double rate) {
  const int minimum_perimeter = std::min(static_cast<int>(contour_a), static_cast<int>(contour_b));
  const double limit = static_cast<double>(minimum_perimeter) * rate;
  for (int fc = 0; fc < 4; ++fc) {
    double dist_sq = 0;
    for (int c = 0; c < 4; ++c) {
      const int m = (c + fc) % 4;
      const float dx = a[m].x - b[c].x, dy = a[m].y - b[c].y;
      dist_sq += dx * dx + dy * dy;
    }
    dist_sq /= 4.;
    if (dist_sq < limit * limit) return true;
  }
  return false;
}

// For each candidate, the later ones (j > i, ascending) that are too close to it. Two
// candidates can only be too close when their centres are nearer than the distance the
// test allows (the mean of the corners is nearer than the root mean square of the corner
// distances), which is at most contour_i * rate: a grid of the centres gives the pairs to
// test. Visits the candidates in order and hands each one's list to `visit`.
template <class Visit>
void close_pairs(const std::vector<Quad> &quads, const std::vector<Contour> &contours, double rate,
                 const DetectionStop &stop, Visit &&visit) {
  const size_t n = quads.size();
  std::vector<cv::Point2d> centre(n);
  std::vector<double> reach(n);
  for (size_t i = 0; i < n; ++i) {
    cv::Point2d c(0, 0);
    for (const cv::Point2f &p : quads[i]) c += cv::Point2d(p.x, p.y);
    centre[i] = 0.25 * c;
    reach[i] = static_cast<double>(contours[i].size()) * rate * (1 + 1e-9) + 1e-6;
  }
  std::vector<size_t> later;
  if (n == 0) return;
  double x0 = centre[0].x, x1 = x0, y0 = centre[0].y, y1 = y0;
  for (const cv::Point2d &c : centre) {
    x0 = std::min(x0, c.x), x1 = std::max(x1, c.x);
    y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
  }
  std::vector<double> sorted = reach;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2),
                   sorted.end());
  // Cells of about the typical reach, at most 2048 a side.
  const double cell = std::max({1.0, sorted[n / 2], (x1 - x0) / 2048, (y1 - y0) / 2048});
  const int nx = static_cast<int>((x1 - x0) / cell) + 1,
            ny = static_cast<int>((y1 - y0) / cell) + 1;
  const auto cell_x = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - x0) / cell)), 0, nx - 1);
  };
  const auto cell_y = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - y0) / cell)), 0, ny - 1);
  };
  // Compressed rows: the candidates of cell k are members[start[k] .. start[k + 1]).
  std::vector<size_t> start(static_cast<size_t>(nx) * ny + 1, 0), members(n);
  for (size_t i = 0; i < n; ++i)
    ++start[static_cast<size_t>(cell_y(centre[i].y)) * nx + cell_x(centre[i].x) + 1];
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  {
    std::vector<size_t> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i)
      members[fill[static_cast<size_t>(cell_y(centre[i].y)) * nx + cell_x(centre[i].x)]++] = i;
  }
  for (size_t i = 0; i < n; ++i) {
    if ((i & 63) == 0) stop_if(stop);
    later.clear();
    const double r = reach[i], r2 = r * r;
    const int cx0 = cell_x(centre[i].x - r), cx1 = cell_x(centre[i].x + r);
    const int cy0 = cell_y(centre[i].y - r), cy1 = cell_y(centre[i].y + r);
    const auto consider = [&](size_t j) {
      if (j <= i) return;
      const cv::Point2d d = centre[j] - centre[i];
      if (d.x * d.x + d.y * d.y >= r2) return;
      if (too_close(quads[i], quads[j], contours[i].size(), contours[j].size(), rate))
        later.push_back(j);
    };
    if (static_cast<double>(cx1 - cx0 + 1) * (cy1 - cy0 + 1) > static_cast<double>(n)) {
      for (size_t j = i + 1; j < n; ++j) consider(j);  // a reach that spans most cells
    } else {
      for (int y = cy0; y <= cy1; ++y)
        for (int x = cx0; x <= cx1; ++x) {
          const size_t k = static_cast<size_t>(y) * nx + x;
          for (size_t m = start[k]; m < start[k + 1]; ++m) consider(members[m]);
        }
      std::sort(later.begin(), later.end());
    }
    visit(i, later);
  }
}

// _filterTooCloseCandidates without inverted markers: candidates are grouped with the
// candidates too close to them (in OpenCV's pair order), a candidate close to none is a
// group alone, and each group gives its largest candidate (by area; the later one on a
// tie), in the order the groups were made.
void filter_too_close(std::vector<Quad> &quads, std::vector<Contour> &contours, double rate,
                      const DetectionStop &stop) {
  require(rate >= 0, DP_ERR_INVALID_ARGUMENT, "detector parameters: minMarkerDistanceRate < 0");
  std::vector<int> group_of(quads.size(), -1);
  std::vector<std::vector<size_t>> groups;
  close_pairs(quads, contours, rate, stop, [&](size_t i, const std::vector<size_t> &later) {
    for (size_t j : later) {
      if (group_of[i] < 0 && group_of[j] < 0) {
        group_of[i] = group_of[j] = static_cast<int>(groups.size());
        groups.push_back({i, j});
      } else if (group_of[i] > -1 && group_of[j] == -1) {
        group_of[j] = group_of[i];
        groups[group_of[i]].push_back(j);
      } else if (group_of[j] > -1 && group_of[i] == -1) {
        group_of[i] = group_of[j];
        groups[group_of[j]].push_back(i);
      }
    }
    if (later.empty() && group_of[i] < 0) {
      group_of[i] = static_cast<int>(groups.size());
      groups.push_back({i, i});
    }
  });
  std::vector<Quad> kept_quads;
  std::vector<Contour> kept_contours;
  for (size_t g = 0; g < groups.size(); ++g) {
    if ((g & 255) == 0) stop_if(stop);
    size_t bigger = groups[g][0];
    double bigger_area = cv::contourArea(quads[bigger]);
    for (size_t k = 1; k < groups[g].size(); ++k) {
      const size_t idx = groups[g][k];
      const double area = cv::contourArea(quads[idx]);
      if (area >= bigger_area) bigger = idx, bigger_area = area;
    }
    kept_quads.push_back(quads[bigger]);
    kept_contours.push_back(contours[bigger]);
  }
  quads = std::move(kept_quads);
  contours = std::move(kept_contours);
}

// _extractBits: the candidate's cells after removing the perspective, 1 for white.
cv::Mat extract_bits(const cv::Mat &gray, const Quad &corners, int marker_size, int border_bits,
                     int cell_size, double cell_margin_rate, double min_stddev_otsu) {
  const int with_borders = marker_size + 2 * border_bits;
  const int cell_margin = static_cast<int>(cell_margin_rate * cell_size);
  const int side = with_borders * cell_size;
  cv::Mat target(4, 1, CV_32FC2);
  target.ptr<cv::Point2f>(0)[0] = cv::Point2f(0, 0);
  target.ptr<cv::Point2f>(0)[1] = cv::Point2f(static_cast<float>(side) - 1, 0);
  target.ptr<cv::Point2f>(0)[2] =
      cv::Point2f(static_cast<float>(side) - 1, static_cast<float>(side) - 1);
  target.ptr<cv::Point2f>(0)[3] = cv::Point2f(0, static_cast<float>(side) - 1);
  const cv::Mat transformation = cv::getPerspectiveTransform(corners, target);
  cv::Mat flat;
  cv::warpPerspective(gray, flat, transformation, cv::Size(side, side), cv::INTER_NEAREST);
  cv::Mat bits(with_borders, with_borders, CV_8UC1, cv::Scalar::all(0));
  cv::Mat mean, stddev;
  const cv::Mat inner = flat.colRange(cell_size / 2, flat.cols - cell_size / 2)
                            .rowRange(cell_size / 2, flat.rows - cell_size / 2);
  cv::meanStdDev(inner, mean, stddev);
  if (stddev.ptr<double>(0)[0] < min_stddev_otsu) {
    bits.setTo(mean.ptr<double>(0)[0] > 127 ? 1 : 0);
    return bits;
  }
  cv::threshold(flat, flat, 125, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  for (int y = 0; y < with_borders; ++y)
    for (int x = 0; x < with_borders; ++x) {
      const cv::Mat square =
          flat(cv::Rect(x * cell_size + cell_margin, y * cell_size + cell_margin,
                        cell_size - 2 * cell_margin, cell_size - 2 * cell_margin));
      if (static_cast<size_t>(cv::countNonZero(square)) > square.total() / 2)
        bits.at<unsigned char>(y, x) = 1;
    }
  return bits;
}

// _getBorderErrors: white cells in the border.
int border_errors(const cv::Mat &bits, int marker_size, int border) {
  const int with_borders = marker_size + 2 * border;
  int errors = 0;
  for (int y = 0; y < with_borders; ++y)
    for (int k = 0; k < border; ++k) {
      if (bits.ptr<unsigned char>(y)[k] != 0) ++errors;
      if (bits.ptr<unsigned char>(y)[with_borders - 1 - k] != 0) ++errors;
    }
  for (int x = border; x < with_borders - border; ++x)
    for (int k = 0; k < border; ++k) {
      if (bits.ptr<unsigned char>(k)[x] != 0) ++errors;
      if (bits.ptr<unsigned char>(with_borders - 1 - k)[x] != 0) ++errors;
    }
  return errors;
}

// _identifyOneCandidate without inverted markers: the marker id and rotation, or false.
bool identify(const cv::aruco::Dictionary &dictionary, const cv::Mat &gray, const Quad &corners,
              const cv::aruco::DetectorParameters &p, int &id, int &rotation) {
  const cv::Mat bits = extract_bits(gray, corners, dictionary.markerSize, p.markerBorderBits,
                                    p.perspectiveRemovePixelPerCell,
                                    p.perspectiveRemoveIgnoredMarginPerCell, p.minOtsuStdDev);
  const int max_errors = static_cast<int>(dictionary.markerSize * dictionary.markerSize *
                                          p.maxErroneousBitsInBorderRate);
  if (border_errors(bits, dictionary.markerSize, p.markerBorderBits) > max_errors) return false;
  const cv::Mat only_bits = bits.rowRange(p.markerBorderBits, bits.rows - p.markerBorderBits)
                                .colRange(p.markerBorderBits, bits.cols - p.markerBorderBits);
  return dictionary.identify(only_bits, id, rotation, p.errorCorrectionRate);
}

// _interpolate2Dline: a line a x + b y + c = 0 through points, fitted along its longer
// extent.
cv::Point3f fit_line(const std::vector<cv::Point2f> &pts) {
  float min_x = pts[0].x, max_x = pts[0].x, min_y = pts[0].y, max_y = pts[0].y;
  for (const cv::Point2f &p : pts) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  cv::Mat A = cv::Mat::ones(static_cast<int>(pts.size()), 2, CV_32F),
          B(static_cast<int>(pts.size()), 1, CV_32F), C;
  const bool along_x = max_x - min_x > max_y - min_y;
  for (size_t i = 0; i < pts.size(); ++i) {
    A.at<float>(static_cast<int>(i), 0) = along_x ? pts[i].x : pts[i].y;
    B.at<float>(static_cast<int>(i), 0) = along_x ? pts[i].y : pts[i].x;
  }
  cv::solve(A, B, C, cv::DECOMP_NORMAL);
  return along_x ? cv::Point3f(C.at<float>(0, 0), -1.f, C.at<float>(1, 0))
                 : cv::Point3f(-1.f, C.at<float>(0, 0), C.at<float>(1, 0));
}

// _getCrossPoint.
cv::Point2f cross_point(const cv::Point3f &l1, const cv::Point3f &l2) {
  const cv::Matx22f A(l1.x, l1.y, l2.x, l2.y);
  const cv::Vec2f B(-l1.z, -l2.z);
  return cv::Vec2f(A.solve(B).val);
}

// _refineCandidateLines without a camera: each corner where the lines fitted to the
// contour's four sides cross. A corner missing from the contour (never, as the corners
// come from it) leaves the quad as it is.
void refine_by_contour(const Contour &contour, Quad &corners) {
  const std::vector<cv::Point2f> pts(contour.begin(), contour.end());
  std::vector<cv::Point2f> side[5];
  int corner_index[4] = {-1, -1, -1, -1};
  int group = 4;
  for (size_t i = 0; i < pts.size(); ++i) {
    for (int j = 0; j < 4; ++j)
      if (corners[j] == pts[i]) {
        corner_index[j] = static_cast<int>(i);
        group = j;
      }
    side[group].push_back(pts[i]);
  }
  for (int j = 0; j < 4; ++j)
    if (corner_index[j] < 0 || side[j].empty()) return;
  side[group].insert(side[group].end(), side[4].begin(), side[4].end());
  int inc = 1;
  inc = (corner_index[0] > corner_index[1] && corner_index[3] > corner_index[0]) ? -1 : inc;
  inc = (corner_index[2] > corner_index[3] && corner_index[1] > corner_index[2]) ? -1 : inc;
  cv::Point3f lines[4];
  for (int i = 0; i < 4; ++i) lines[i] = fit_line(side[i]);
  for (int i = 0; i < 4; ++i)
    corners[i] = inc < 0 ? cross_point(lines[i], lines[(i + 1) % 4])
                         : cross_point(lines[i], lines[(i + 3) % 4]);
}

}  // namespace

ArucoDetections detect_aruco(const cv::Mat &gray, const cv::Ptr<cv::aruco::Dictionary> &dictionary,
                             const cv::aruco::DetectorParameters &params,
                             const DetectionStop &stop) {
  require(!gray.empty() && gray.type() == CV_8UC1, DP_ERR_INVALID_ARGUMENT,
          "marker detection needs a non-empty 8-bit single-channel image");
  require(dictionary != nullptr, DP_ERR_INVALID_ARGUMENT, "marker detection needs a dictionary");
  require(!params.useAruco3Detection && !params.detectInvertedMarker && params.markerBorderBits > 0,
          DP_ERR_INVALID_ARGUMENT,
          "detector parameters: Aruco3 and inverted markers are not supported; markerBorderBits "
          "must be > 0");
  ArucoDetections out;
  stop_if(stop);
  if (params.cornerRefinementMethod == cv::aruco::CORNER_REFINE_APRILTAG) {
    // OpenCV's AprilTag quad search replaces the candidate stages: one call, not split.
    cv::aruco::detectMarkers(gray, dictionary, out.corners, out.ids,
                             cv::makePtr<cv::aruco::DetectorParameters>(params));
    stop_if(stop);
    return out;
  }

  std::vector<Quad> quads;
  std::vector<Contour> contours;
  initial_candidates(gray, params, quads, contours, stop);
  reorder_corners(quads);
  filter_too_close(quads, contours, params.minMarkerDistanceRate, stop);

  const int n = static_cast<int>(quads.size());
  std::vector<int> ids(static_cast<size_t>(n), -1), rotations(static_cast<size_t>(n), 0);
  std::vector<uint8_t> valid(static_cast<size_t>(n), 0);
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range &range) {
    for (int i = range.start; i < range.end; ++i) {
      if ((i & 63) == 0 && stopping(stop)) return;
      valid[i] = identify(*dictionary, gray, quads[i], params, ids[i], rotations[i]) ? 1 : 0;
    }
  });
  stop_if(stop);
  std::vector<Contour> accepted_contours;
  for (int i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    Quad q = quads[i];
    std::rotate(q.begin(), q.begin() + 4 - rotations[i], q.end());  // correctCornerPosition
    out.corners.push_back(std::move(q));
    out.ids.push_back(ids[i]);
    accepted_contours.push_back(std::move(contours[i]));
  }

  const int found = static_cast<int>(out.corners.size());
  if (params.cornerRefinementMethod == cv::aruco::CORNER_REFINE_SUBPIX) {
    require(params.cornerRefinementWinSize > 0 && params.cornerRefinementMaxIterations > 0 &&
                params.cornerRefinementMinAccuracy > 0,
            DP_ERR_INVALID_ARGUMENT, "detector parameters: bad corner refinement settings");
    const cv::TermCriteria criteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                                    params.cornerRefinementMaxIterations,
                                    params.cornerRefinementMinAccuracy);
    const cv::Size window(params.cornerRefinementWinSize, params.cornerRefinementWinSize);
    cv::parallel_for_(cv::Range(0, found), [&](const cv::Range &range) {
      for (int i = range.start; i < range.end; ++i) {
        if (stopping(stop)) return;
        cv::cornerSubPix(gray, out.corners[i], window, cv::Size(-1, -1), criteria);
      }
    });
  } else if (params.cornerRefinementMethod == cv::aruco::CORNER_REFINE_CONTOUR) {
    cv::parallel_for_(cv::Range(0, found), [&](const cv::Range &range) {
      for (int i = range.start; i < range.end; ++i) {
        if (stopping(stop)) return;
        refine_by_contour(accepted_contours[i], out.corners[i]);
      }
    });
  }
  stop_if(stop);
  return out;
}

}  // namespace dp::vision
