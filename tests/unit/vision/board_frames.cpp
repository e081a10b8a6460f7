#include "board_frames.hpp"

#include <cmath>

#include "vision/render/scenario.hpp"

namespace dp::vision::test {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

BoardFrames make() {
  BoardFrames b;
  b.spec.dictionary = dictionary_by_name("DICT_6X6_250");
  const auto board = make_charuco_board(b.spec);
  const double w = b.spec.squares_x * b.spec.square, h = b.spec.squares_y * b.spec.square;

  // World: z up. Cameras 0.5-0.6 m in front (-y) of the board's mean position, spread
  // 0.35 m sideways and 0.1 m in height, looking at it.
  const Eigen::Vector3d target(0, 0, 0);
  const double xs[3] = {-0.18, 0.02, 0.20}, zs[3] = {0.08, -0.03, 0.05},
               ys[3] = {-0.55, -0.60, -0.50};
  for (int c = 0; c < 3; ++c) {
    Camera cam;
    cam.name = "board camera " + std::to_string(c);
    cam.size = {800, 600};
    cam.K = cv::Matx33d(640 + 25 * c, 0, 399.5 + 6 * c - 5, 0, 642 + 25 * c, 299.5 - 4 * c + 3, 0,
                        0, 1);
    cam.dist = {-0.12 + 0.04 * c, 0.08, 0.0005, -0.0003, -0.02};
    cam.world_T_camera = render::look_at({xs[c], ys[c], zs[c]}, target);
    b.cameras.push_back(cam);
  }

  // Board poses: printed face towards the cameras (board z = world +y, board y = world
  // -z), tilted by up to 35 degrees about both in-plane axes, turned in its plane,
  // moved by a few centimetres.
  Eigen::Matrix3d base;
  base.col(0) = Eigen::Vector3d::UnitX();
  base.col(1) = -Eigen::Vector3d::UnitZ();
  base.col(2) = Eigen::Vector3d::UnitY();
  const double tilt_x[12] = {0, 30, -30, 0, 0, 20, -20, 25, -25, 10, -10, 35};
  const double tilt_z[12] = {0, 0, 0, 30, -30, 20, -20, -20, 25, -35, 35, 10};
  const double spin[12] = {0, 10, -10, 5, -5, 20, -15, 0, 12, -20, 8, -6};
  for (int f = 0; f < 12; ++f) {
    const Eigen::Vector3d centre(0.03 * std::sin(1.3 * f), 0.06 * std::cos(0.9 * f),
                                 0.03 * std::cos(1.7 * f));
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(tilt_z[f] * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        Eigen::AngleAxisd(tilt_x[f] * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix() *
        Eigen::AngleAxisd(spin[f] * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * base;
    Isometry T = Isometry::Identity();
    T.linear() = R;
    T.translation() = centre - R * Eigen::Vector3d(w / 2, h / 2, 0);
    b.world_T_boards.push_back(T);
  }

  render::Plane backdrop;  // a wall behind the board, so the board's edge has contrast
  backdrop.width = backdrop.height = 3.0;
  backdrop.texture = render::clutter_texture(1024, 5);
  backdrop.world_T_plane.linear() = base * Eigen::Vector3d(1, -1, -1).asDiagonal();
  backdrop.world_T_plane.translation() = Eigen::Vector3d(0, 0.4, 0);
  for (size_t c = 0; c < b.cameras.size(); ++c) {
    const render::Renderer renderer(b.cameras[c]);
    b.images.emplace_back();
    for (size_t f = 0; f < b.world_T_boards.size(); ++f) {
      render::RenderOptions o;
      o.supersampling = 3;
      o.noise_sigma = 1.5;
      o.blur_sigma_px = 0.6;
      o.seed = 100 * c + f;
      o.lighting.gain = 1.0 + 0.1 * std::sin(static_cast<double>(f + c));
      b.images.back().push_back(
          renderer.render({backdrop, render::charuco_plane(board, b.world_T_boards[f])}, o));
    }
  }
  return b;
}

}  // namespace

const BoardFrames &board_frames() {
  static const BoardFrames frames = make();
  return frames;
}

}  // namespace dp::vision::test
