#include "vision/render/recording.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "io/pose_csv.hpp"
#include "vision/render/scenario.hpp"

namespace dp::vision::render {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kLift = 0.0002;  // markers 0.2 mm proud of their face (no z-fighting)

// An axis-aligned box of an object, in the object's frame.
struct Box {
  Eigen::Vector3d min, max;
  float albedo;
};

// Scene geometry in metres (examples/scenes/l_insertion/README.md).
const Box kGBlock{{-0.010, -0.0205, -0.010}, {0.123, 0.0205, 0.0088}, 0.70f};
const Box kLFoot{{-0.050, -0.010, 0.0}, {0.050, 0.010, 0.005}, 0.62f};
const Box kLLeg{{-0.050, -0.010, 0.005}, {-0.042, 0.010, 0.050}, 0.62f};
// Fixtures: L's cube on top of the leg; G's base plate under the block and its back board.
const Box kLCube{{-0.066, -0.020, 0.050}, {-0.026, 0.020, 0.090}, 0.85f};
const Box kGPlate{{-0.085, -0.100, -0.016}, {0.195, 0.100, -0.010}, 0.80f};
const Box kGBoard{{-0.085, 0.094, -0.010}, {0.195, 0.100, 0.060}, 0.80f};

// object_T_face of a box face with outward normal n: z = n, y = the face's "up"
// (object +z for side faces, +y for top and bottom), x = y cross z, as OpenCV's
// marker frame (x right, y up seen from outside).
Isometry face_pose(const Box &b, const Eigen::Vector3d &n) {
  const Eigen::Vector3d up =
      std::abs(n.z()) > 0.5 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  Isometry T = Isometry::Identity();
  T.linear().col(0) = up.cross(n);
  T.linear().col(1) = up;
  T.linear().col(2) = n;
  const Eigen::Vector3d centre = 0.5 * (b.min + b.max), half = 0.5 * (b.max - b.min);
  T.translation() = centre + n.cwiseProduct(half);
  return T;
}

void add_box(std::vector<Plane> &out, const Box &b, const Isometry &world_T_object) {
  const Eigen::Vector3d size = b.max - b.min;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      // The face's extent along its own x (up x n) and y (up).
      const Isometry F = face_pose(b, n);
      const double w = std::abs(F.linear().col(0).dot(size)),
                   h = std::abs(F.linear().col(1).dot(size));
      out.push_back(solid_plane(world_T_object * F, w, h, b.albedo));
    }
}

Marker marker_on(const Box &b, const Eigen::Vector3d &n, int id, double side, double u, double v) {
  Marker m;
  m.id = id;
  m.side = side;
  m.object_T_marker = face_pose(b, n) * Eigen::Translation3d(u, v, kLift);
  return m;
}

Isometry yaw_pose(const Eigen::Vector3d &p, double yaw_deg) {
  Isometry T = Isometry::Identity();
  T.linear() = rpy_to_matrix(0, 0, yaw_deg * kDeg);
  T.translation() = p;
  return T;
}

nlohmann::json pose_json(const Isometry &T) {
  double p[7];
  pose_to7(T, p);
  return {{"xyz", {p[0], p[1], p[2]}}, {"quat_wxyz", {p[3], p[4], p[5], p[6]}}};
}

}  // namespace

RecordingOptions small_recording_options() {
  RecordingOptions o;
  o.every = 24;
  o.image = {640, 360};
  o.supersampling = 1;
  return o;
}

RecordingOptions shipped_recording_options() {
  RecordingOptions o;
  o.every = 3;
  o.image = {640, 360};
  o.supersampling = 2;
  o.cameras = 2;
  o.jpeg_quality = 60;
  return o;
}

Recording l_insertion_recording(const std::string &demo_csv, const RecordingOptions &o) {
  require(o.every >= 1 && o.image.width >= 320 && o.image.height >= 240 && o.supersampling >= 1 &&
              o.cameras >= 1 && o.cameras <= 3 && o.jpeg_quality >= 1 && o.jpeg_quality <= 100,
          DP_ERR_OUT_OF_RANGE,
          "recording: every >= 1, image at least 320x240, supersampling >= 1, 1..3 cameras, JPEG "
          "quality 1..100");
  const Demo demo = load_pose_csv(demo_csv);
  Recording r;
  r.options = o;
  for (size_t i = 0; i < demo.size(); i += o.every) {
    r.times.push_back(demo.times[i]);
    r.G_T_L.push_back(pose_from7(&demo.poses7[7 * i], "demonstration pose"));
  }
  require(r.times.size() >= 2, DP_ERR_TOO_FEW_POSES,
          "recording: fewer than 2 poses in '" + demo_csv + "'");
  // The recording's frame times are index / fps (as a camera's): the demonstration's
  // own spacing, which must then be uniform.
  r.fps = 1.0 / (r.times[1] - r.times[0]);
  for (size_t i = 0; i < r.times.size(); ++i)
    require(std::abs(r.times[i] - r.times[0] - static_cast<double>(i) / r.fps) < 1e-6,
            DP_ERR_BAD_TIMESTAMPS,
            "recording: '" + demo_csv + "' is not sampled at a constant rate");

  r.layout.dictionaries.push_back(dictionary_by_name("DICT_5X5_100"));
  MarkerObject L{"L", 0, {}, false}, G{"G", 0, {}, false};
  const Eigen::Vector3d px = Eigen::Vector3d::UnitX(), py = Eigen::Vector3d::UnitY(),
                        pz = Eigen::Vector3d::UnitZ();
  L.markers = {marker_on(kLCube, -py, 10, 0.030, 0, 0), marker_on(kLCube, px, 11, 0.030, 0, 0),
               marker_on(kLCube, -px, 12, 0.030, 0, 0), marker_on(kLCube, py, 13, 0.030, 0, 0),
               marker_on(kLCube, pz, 14, 0.030, 0, 0)};
  // Plate markers around the block (plate face centre x = 0.055), board markers above it.
  G.markers = {marker_on(kGPlate, pz, 0, 0.040, -0.105, -0.065),
               marker_on(kGPlate, pz, 1, 0.040, 0.105, -0.065),
               marker_on(kGPlate, pz, 2, 0.040, -0.105, 0.060),
               marker_on(kGPlate, pz, 3, 0.040, 0.105, 0.060),
               marker_on(kGBoard, -py, 4, 0.040, -0.075, 0.005),
               marker_on(kGBoard, -py, 5, 0.040, 0.075, 0.005)};
  r.layout.objects = {L, G};
  finalize_layout(r.layout, "L insertion recording");
  for (const MarkerObject &obj : r.layout.objects)
    for (const Marker &m : obj.markers)
      r.marker_planes.push_back(
          marker_plane(r.layout.dictionaries[0], m.id, m.side, Isometry::Identity()));
  r.table.width = r.table.height = 2.0;
  r.table.texture = clutter_texture(2048, o.seed);
  r.table.back_albedo = 0.2f;

  // G stands on the table (its plate's bottom at z = 0), turned by 20 degrees; the three
  // cameras look at the groove from the front (-y) at 0.45-0.55 m, 40-55 degrees up.
  r.world_T_G = yaw_pose({-0.05, 0.0, 0.016}, 20);
  const Eigen::Vector3d target = r.world_T_G * Eigen::Vector3d(0.055, 0, 0.03);
  const double azimuth[3] = {-140, -95, -45}, elevation[3] = {45, 55, 40},
               radius[3] = {0.50, 0.45, 0.55};
  const double scale = o.image.width / 1280.0;
  for (size_t c = 0; c < o.cameras; ++c) {
    Camera cam;
    cam.name = "camera " + std::to_string(c);
    cam.size = o.image;
    const double k = static_cast<double>(c);
    cam.K = cv::Matx33d((1300 + 20 * k) * scale, 0, (o.image.width - 1) / 2.0 + 3 * k - 3, 0,
                        (1300 + 20 * k) * scale, (o.image.height - 1) / 2.0 - 2 * k + 2, 0, 0, 1);
    cam.dist = {-0.08 + 0.03 * k, 0.05, 0.0003, -0.0002, -0.01};
    const double az = azimuth[c] * kDeg, el = elevation[c] * kDeg;
    const Eigen::Vector3d eye =
        target + radius[c] * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                             std::cos(el) * std::sin(az), std::sin(el));
    cam.world_T_camera = look_at(eye, target);
    r.cameras.push_back(cam);
  }
  return r;
}

std::vector<Plane> Recording::planes(size_t frame) const {
  std::vector<Plane> out{table};
  const Isometry world_T_L = world_T_G * G_T_L[frame];
  for (const Box &b : {kGBlock, kGPlate, kGBoard}) add_box(out, b, world_T_G);
  for (const Box &b : {kLFoot, kLLeg, kLCube}) add_box(out, b, world_T_L);
  size_t k = 0;
  for (size_t obj = 0; obj < layout.objects.size(); ++obj) {
    const Isometry &world_T_object = obj == 0 ? world_T_L : world_T_G;
    for (const Marker &m : layout.objects[obj].markers) {
      Plane p = marker_planes[k++];
      p.world_T_plane = world_T_object * m.object_T_marker;
      out.push_back(p);
    }
  }
  return out;
}

RenderOptions Recording::render_options(size_t frame, size_t camera) const {
  RenderOptions r;
  r.supersampling = options.supersampling;
  r.noise_sigma = options.noise_sigma;
  r.blur_sigma_px = options.blur_sigma_px;
  r.seed = options.seed * 1000003ull + frame * 31ull + camera;
  const double i = static_cast<double>(frame), c = static_cast<double>(camera);
  r.lighting.gain = 1.0 + 0.12 * std::sin(0.7 * i + 2 * c);
  r.lighting.offset = 0.02 * std::cos(0.4 * i + c);
  r.lighting.gradient_x = 0.2 * std::sin(0.3 * i + c);
  r.lighting.gradient_y = 0.1 * std::cos(0.25 * i);
  return r;
}

void write_recording(const Recording &r, const std::string &dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  require(!ec, DP_ERR_IO, "cannot create '" + dir + "': " + ec.message());
  auto write_text = [&](const std::string &name, const std::string &text) {
    const std::string path = (fs::path(dir) / name).string();
    std::ofstream f(path, std::ios::binary);
    f << text;
    require(static_cast<bool>(f), DP_ERR_IO, "cannot write '" + path + "'");
  };

  nlohmann::json cams = nlohmann::json::array();
  for (size_t c = 0; c < r.cameras.size(); ++c) {
    const std::string name = "camera" + std::to_string(c);
    save_camera(r.cameras[c], (fs::path(dir) / (name + ".yml")).string());
    cams.push_back({{"calibration", name + ".yml"},
                    {"world_T_camera", pose_json(r.cameras[c].world_T_camera)},
                    {"images", name},
                    {"fps", r.fps}});
  }
  write_text("rig.json", nlohmann::json({{"units", "m"}, {"cameras", cams}}).dump(2) + "\n");

  nlohmann::json objects = nlohmann::json::array();
  for (const MarkerObject &o : r.layout.objects) {
    nlohmann::json markers = nlohmann::json::array();
    for (const Marker &m : o.markers)
      markers.push_back({{"id", m.id}, {"side", m.side}, {"pose", pose_json(m.object_T_marker)}});
    objects.push_back({{"name", o.name}, {"markers", markers}});
  }
  write_text("objects.json", nlohmann::json({{"units", "m"},
                                             {"dictionary", r.layout.dictionaries[0].name},
                                             {"objects", objects}})
                                     .dump(2) +
                                 "\n");

  std::string truth =
      "# ground truth of the example recording: G_T_L of the frames (the demonstration's poses)\n"
      "t,x,y,z,qw,qx,qy,qz\n";
  char line[256];
  for (size_t i = 0; i < r.times.size(); ++i) {
    double p[7];
    pose_to7(r.G_T_L[i], p);
    std::snprintf(line, sizeof line, "%.9f,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n",
                  static_cast<double>(i) / r.fps, p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
    truth += line;
  }
  write_text("truth.csv", truth);

  // JPEG as USB cameras deliver it (MJPEG), at a quality that keeps the recording small
  // (about 100 KB a frame) without moving corners measurably.
  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, r.options.jpeg_quality};
  for (size_t c = 0; c < r.cameras.size(); ++c) {
    const fs::path folder = fs::path(dir) / ("camera" + std::to_string(c));
    fs::create_directories(folder, ec);
    require(!ec, DP_ERR_IO, "cannot create '" + folder.string() + "': " + ec.message());
    const Renderer renderer(r.cameras[c]);
    for (size_t f = 0; f < r.times.size(); ++f) {
      std::snprintf(line, sizeof line, "frame_%04zu.jpg", f);
      const std::string path = (folder / line).string();
      require(cv::imwrite(path, renderer.render(r.planes(f), r.render_options(f, c)), jpeg),
              DP_ERR_IO, "cannot write '" + path + "'");
    }
  }
}

}  // namespace dp::vision::render
