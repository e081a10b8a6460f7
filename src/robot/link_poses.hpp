// Poses of every link of a robot model for one configuration of a chain: what collision
// checking needs (the chain's FK gives only the tool). Joints that are not chain
// variables stay at their rest values (given, or 0 clamped into the limits); mimic
// joints follow their leaders.
#pragma once

#include <vector>

#include "core/pose.hpp"
#include "robot/chain.hpp"
#include "robot/urdf_model.hpp"

namespace dp {

class LinkPoses {
 public:
  // The model is referenced, not copied: it must outlive this object. rest: one value per
  // model joint, or empty for 0 clamped into each joint's limits.
  explicit LinkPoses(const RobotModel &model, std::vector<double> rest = {});

  const RobotModel &model() const { return model_; }

  // Rest values of every model joint, mimic joints applied.
  const std::vector<double> &rest_values() const { return rest_; }
  // values[j] for model joint j with the chain's variables set from q (chain.dof()
  // values, unchecked), mimic joints applied.
  std::vector<double> joint_values(const Chain &chain, const double *q) const;
  // Applies mimic relations in place: value = multiplier * value(leader) + offset.
  void apply_mimic(std::vector<double> &values) const;

  // root_T_link for every link (model.links order) from per-joint values.
  void from_root(const std::vector<double> &values, std::vector<Isometry> &out) const;
  // frame_T_link: as from_root, re-expressed in link `frame`'s frame and then moved by
  // world_T_frame (e.g. the chain's base placed in a scene).
  void in_world(const std::vector<double> &values, int frame, const Isometry &world_T_frame,
                std::vector<Isometry> &out) const;

 private:
  const RobotModel &model_;
  std::vector<int> order_;  // joints, parents before children
  std::vector<double> rest_;
};

// The transform a joint adds for `value` (rad or m): origin * motion.
Isometry joint_transform(const UrdfJoint &joint, double value);

}  // namespace dp
