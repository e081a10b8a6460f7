#include "robot/robot_collision.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"
#include "core/log.hpp"
#include "core/stop.hpp"
#include "core/utf8.hpp"
#include "core/xml_depth.hpp"
#include "geometry/fcl_bvh.hpp"

namespace dp {
namespace {

using Geometry = std::shared_ptr<const fcl::CollisionGeometryd>;

struct Shape {
  Geometry geometry;
  Isometry link_T_shape;
  double radius;  // of a sphere about the shape frame's origin that holds the shape
};

// Radius of a sphere about the origin holding a mesh's vertices.
double enclosing_radius(const Mesh &mesh) {
  double r2 = 0;
  for (const Eigen::Vector3d &v : mesh.vertices) r2 = std::max(r2, v.squaredNorm());
  return std::sqrt(r2);
}

// Rounding room for the bound tests below: they only skip exact queries that cannot hit.
double padded(double r) { return r * (1 + 1e-9) + 1e-9; }

// Whether a sphere (centre c, radius r) reaches an axis-aligned box.
bool sphere_reaches_box(const Eigen::Vector3d &c, double r, const Eigen::Vector3d &lo,
                        const Eigen::Vector3d &hi) {
  const Eigen::Vector3d d = (c.cwiseMax(lo).cwiseMin(hi) - c);
  return d.squaredNorm() <= r * r;
}

bool collide(const fcl::CollisionGeometryd *a, const Isometry &ta, const fcl::CollisionGeometryd *b,
             const Isometry &tb) {
  const fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  fcl::collide(a, fcl::Transform3d(ta.matrix()), b, fcl::Transform3d(tb.matrix()), request, result);
  return result.isCollision();
}

}  // namespace

const char *pair_reason_name(PairReason reason) {
  switch (reason) {
    case PairReason::srdf:
      return "srdf";
    case PairReason::adjacent:
      return "adjacent";
    case PairReason::never:
      return "never";
    case PairReason::always:
      return "always";
  }
  return "unknown";
}

std::vector<std::pair<std::string, std::string>> load_srdf_disabled_pairs(const std::string &path) {
  const std::string text = read_input_file(path, "SRDF file", input_limit(DP_INPUT_XML));
  require_utf8(text, path);
  require_xml_depth(text, path);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  require(!doc.Error(), DP_ERR_PARSE,
          path + ": line " + std::to_string(doc.ErrorRow()) + ": " + doc.ErrorDesc());
  const TiXmlElement *robot = doc.FirstChildElement("robot");
  require(robot != nullptr, DP_ERR_PARSE, path + ": no <robot> element: not an SRDF file");
  std::vector<std::pair<std::string, std::string>> out;
  for (const TiXmlElement *e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char *a = e->Attribute("link1"), *b = e->Attribute("link2");
    require(a && b, DP_ERR_PARSE,
            path + ": line " + std::to_string(e->Row()) +
                ": <disable_collisions> needs both link1 and link2");
    out.emplace_back(a, b);
  }
  return out;
}

struct ObstacleSet::Impl {
  std::vector<std::string> names;
  std::vector<std::shared_ptr<const Bvh>> bvhs;
  std::vector<Isometry> poses;
  // World-frame bounding boxes: a link shape whose sphere misses one skips the FCL query
  // (which fits a bounding volume to the shape on every call).
  std::vector<Eigen::Vector3d> world_min, world_max;
};

namespace {

// The obstacle's name, pose and world-frame bounding box.
void add_obstacle(ObstacleSet::Impl &impl, const WorldObstacle &o, std::shared_ptr<const Bvh> bvh) {
  impl.names.push_back(o.name);
  impl.bvhs.push_back(std::move(bvh));
  impl.poses.push_back(o.pose);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3d &v : o.mesh->vertices) {
    const Eigen::Vector3d w = o.pose * v;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  impl.world_min.push_back(lo);
  impl.world_max.push_back(hi);
}

}  // namespace

ObstacleSet::ObstacleSet(const std::vector<WorldObstacle> &obstacles) {
  auto impl = std::make_unique<Impl>();
  std::map<const Mesh *, std::shared_ptr<const Bvh>> built;
  for (const WorldObstacle &o : obstacles) {
    require(o.mesh != nullptr, DP_ERR_INTERNAL, "obstacle '" + o.name + "' has no mesh");
    auto &slot = built[o.mesh.get()];
    if (!slot) slot = build_bvh(*o.mesh);
    add_obstacle(*impl, o, slot);
  }
  impl_ = std::move(impl);
}

ObstacleSet::ObstacleSet(const Scene &scene) {
  const CollisionWorld &world = scene.world();
  auto impl = std::make_unique<Impl>();
  for (size_t i = 0; i < scene.obstacles().size(); ++i)
    add_obstacle(*impl, scene.obstacles()[i], world.obstacle_hierarchy(i));
  impl_ = std::move(impl);
}

ObstacleSet::~ObstacleSet() = default;
size_t ObstacleSet::size() const { return impl_->names.size(); }
const std::string &ObstacleSet::name(size_t i) const { return impl_->names.at(i); }

struct RobotCollision::Impl {
  std::vector<std::vector<Shape>> shapes;  // per link
};

RobotCollision::RobotCollision(std::shared_ptr<const RobotModel> model, const LinkMeshes &meshes,
                               const SelfCollisionOptions &options, std::vector<double> rest,
                               CallLimits *limits)
    : model_(std::move(model)), poses_(*model_, std::move(rest)), impl_(std::make_unique<Impl>()) {
  const RobotModel &m = *model_;
  require(meshes.meshes.size() == m.links.size(), DP_ERR_INTERNAL,
          "link meshes do not match the model");
  std::map<const Mesh *, std::shared_ptr<const Bvh>> built;
  impl_->shapes.resize(m.links.size());
  for (size_t l = 0; l < m.links.size(); ++l) {
    for (size_t s = 0; s < m.links[l].collision.size(); ++s) {
      const CollisionShape &c = m.links[l].collision[s];
      Geometry g;
      double radius = 0;
      switch (c.type) {
        case ShapeType::box:
          g = std::make_shared<fcl::Boxd>(c.size.x(), c.size.y(), c.size.z());
          radius = c.size.norm() / 2;
          break;
        case ShapeType::cylinder:  // size: radius, length
          g = std::make_shared<fcl::Cylinderd>(c.size.x(), c.size.y());
          radius = std::hypot(c.size.x(), c.size.y() / 2);
          break;
        case ShapeType::sphere:
          g = std::make_shared<fcl::Sphered>(c.size.x());
          radius = c.size.x();
          break;
        case ShapeType::mesh: {
          const std::shared_ptr<const Mesh> &mesh = meshes.meshes[l].at(s);
          require(mesh != nullptr, DP_ERR_INTERNAL,
                  "link '" + m.links[l].name + "': mesh not loaded");
          auto &slot = built[mesh.get()];
          if (!slot) {
            stop_if(limits, "building the collision hierarchies of the link meshes");
            slot = build_bvh(*mesh);
          }
          g = slot;
          radius = enclosing_radius(*mesh);
          break;
        }
      }
      impl_->shapes[l].push_back({g, c.origin, padded(radius)});
    }
  }
  compute_pairs(options, limits);
}

RobotCollision::~RobotCollision() = default;

bool RobotCollision::has_geometry(int link) const { return !impl_->shapes.at(link).empty(); }

bool RobotCollision::pair_collides(const std::vector<Isometry> &w, int a, int b) const {
  for (const Shape &sa : impl_->shapes[a])
    for (const Shape &sb : impl_->shapes[b]) {
      const Isometry ta = w[a] * sa.link_T_shape, tb = w[b] * sb.link_T_shape;
      const double reach = sa.radius + sb.radius;
      if ((ta.translation() - tb.translation()).squaredNorm() > reach * reach) continue;
      if (collide(sa.geometry.get(), ta, sb.geometry.get(), tb)) return true;
    }
  return false;
}

void RobotCollision::compute_pairs(const SelfCollisionOptions &options, CallLimits *limits) {
  const RobotModel &m = *model_;
  const int n = static_cast<int>(m.links.size());
  // reason[a][b] (a < b) for disabled pairs; unset pairs are checked.
  std::map<std::pair<int, int>, PairReason> disabled;
  const auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  if (options.has_srdf) {
    for (const auto &[na, nb] : options.srdf_pairs) {
      const int a = m.find_link(na), b = m.find_link(nb);
      if (a < 0 || b < 0) {
        log(DP_LOG_WARNING, "SRDF disables collisions of '" + na + "' and '" + nb +
                                "', but the robot has no link '" + (a < 0 ? na : nb) +
                                "': skipped");
        continue;
      }
      if (a != b) disabled.emplace(key(a, b), PairReason::srdf);
    }
  } else {
    require(options.samples >= 10 && options.samples <= 10000000, DP_ERR_OUT_OF_RANGE,
            "self-collision samples must be 10..10^7");
    // Adjacent: each link with geometry and its nearest ancestor with geometry.
    for (int l = 0; l < n; ++l) {
      if (!has_geometry(l)) continue;
      for (int p = l; m.links[p].parent_joint >= 0;) {
        p = m.joints[m.links[p].parent_joint].parent_link;
        if (has_geometry(p)) {
          disabled.emplace(key(l, p), PairReason::adjacent);
          break;
        }
      }
    }
    // Never / always over random configurations of every joint within its limits.
    std::vector<std::pair<int, int>> candidates;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (has_geometry(a) && has_geometry(b) && !disabled.count({a, b}))
          candidates.emplace_back(a, b);
    std::vector<int> hits(candidates.size(), 0);
    std::mt19937_64 rng(options.random_seed);
    const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<double> values(m.joints.size());
    std::vector<Isometry> w;
    for (int k = 0; k < options.samples; ++k) {
      for (size_t j = 0; j < m.joints.size(); ++j) {
        const UrdfJoint &joint = m.joints[j];
        const double lo = joint.limits.has_position ? joint.limits.lower : -M_PI;
        const double hi = joint.limits.has_position ? joint.limits.upper : M_PI;
        values[j] = joint.moves() ? lo + (hi - lo) * uniform() : 0.0;
      }
      poses_.apply_mimic(values);
      poses_.from_root(values, w);
      for (size_t c = 0; c < candidates.size(); ++c) {
        stop_if(limits, "sampling configurations for the self-collision pairs");
        hits[c] += pair_collides(w, candidates[c].first, candidates[c].second);
      }
    }
    for (size_t c = 0; c < candidates.size(); ++c) {
      if (hits[c] == 0) disabled.emplace(candidates[c], PairReason::never);
      if (hits[c] == options.samples) disabled.emplace(candidates[c], PairReason::always);
    }
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (!has_geometry(a) || !has_geometry(b)) continue;
      const auto it = disabled.find({a, b});
      if (it == disabled.end())
        checked_.push_back({a, b, PairReason::adjacent});
      else
        disabled_.push_back({a, b, it->second});
    }
}

RobotContact RobotCollision::check(const std::vector<Isometry> &w, const ObstacleSet *obstacles,
                                   bool self) const {
  RobotContact c;
  if (obstacles) {
    const ObstacleSet::Impl &o = obstacles->impl();
    for (size_t l = 0; l < impl_->shapes.size(); ++l)
      for (const Shape &s : impl_->shapes[l]) {
        const Isometry t = w[l] * s.link_T_shape;
        for (size_t k = 0; k < o.bvhs.size(); ++k) {
          if (!sphere_reaches_box(t.translation(), s.radius, o.world_min[k], o.world_max[k]))
            continue;
          if (collide(s.geometry.get(), t, o.bvhs[k].get(), o.poses[k])) {
            c.link = static_cast<int>(l);
            c.obstacle = static_cast<int>(k);
            return c;
          }
        }
      }
  }
  if (self)
    for (const LinkPair &p : checked_)
      if (pair_collides(w, p.a, p.b)) {
        c.link = p.a;
        c.other_link = p.b;
        return c;
      }
  return c;
}

std::string RobotCollision::describe(const RobotContact &c, const ObstacleSet *obstacles) const {
  if (c.link < 0) return "free";
  const std::string link = "'" + model_->links[c.link].name + "'";
  if (c.obstacle >= 0)
    return "link " + link + " with obstacle '" +
           (obstacles ? obstacles->name(c.obstacle) : std::to_string(c.obstacle)) + "'";
  return "links " + link + " and '" + model_->links[c.other_link].name + "'";
}

}  // namespace dp
