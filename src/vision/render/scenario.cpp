#include "vision/render/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace dp::vision::render {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kLift = 0.0002;  // markers sit 0.2 mm proud of their face (no z-fighting)

struct Box {
  Eigen::Vector3d half, centre;  // in the object frame
  float albedo;
};

const Box kG{{0.08, 0.05, 0.025}, {0, 0, 0.025}, 0.72f};  // origin at its bottom centre
const Box kL{{0.025, 0.025, 0.06}, {0, 0, 0}, 0.66f};     // origin at its centre

enum Face { kPosX, kNegX, kPosY, kNegY, kTop, kBottom };

// object_T_face: z = outward normal, y = the face's "up", origin at the face centre.
Isometry face_pose(const Box &b, Face f) {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), up = Eigen::Vector3d::UnitZ();
  switch (f) {
    case kPosX:
      n = Eigen::Vector3d::UnitX();
      break;
    case kNegX:
      n = -Eigen::Vector3d::UnitX();
      break;
    case kPosY:
      n = Eigen::Vector3d::UnitY();
      break;
    case kNegY:
      n = -Eigen::Vector3d::UnitY();
      break;
    case kTop:
      n = Eigen::Vector3d::UnitZ(), up = Eigen::Vector3d::UnitY();
      break;
    case kBottom:
      n = -Eigen::Vector3d::UnitZ(), up = Eigen::Vector3d::UnitY();
      break;
  }
  Isometry T = Isometry::Identity();
  T.linear().col(2) = n;
  T.linear().col(1) = up;
  T.linear().col(0) = up.cross(n);
  T.translation() = b.centre + n.cwiseProduct(b.half);
  return T;
}

// Width and height of a face in its own frame.
Eigen::Vector2d face_size(const Box &b, Face f) {
  switch (f) {
    case kPosX:
    case kNegX:
      return {2 * b.half.y(), 2 * b.half.z()};
    case kPosY:
    case kNegY:
      return {2 * b.half.x(), 2 * b.half.z()};
    default:
      return {2 * b.half.x(), 2 * b.half.y()};
  }
}

Marker marker_on(const Box &b, Face f, int id, double side, double u, double v) {
  Marker m;
  m.id = id;
  m.side = side;
  m.object_T_marker = face_pose(b, f) * Eigen::Translation3d(u, v, kLift);
  return m;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

Isometry pose(const Eigen::Vector3d &p, double roll_deg, double pitch_deg, double yaw_deg) {
  Isometry T = Isometry::Identity();
  T.linear() = rpy_to_matrix(roll_deg * kDeg, pitch_deg * kDeg, yaw_deg * kDeg);
  T.translation() = p;
  return T;
}

void add_box(std::vector<Plane> &out, const Box &b, const Isometry &world_T_object) {
  for (Face f : {kPosX, kNegX, kPosY, kNegY, kTop, kBottom}) {
    const Eigen::Vector2d s = face_size(b, f);
    out.push_back(solid_plane(world_T_object * face_pose(b, f), s.x(), s.y(), b.albedo));
  }
}

}  // namespace

Isometry look_at(const Eigen::Vector3d &eye, const Eigen::Vector3d &target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Isometry T = Isometry::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

Scenario insertion_scenario(const ScenarioOptions &o) {
  require(o.frames >= 2 && o.cameras >= 1 && o.cameras <= 3 && o.rate_hz > 0, DP_ERR_OUT_OF_RANGE,
          "scenario: frames >= 2, cameras 1..3, rate > 0");
  Scenario s;
  s.options = o;

  s.layout.dictionaries.push_back(dictionary_by_name("DICT_5X5_100"));
  MarkerObject L{"L", 0, {}, false}, G{"G", 0, {}, false};
  L.markers = {marker_on(kL, kPosX, 10, 0.030, 0, 0.025), marker_on(kL, kNegX, 11, 0.030, 0, 0.025),
               marker_on(kL, kPosY, 12, 0.030, 0, 0.025), marker_on(kL, kNegY, 13, 0.030, 0, 0.025),
               marker_on(kL, kTop, 14, 0.030, 0, 0)};
  G.markers = {marker_on(kG, kTop, 0, 0.040, -0.052, 0), marker_on(kG, kTop, 1, 0.040, 0.052, 0),
               marker_on(kG, kNegY, 2, 0.035, -0.04, 0), marker_on(kG, kNegY, 3, 0.035, 0.04, 0),
               marker_on(kG, kPosX, 4, 0.035, 0, 0),     marker_on(kG, kNegX, 5, 0.035, 0, 0),
               marker_on(kG, kPosY, 6, 0.035, 0, 0)};
  s.layout.objects = {L, G};
  finalize_layout(s.layout, "insertion scenario");
  for (const MarkerObject &obj : s.layout.objects)
    for (const Marker &m : obj.markers)
      s.marker_planes.push_back(
          marker_plane(s.layout.dictionaries[0], m.id, m.side, Isometry::Identity()));
  s.table = Plane();
  s.table.width = s.table.height = 2.0;
  s.table.texture = clutter_texture(2048, o.seed);
  s.table.back_albedo = 0.2f;

  // Three cameras around the work area, 0.48-0.55 m from it, 40 degrees above the table.
  const Eigen::Vector3d target(0, 0, 0.08);
  const double azimuth[3] = {-110, 10, 130}, radius[3] = {0.48, 0.52, 0.55};
  const double scale = o.image.width / 1920.0;
  for (size_t c = 0; c < o.cameras; ++c) {
    Camera cam;
    cam.name = "synthetic camera " + std::to_string(c);
    cam.size = o.image;
    const double k = static_cast<double>(c);
    cam.K = cv::Matx33d((1400 + 10 * k) * scale, 0, (o.image.width - 1) / 2.0 + 4 * k - 4, 0,
                        (1400 + 10 * k) * scale, (o.image.height - 1) / 2.0 - 3 * k + 2, 0, 0, 1);
    cam.dist = {-0.10 + 0.02 * k, 0.06, 0.0004, -0.0002, -0.01};
    const double az = azimuth[c] * kDeg, el = 40 * kDeg;
    const Eigen::Vector3d eye =
        target + radius[c] * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                             std::cos(el) * std::sin(az), std::sin(el));
    cam.world_T_camera = look_at(eye, target);
    s.cameras.push_back(cam);
  }

  // L: from above-left of G, tilted, over to G and down onto its top.
  const Isometry G_pose = pose({0.01, -0.005, 0}, 0, 0, 10);
  const Eigen::Vector3d start(-0.14, -0.03, 0.20), above(0.01, -0.005, 0.19),
      rest(0.01, -0.005, 0.05 + 0.06 + 0.002);
  for (size_t i = 0; i < o.frames; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(o.frames - 1);
    const double a = smoothstep(u / 0.7), d = smoothstep((u - 0.6) / 0.4);
    const Eigen::Vector3d p = start + (above - start) * a + (rest - above) * d;
    s.times.push_back(static_cast<double>(i) / o.rate_hz);
    s.world_T_L.push_back(pose(p, 25 * (1 - a), -20 * (1 - a), 40 + (10 - 40) * a));
    s.world_T_G.push_back(G_pose);
  }
  return s;
}

std::vector<Plane> Scenario::planes(size_t frame) const {
  std::vector<Plane> out{table};
  add_box(out, kG, world_T_G[frame]);
  add_box(out, kL, world_T_L[frame]);
  size_t k = 0;
  for (size_t obj = 0; obj < layout.objects.size(); ++obj) {
    const Isometry &world_T_object = obj == 0 ? world_T_L[frame] : world_T_G[frame];
    for (const Marker &m : layout.objects[obj].markers) {
      Plane p = marker_planes[k++];
      p.world_T_plane = world_T_object * m.object_T_marker;
      out.push_back(p);
    }
  }
  if (options.hand) {
    // A flat hand 15 mm off L's -y face, sliding across that face's marker.
    const double slide = 0.035 * std::sin(0.35 * static_cast<double>(frame));
    const Isometry hand =
        world_T_L[frame] * face_pose(kL, kNegY) * Eigen::Translation3d(0.045 + slide, -0.02, 0.015);
    out.push_back(solid_plane(hand, 0.07, 0.09, 0.55f));
  }
  return out;
}

RenderOptions Scenario::render_options(size_t frame, size_t camera) const {
  RenderOptions r;
  r.supersampling = options.supersampling;
  r.noise_sigma = options.noise_sigma;
  r.blur_sigma_px = options.blur_sigma_px;
  r.seed = options.seed * 1000003ull + frame * 31ull + camera;
  if (options.lighting_changes) {
    const double i = static_cast<double>(frame), c = static_cast<double>(camera);
    r.lighting.gain = 1.0 + 0.15 * std::sin(0.9 * i + 2 * c);
    r.lighting.offset = 0.03 * std::cos(0.5 * i + c);
    r.lighting.gradient_x = 0.25 * std::sin(0.4 * i + c);
    r.lighting.gradient_y = 0.15 * std::cos(0.3 * i);
  }
  return r;
}

}  // namespace dp::vision::render
