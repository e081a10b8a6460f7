// A robot model read from URDF: the link tree, joints with limits and mimic relations,
// and collision geometry descriptions with mesh files already resolved. Immutable once
// loaded; chains (robot/chain.hpp) are built from it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace dp {

enum class JointType { fixed, revolute, continuous, prismatic, floating, planar };

// Name as URDF spells it ("revolute", ...), for messages.
const char *joint_type_name(JointType type);

struct JointLimits {
  bool has_position = false;  // false for continuous (and fixed) joints
  double lower = 0.0;         // rad or m
  double upper = 0.0;
  double velocity = 0.0;  // rad/s or m/s; 0 when the URDF gives none
  double effort = 0.0;    // N m or N; 0 when the URDF gives none
};

// value = multiplier * value(joint) + offset.
struct Mimic {
  int joint = -1;  // index of the leading joint; -1: no mimic
  double multiplier = 1.0;
  double offset = 0.0;
};

struct UrdfJoint {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;
  int child_link = -1;
  Isometry origin = Isometry::Identity();           // parent link frame -> joint (= child) frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in the joint frame
  JointLimits limits;
  Mimic mimic;
  bool moves() const { return type != JointType::fixed; }
};

enum class ShapeType { box, cylinder, sphere, mesh };

struct CollisionShape {
  ShapeType type = ShapeType::box;
  Isometry origin = Isometry::Identity();  // link frame -> shape frame
  // box: x, y, z edge lengths; cylinder: radius, length (along z), 0; sphere: radius, 0, 0.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string mesh_uri;   // the filename attribute as written
  std::string mesh_path;  // the resolved file ("" when it could not be resolved)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

struct UrdfLink {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  std::vector<int> child_joints;
  std::vector<CollisionShape> collision;
};

struct RobotModel {
  std::string name;
  std::string source;  // the file read, or "<string>"
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  int root_link = 0;
  size_t skipped_xacro = 0;  // xacro:* elements removed before parsing

  // Index by name, or -1.
  int find_link(const std::string &name) const;
  int find_joint(const std::string &name) const;
};

struct UrdfOptions {
  // Folders searched, in order, for package://<pkg>/<rest>: <dir>/<pkg>/<rest>, or
  // <dir>/<rest> when <dir> itself is named <pkg>. The URDF's folder and its ancestors
  // are searched after them (which finds a package the URDF lives in).
  std::vector<std::string> package_dirs;
  // A mesh file that cannot be found is DP_ERR_IO when true; when false it is dropped
  // from the link's collision geometry with a warning (for kinematics-only use).
  bool require_meshes = true;
};

// Parses URDF text. base_dir resolves relative mesh paths and starts the package search
// ("" = none). Throws PARSE (malformed XML or URDF, unexpanded xacro, missing links,
// cycles, several roots, bad mimic), UNSUPPORTED (a mesh path scheme other than
// package:// or file://), IO (a mesh that cannot be found, when required).
RobotModel parse_urdf(const std::string &xml, const std::string &base_dir,
                      const UrdfOptions &options, const std::string &source = "<string>");

// Reads and parses a URDF file. Throws IO for an unreadable file, then as parse_urdf.
RobotModel load_urdf(const std::string &path, const UrdfOptions &options);

}  // namespace dp
