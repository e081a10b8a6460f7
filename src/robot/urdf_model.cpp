// URDF -> RobotModel: the XML pass (urdf_xml.cpp) checks the tree, urdfdom parses the
// values, and this file converts urdfdom's model and resolves the mesh files.
#include "robot/urdf_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"
#include "core/log.hpp"
#include "robot/resource_path.hpp"
#include "robot/urdf_xml.hpp"

namespace dp {
namespace {

std::string quote(const std::string &s) { return "'" + s + "'"; }

// urdfdom reports through console_bridge, which prints to the terminal by default. For
// the duration of a parse its messages go to dp::log instead, and the last error is kept
// for the exception. console_bridge's handler is process-wide, hence the mutex; the
// previous handler is restored afterwards.
class ConsoleCapture : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture &) = delete;
  ConsoleCapture &operator=(const ConsoleCapture &) = delete;

  void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last_error_ = text;
    const int32_t dp_level = level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR  ? DP_LOG_ERROR
                             : level == console_bridge::CONSOLE_BRIDGE_LOG_WARN ? DP_LOG_WARNING
                             : level == console_bridge::CONSOLE_BRIDGE_LOG_INFO ? DP_LOG_INFO
                                                                                : DP_LOG_DEBUG;
    dp::log(dp_level, "urdfdom: " + text);
  }
  const std::string &last_error() const { return last_error_; }

 private:
  static std::mutex &mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string last_error_;
};

urdf::ModelInterfaceSharedPtr run_urdfdom(const std::string &xml, const std::string &source) {
  ConsoleCapture capture;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception &e) {
    throw Error(DP_ERR_PARSE, source + ": " + e.what());
  }
  if (!model)
    throw Error(DP_ERR_PARSE,
                source + ": urdfdom rejected the model" +
                    (capture.last_error().empty() ? std::string() : ": " + capture.last_error()));
  return model;
}

Isometry to_isometry(const urdf::Pose &p) {
  Isometry T = Isometry::Identity();
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

JointType to_type(int t, const std::string &joint, const std::string &source) {
  switch (t) {
    case urdf::Joint::FIXED:
      return JointType::fixed;
    case urdf::Joint::REVOLUTE:
      return JointType::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::prismatic;
    case urdf::Joint::FLOATING:
      return JointType::floating;
    case urdf::Joint::PLANAR:
      return JointType::planar;
    default:
      throw Error(DP_ERR_PARSE, source + ": joint " + quote(joint) + " has an unknown type");
  }
}

void convert_limits(const urdf::Joint &uj, UrdfJoint &j, const std::string &source) {
  const std::string who = source + ": joint " + quote(j.name);
  if (uj.limits) {
    j.limits.lower = uj.limits->lower;
    j.limits.upper = uj.limits->upper;
    j.limits.velocity = uj.limits->velocity;
    j.limits.effort = uj.limits->effort;
  }
  const double v[4] = {j.limits.lower, j.limits.upper, j.limits.velocity, j.limits.effort};
  for (double x : v) require(std::isfinite(x), DP_ERR_PARSE, who + ": a limit is not finite");
  require(j.limits.velocity >= 0 && j.limits.effort >= 0, DP_ERR_PARSE,
          who + ": velocity and effort limits must not be negative");
  j.limits.has_position = j.type == JointType::revolute || j.type == JointType::prismatic;
  if (!j.limits.has_position) return;
  require(j.limits.lower <= j.limits.upper, DP_ERR_PARSE,
          who + ": lower limit " + std::to_string(j.limits.lower) + " > upper limit " +
              std::to_string(j.limits.upper));
  if (j.limits.lower == j.limits.upper)
    log(DP_LOG_WARNING, who + ": lower and upper limits are equal (" +
                            std::to_string(j.limits.lower) + "): the joint cannot move");
}

UrdfJoint convert_joint(const urdf::Joint &uj, const RobotModel &m, const std::string &source) {
  UrdfJoint j;
  j.name = uj.name;
  j.type = to_type(uj.type, j.name, source);
  j.parent_link = m.find_link(uj.parent_link_name);
  j.child_link = m.find_link(uj.child_link_name);
  j.origin = to_isometry(uj.parent_to_joint_origin_transform);
  if (j.type != JointType::fixed && j.type != JointType::floating) {
    const Eigen::Vector3d a(uj.axis.x, uj.axis.y, uj.axis.z);
    require(a.allFinite() && a.norm() > 1e-9, DP_ERR_PARSE,
            source + ": joint " + quote(j.name) + " has a zero axis");
    j.axis = a.normalized();
  }
  convert_limits(uj, j, source);
  return j;
}

CollisionShape convert_shape(const urdf::Collision &c, const std::string &link,
                             const std::string &base_dir, const UrdfOptions &options,
                             const std::string &source, bool &keep) {
  CollisionShape s;
  keep = true;
  s.origin = to_isometry(c.origin);
  const std::string who = source + ": link " + quote(link) + ": collision ";
  const urdf::Geometry &g = *c.geometry;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto &b = static_cast<const urdf::Box &>(g);
      s.type = ShapeType::box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto &cy = static_cast<const urdf::Cylinder &>(g);
      s.type = ShapeType::cylinder;
      s.size = Eigen::Vector3d(cy.radius, cy.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::sphere;
      s.size = Eigen::Vector3d(static_cast<const urdf::Sphere &>(g).radius, 0.0, 0.0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto &me = static_cast<const urdf::Mesh &>(g);
      s.type = ShapeType::mesh;
      s.mesh_uri = me.filename;
      s.mesh_scale = Eigen::Vector3d(me.scale.x, me.scale.y, me.scale.z);
      require(s.mesh_scale.allFinite() && s.mesh_scale.minCoeff() > 0, DP_ERR_PARSE,
              who + "mesh " + quote(s.mesh_uri) + " has a scale that is not > 0");
      std::vector<std::string> tried;
      s.mesh_path = resolve_resource(s.mesh_uri, base_dir, options.package_dirs, &tried);
      if (s.mesh_path.empty()) {
        std::string where;
        for (size_t i = 0; i < tried.size() && i < 6; ++i) where += (i ? ", " : "") + tried[i];
        if (tried.size() > 6) where += ", ...";
        const std::string msg =
            who + "mesh " + quote(s.mesh_uri) + " not found (tried " + where + ")";
        if (options.require_meshes)
          throw Error(DP_ERR_IO, msg + "; add the folder holding the package to package_dirs");
        log(DP_LOG_WARNING, msg + "; the shape is dropped");
        keep = false;
      }
      return s;
    }
    default:
      throw Error(DP_ERR_PARSE, who + "geometry of unknown type");
  }
  const int dims = s.type == ShapeType::box ? 3 : s.type == ShapeType::cylinder ? 2 : 1;
  for (int i = 0; i < dims; ++i)
    require(std::isfinite(s.size[i]) && s.size[i] > 0, DP_ERR_PARSE,
            who + "shape has a size that is not > 0");
  return s;
}

}  // namespace

const char *joint_type_name(JointType type) {
  switch (type) {
    case JointType::fixed:
      return "fixed";
    case JointType::revolute:
      return "revolute";
    case JointType::continuous:
      return "continuous";
    case JointType::prismatic:
      return "prismatic";
    case JointType::floating:
      return "floating";
    case JointType::planar:
      return "planar";
  }
  return "unknown";
}

int RobotModel::find_link(const std::string &n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::find_joint(const std::string &n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

RobotModel parse_urdf(const std::string &xml, const std::string &base_dir,
                      const UrdfOptions &options, const std::string &source) {
  const UrdfXml checked = check_urdf_xml(xml, source);
  const urdf::ModelInterfaceSharedPtr um = run_urdfdom(checked.cleaned, source);

  RobotModel m;
  m.name = um->getName();
  m.source = source;
  m.skipped_xacro = checked.skipped_xacro;
  for (const std::string &name : checked.link_names) {
    UrdfLink l;
    l.name = name;
    m.links.push_back(l);
  }
  for (const std::string &name : checked.joint_names) {
    const urdf::JointConstSharedPtr uj = um->getJoint(name);
    require(uj != nullptr, DP_ERR_INTERNAL, source + ": urdfdom lost joint " + quote(name));
    m.joints.push_back(convert_joint(*uj, m, source));
  }
  for (size_t i = 0; i < m.joints.size(); ++i) {
    UrdfJoint &j = m.joints[i];
    m.links[j.child_link].parent_joint = static_cast<int>(i);
    m.links[j.parent_link].child_joints.push_back(static_cast<int>(i));
    const urdf::JointConstSharedPtr uj = um->getJoint(j.name);
    if (uj->mimic) {
      j.mimic.joint = m.find_joint(uj->mimic->joint_name);
      j.mimic.multiplier = uj->mimic->multiplier;
      j.mimic.offset = uj->mimic->offset;
      require(std::isfinite(j.mimic.multiplier) && std::isfinite(j.mimic.offset), DP_ERR_PARSE,
              source + ": joint " + quote(j.name) + ": mimic multiplier or offset not finite");
    }
  }
  for (UrdfLink &l : m.links) {
    if (l.parent_joint < 0) m.root_link = static_cast<int>(&l - m.links.data());
    const urdf::LinkConstSharedPtr ul = um->getLink(l.name);
    require(ul != nullptr, DP_ERR_INTERNAL, source + ": urdfdom lost link " + quote(l.name));
    for (const urdf::CollisionSharedPtr &c : ul->collision_array) {
      if (!c || !c->geometry) continue;
      bool keep = true;
      CollisionShape s = convert_shape(*c, l.name, base_dir, options, source, keep);
      if (keep) l.collision.push_back(std::move(s));
    }
  }
  return m;
}

RobotModel load_urdf(const std::string &path, const UrdfOptions &options) {
  namespace fs = std::filesystem;
  const std::string text = read_input_file(path, "URDF file", input_limit(DP_INPUT_XML));
  const std::string dir = fs::path(path).parent_path().string();
  return parse_urdf(text, dir.empty() ? "." : dir, options, path);
}

}  // namespace dp
