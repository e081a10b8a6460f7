#include "robot/link_poses.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <utility>

#include "core/error.hpp"

namespace dp {

Isometry joint_transform(const UrdfJoint &joint, double value) {
  switch (joint.type) {
    case JointType::revolute:
    case JointType::continuous:
      return joint.origin * Eigen::AngleAxisd(value, joint.axis);
    case JointType::prismatic:
      return joint.origin * Eigen::Translation3d(value * joint.axis);
    default:
      return joint.origin;  // fixed; floating and planar stay at their origin
  }
}

LinkPoses::LinkPoses(const RobotModel &model, std::vector<double> rest)
    : model_(model), rest_(std::move(rest)) {
  if (rest_.empty()) {
    rest_.assign(model.joints.size(), 0.0);
    for (size_t j = 0; j < rest_.size(); ++j) {
      const JointLimits &l = model.joints[j].limits;
      if (l.has_position) rest_[j] = std::clamp(0.0, l.lower, l.upper);
    }
  }
  require(rest_.size() == model.joints.size(), DP_ERR_INTERNAL,
          "rest values do not match the joints");
  apply_mimic(rest_);
  // Breadth-first from the root: every joint comes after the joint above its parent.
  std::vector<int> links{model.root_link};
  for (size_t k = 0; k < links.size(); ++k)
    for (int j : model.links[links[k]].child_joints) {
      order_.push_back(j);
      links.push_back(model.joints[j].child_link);
    }
}

void LinkPoses::apply_mimic(std::vector<double> &values) const {
  for (size_t j = 0; j < model_.joints.size(); ++j) {
    const Mimic &m = model_.joints[j].mimic;
    if (m.joint >= 0) values[j] = m.multiplier * values[m.joint] + m.offset;
  }
}

std::vector<double> LinkPoses::joint_values(const Chain &chain, const double *q) const {
  std::vector<double> v = rest_;
  for (int i = 0; i < chain.dof(); ++i) v[chain.variables[i].model_joint] = q[i];
  apply_mimic(v);
  return v;
}

void LinkPoses::from_root(const std::vector<double> &values, std::vector<Isometry> &out) const {
  out.assign(model_.links.size(), Isometry::Identity());
  for (int j : order_) {
    const UrdfJoint &joint = model_.joints[j];
    out[joint.child_link] = out[joint.parent_link] * joint_transform(joint, values[j]);
  }
}

void LinkPoses::in_world(const std::vector<double> &values, int frame,
                         const Isometry &world_T_frame, std::vector<Isometry> &out) const {
  from_root(values, out);
  const Isometry world_T_root = world_T_frame * out[frame].inverse();
  for (Isometry &T : out) T = world_T_root * T;
}

}  // namespace dp
