// Sub-pixel marker corners from the marker's outer edges, and reading a marker's code
// inside a known quad.
//
// refine_quad: along each of the four outer edges of the black border, points are
// located where the intensity rises fastest going outward (the black-to-white step; a
// symmetric blur keeps it at the true edge), a line is fitted to them (total least
// squares, outliers dropped), and adjacent lines are intersected. On rendered 1080p
// images this gives corners to about 0.1 px where cornerSubPix, which is made for
// chessboard X-corners, is off by 0.5 px on these L-shaped ones.
//
// Within one bit of the outer edge no other dark-to-light step exists going outward
// (inside it is the code-to-border step, light-to-dark), so a search radius below one
// bit cannot lock onto a wrong edge; that is what lets a predicted quad be refined
// directly in the next frame, without a new detection.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "vision/dictionary.hpp"

namespace dp::vision {

using Quad = std::array<cv::Point2f, 4>;  // clockwise in the image, from the marker's top-left

struct EdgeFit {
  bool ok = false;
  Quad corners{};
  double residual_px = 0;  // RMS distance of the edge points from their lines
  double coverage = 0;     // fraction of edge samples that found an edge
};

// Refines `quad` in an 8-bit grey image, searching search_px along each edge normal.
EdgeFit refine_quad(const cv::Mat &gray, const Quad &quad, double search_px);

// Reads the code inside `quad` (marker_bits = the dictionary's markerSize) and looks it
// up. Returns false if the border is not black or the code matches no marker; on
// success `id` and `rotation` are Dictionary::identify's.
bool read_marker(const cv::Mat &gray, const Quad &quad, const Dictionary &dictionary, int &id,
                 int &rotation);

}  // namespace dp::vision
