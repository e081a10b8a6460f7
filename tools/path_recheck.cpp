#include "path_recheck.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace recheck {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

struct MeshData {
  std::vector<fcl::Vector3d> vertices;
  std::vector<fcl::Triangle> triangles;
};

[[noreturn]] void fail(const std::string &file, const std::string &what) {
  throw std::runtime_error("recheck: " + file + ": " + what);
}

void check_call(dp_status s, const std::string &file, const std::string &what) {
  if (s != DP_OK) fail(file, what + ": " + dp_last_error());
}

// "units" exactly as docs/file-formats.md gives them: m (default), cm, mm.
double unit_of(const json &doc, const std::string &file) {
  if (!doc.contains("units")) return 1.0;
  const std::string u = doc.at("units").get<std::string>();
  if (u == "m") return 1.0;
  if (u == "cm") return 0.01;
  if (u == "mm") return 0.001;
  fail(file, "units: unknown unit \"" + u + "\"");
}

std::vector<double> numbers(const json &j, size_t n, const std::string &file,
                            const std::string &where) {
  if (!j.is_array() || j.size() != n)
    fail(file, where + ": expected " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const json &x : j) v.push_back(x.get<double>());
  return v;
}

// A pose of the file (docs/file-formats.md, "Poses") as an isometry in metres: xyz with an
// optional rpy / rpy_deg / quat_wxyz, or a row-major 4x4 matrix whose translation column
// is in `units`. The conversions go through the C API's pose helpers.
Eigen::Isometry3d read_pose(const json &j, double unit, const std::string &file,
                            const std::string &where) {
  if (!j.is_object()) fail(file, where + ": expected a pose object");
  double pose[7];
  if (j.contains("matrix")) {
    std::vector<double> m = numbers(j.at("matrix"), 16, file, where + ".matrix");
    m[3] *= unit;
    m[7] *= unit;
    m[11] *= unit;
    check_call(dp_matrix_to_pose(m.data(), pose), file, where + ".matrix");
  } else {
    const std::vector<double> xyz = numbers(j.at("xyz"), 3, file, where + ".xyz");
    for (int k = 0; k < 3; ++k) pose[k] = xyz[k] * unit;
    double q[4] = {1, 0, 0, 0};
    if (j.contains("quat_wxyz")) {
      const std::vector<double> v = numbers(j.at("quat_wxyz"), 4, file, where + ".quat_wxyz");
      const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      if (!(norm > 0)) fail(file, where + ".quat_wxyz: zero quaternion");
      for (int k = 0; k < 4; ++k) q[k] = v[k] / norm;
    } else if (j.contains("rpy") || j.contains("rpy_deg")) {
      const bool deg = j.contains("rpy_deg");
      std::vector<double> rpy =
          numbers(j.at(deg ? "rpy_deg" : "rpy"), 3, file, where + (deg ? ".rpy_deg" : ".rpy"));
      if (deg)
        for (double &a : rpy) a *= M_PI / 180.0;
      check_call(dp_rpy_to_quat(rpy.data(), q), file, where + ".rpy");
    }
    for (int k = 0; k < 4; ++k) pose[3 + k] = q[k];
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  T.linear() =
      Eigen::Quaterniond(pose[3], pose[4], pose[5], pose[6]).normalized().toRotationMatrix();
  return T;
}

// The mesh of an obstacle or object entry, through dp_mesh_load: the path relative to the
// scene file's folder, vertices times units * scale, the entry's up_axis.
MeshData read_mesh(const json &entry, double unit, const fs::path &dir, const std::string &file,
                   const std::string &where) {
  const std::string name = entry.at("mesh").get<std::string>();
  const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
  dp_mesh_load_def def;
  dp_mesh_load_def_init(&def);
  def.scale = unit * (entry.contains("scale") ? entry.at("scale").get<double>() : 1.0);
  if (entry.contains("up_axis"))
    def.up_axis =
        entry.at("up_axis").get<std::string>() == "convert" ? DP_UP_AXIS_CONVERT : DP_UP_AXIS_KEEP;
  dp_mesh *mesh = nullptr;
  check_call(dp_mesh_load(p.string().c_str(), &def, &mesh), file, where + ".mesh");
  std::unique_ptr<dp_mesh, void (*)(dp_mesh *)> owner(mesh, dp_mesh_destroy);
  size_t nv = 0, nt = 0;
  check_call(dp_mesh_vertices(mesh, nullptr, 0, &nv), file, where + ".mesh");
  check_call(dp_mesh_triangles(mesh, nullptr, 0, &nt), file, where + ".mesh");
  std::vector<double> v(3 * nv);
  std::vector<uint32_t> t(3 * nt);
  check_call(dp_mesh_vertices(mesh, v.data(), nv, &nv), file, where + ".mesh");
  check_call(dp_mesh_triangles(mesh, t.data(), nt, &nt), file, where + ".mesh");
  MeshData m;
  for (size_t i = 0; i < nv; ++i) m.vertices.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  for (size_t i = 0; i < nt; ++i) m.triangles.emplace_back(t[3 * i], t[3 * i + 1], t[3 * i + 2]);
  return m;
}

std::shared_ptr<Bvh> build_bvh(const MeshData &m) {
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel(static_cast<int>(m.triangles.size()), static_cast<int>(m.vertices.size()));
  bvh->addSubModel(m.vertices, m.triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

Eigen::Isometry3d pose_of(const double *p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  T.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  return T;
}

// Agreement with dp_scene_load: equal positions and rotations (1e-9 m, 1e-9 in the
// quaternion), as both read the same numbers.
void agree(const Eigen::Isometry3d &mine, const double lib[7], const std::string &file,
           const std::string &what) {
  const Eigen::Quaterniond q(mine.rotation()), ql(lib[3], lib[4], lib[5], lib[6]);
  const double dp = (mine.translation() - Eigen::Vector3d(lib[0], lib[1], lib[2])).norm();
  const double dq = 1.0 - std::abs(q.normalized().dot(ql.normalized()));
  if (dp > 1e-9 || dq > 1e-9)
    fail(file, what + ": this reader's pose differs from dp_scene_load's (" + std::to_string(dp) +
                   " m); the re-check would test another scene");
}

}  // namespace

struct PathChecker::Impl {
  std::shared_ptr<Bvh> part;  // vertices in the object frame (mesh_pose applied)
  std::vector<std::shared_ptr<Bvh>> obstacles;
  std::vector<Eigen::Isometry3d> obstacle_poses;
  std::vector<std::string> names;

  // The first obstacle the part at T touches, or -1.
  int collides(const Eigen::Isometry3d &T) const {
    fcl::CollisionRequestd request;  // one contact, no contact details: a yes/no query
    for (size_t i = 0; i < obstacles.size(); ++i) {
      fcl::CollisionResultd result;
      fcl::collide(part.get(), T, obstacles[i].get(), obstacle_poses[i], request, result);
      if (result.isCollision()) return static_cast<int>(i);
    }
    return -1;
  }
};

PathChecker::PathChecker(const std::string &file, const dp_scene *loaded)
    : impl_(std::make_unique<Impl>()) {
  std::ifstream in(file);
  if (!in) fail(file, "cannot be opened");
  json doc;
  try {
    doc = json::parse(in);
    const double unit = unit_of(doc, file);
    const fs::path dir = fs::path(file).parent_path();
    const json &obstacles = doc.at("obstacles");
    for (size_t i = 0; i < obstacles.size(); ++i) {
      const std::string where = "obstacles[" + std::to_string(i) + "]";
      const json &o = obstacles[i];
      const MeshData m = read_mesh(o, unit, dir, file, where);
      impl_->obstacles.push_back(build_bvh(m));
      impl_->obstacle_poses.push_back(read_pose(o.at("pose"), unit, file, where + ".pose"));
      impl_->names.push_back(o.at("name").get<std::string>());
      if (loaded) {
        double pose[7];
        size_t triangles = 0;
        if (i >= dp_scene_obstacle_count(loaded) ||
            dp_scene_obstacle_info(loaded, i, pose, &triangles) != DP_OK)
          fail(file, where + ": dp_scene_load has no such obstacle");
        if (impl_->names.back() != dp_scene_obstacle_name(loaded, i))
          fail(file, where + ": named differently by dp_scene_load");
        if (triangles != m.triangles.size())
          fail(file, where + ": " + std::to_string(m.triangles.size()) + " triangles here, " +
                         std::to_string(triangles) + " in dp_scene_load's scene");
        agree(impl_->obstacle_poses.back(), pose, file, where + ".pose");
      }
    }
    const json &object = doc.at("object");
    MeshData m = read_mesh(object, unit, dir, file, "object");
    const Eigen::Isometry3d mesh_pose =
        object.contains("mesh_pose")
            ? read_pose(object.at("mesh_pose"), unit, file, "object.mesh_pose")
            : Eigen::Isometry3d::Identity();
    for (fcl::Vector3d &v : m.vertices) {
      v = mesh_pose * v;
      radius_ = std::max(radius_, v.norm());
    }
    impl_->part = build_bvh(m);
    if (loaded) {
      if (obstacles.size() != dp_scene_obstacle_count(loaded))
        fail(file, std::to_string(obstacles.size()) + " obstacles here, " +
                       std::to_string(dp_scene_obstacle_count(loaded)) +
                       " in dp_scene_load's scene");
      if (m.triangles.size() != dp_scene_object_triangles(loaded))
        fail(file, "object: triangle count differs from dp_scene_load's");
      double start[7], goal[7];
      check_call(dp_scene_start(loaded, start), file, "start");
      check_call(dp_scene_goal(loaded, goal), file, "goal");
      agree(read_pose(doc.at("start"), unit, file, "start"), start, file, "start");
      agree(read_pose(doc.at("goal"), unit, file, "goal"), goal, file, "goal");
    }
  } catch (const json::exception &e) {
    fail(file, std::string("reading the scene JSON: ") + e.what());
  }
}

PathChecker::~PathChecker() = default;

size_t PathChecker::obstacle_count() const { return impl_->names.size(); }
const std::string &PathChecker::obstacle_name(size_t i) const { return impl_->names.at(i); }

Result PathChecker::check(const double *poses7, size_t n, double resolution) const {
  if (!(resolution > 0)) throw std::invalid_argument("recheck: the resolution must be > 0");
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  r.edges = n > 0 ? n - 1 : 0;
  auto visit = [&](const Eigen::Isometry3d &T, size_t edge, double t) {
    ++r.checked_poses;
    const int hit = impl_->collides(T);
    if (hit < 0) return;
    ++r.colliding_poses;
    if (!r.colliding) {
      r.colliding = true;
      r.first_edge = static_cast<long>(edge);
      r.first_t = t;
      r.first_obstacle = hit;
    }
  };
  if (n > 0) visit(pose_of(poses7), 0, 0.0);
  for (size_t e = 0; e + 1 < n; ++e) {
    const double *a = poses7 + 7 * e, *b = a + 7;
    const Eigen::Vector3d p0(a[0], a[1], a[2]), dp = Eigen::Vector3d(b[0], b[1], b[2]) - p0;
    const Eigen::Quaterniond q0 = Eigen::Quaterniond(a[3], a[4], a[5], a[6]).normalized();
    Eigen::Quaterniond q1 = Eigen::Quaterniond(b[3], b[4], b[5], b[6]).normalized();
    if (q0.dot(q1) < 0) q1.coeffs() = -q1.coeffs();  // the short way
    const Eigen::Quaterniond d = q0.conjugate() * q1;
    const double theta = 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
    const double sweep = dp.norm() + radius_ * theta;  // bound on any part point's travel
    const size_t m = static_cast<size_t>(std::max(1.0, std::ceil(sweep / resolution)));
    r.max_point_step_m = std::max(r.max_point_step_m, sweep / static_cast<double>(m));
    for (size_t k = 1; k <= m; ++k) {
      if (k == m) {
        visit(pose_of(b), e, 1.0);
        break;
      }
      const double t = static_cast<double>(k) / static_cast<double>(m);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = p0 + t * dp;
      T.linear() = q0.slerp(t, q1).normalized().toRotationMatrix();
      visit(T, e, t);
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string describe(const Result &r, const PathChecker &c, double resolution) {
  char buf[512];
  if (!r.colliding)
    std::snprintf(buf, sizeof buf,
                  "clean: %zu poses checked on %zu edges, none colliding (resolution %g mm, part "
                  "radius %.2f mm, %.3f s)",
                  r.checked_poses, r.edges, 1e3 * resolution, 1e3 * c.radius(), r.seconds);
  else
    std::snprintf(buf, sizeof buf,
                  "COLLIDES: %zu of %zu checked poses collide; first at edge %ld, t = %.6f, with "
                  "obstacle \"%s\" "
                  "(resolution %g mm, part radius %.2f mm, %.3f s)",
                  r.colliding_poses, r.checked_poses, r.first_edge, r.first_t,
                  c.obstacle_name(static_cast<size_t>(r.first_obstacle)).c_str(), 1e3 * resolution,
                  1e3 * c.radius(), r.seconds);
  return buf;
}

json to_json(const Result &r, const PathChecker &c) {
  json j = {{"colliding", r.colliding},
            {"checked_poses", r.checked_poses},
            {"colliding_poses", r.colliding_poses},
            {"edges", r.edges},
            {"max_point_step_m", r.max_point_step_m},
            {"time_s", r.seconds}};
  if (r.colliding) {
    j["first_colliding_edge"] = r.first_edge;
    j["first_colliding_t"] = r.first_t;
    j["first_colliding_obstacle"] = c.obstacle_name(static_cast<size_t>(r.first_obstacle));
  } else {
    j["first_colliding_edge"] = nullptr;
    j["first_colliding_t"] = nullptr;
    j["first_colliding_obstacle"] = nullptr;
  }
  return j;
}

}  // namespace recheck
