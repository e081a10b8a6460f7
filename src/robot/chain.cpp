#include "robot/chain.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace dp {
namespace {

std::string quote(const std::string &s) { return "'" + s + "'"; }

int require_link(const RobotModel &model, const std::string &name, const char *role) {
  const int i = model.find_link(name);
  if (i >= 0) return i;
  std::string known;
  for (size_t k = 0; k < model.links.size() && k < 40; ++k)
    known += (k ? ", " : "") + model.links[k].name;
  if (model.links.size() > 40) known += ", ...";
  throw Error(DP_ERR_UNKNOWN_NAME, std::string(role) + " link " + quote(name) +
                                       " is not a link of robot " + quote(model.name) +
                                       " (links: " + known + ")");
}

// Joints from the root down to `link`, root first.
std::vector<int> joints_from_root(const RobotModel &model, int link) {
  std::vector<int> path;
  for (int l = link; model.links[l].parent_joint >= 0;
       l = model.joints[model.links[l].parent_joint].parent_link)
    path.push_back(model.links[l].parent_joint);
  std::reverse(path.begin(), path.end());
  return path;
}

int axis_index(const Eigen::Vector3d &a) {
  for (int i = 0; i < 3; ++i)
    if (a[i] == 1.0 && a[(i + 1) % 3] == 0.0 && a[(i + 2) % 3] == 0.0) return i;
  return -1;
}

// Accumulates fixed transforms and emits moving joints in FK order.
class Builder {
 public:
  Builder(const RobotModel &model, Chain &chain) : model_(model), chain_(chain) {}

  // Crosses joint j from parent to child (down) or child to parent (up).
  void cross(int j, bool down) {
    const UrdfJoint &joint = model_.joints[j];
    require(joint.type != JointType::floating && joint.type != JointType::planar,
            DP_ERR_UNSUPPORTED,
            "joint " + quote(joint.name) + " on the chain " + chain_.base + " -> " + chain_.tip +
                " is " + joint_type_name(joint.type) +
                "; chains support revolute, continuous, prismatic and fixed joints");
    if (down) pending_ = pending_ * joint.origin;
    if (joint.moves()) emit(j, down ? 1.0 : -1.0);
    if (!down) pending_ = pending_ * joint.origin.inverse();
  }

  void finish() { chain_.tip_fixed = pending_; }

 private:
  void emit(int j, double sign) {
    const UrdfJoint &joint = model_.joints[j];
    require(chain_.joint_count < max_chain_joints, DP_ERR_UNSUPPORTED,
            "the chain " + chain_.base + " -> " + chain_.tip + " has more than " +
                std::to_string(max_chain_joints) + " moving joints");
    int leader = j;
    double multiplier = sign, offset = 0.0;
    if (joint.mimic.joint >= 0) {
      leader = joint.mimic.joint;
      multiplier = sign * joint.mimic.multiplier;
      offset = sign * joint.mimic.offset;
    }
    ChainJoint &c = chain_.joints[chain_.joint_count++];
    c.before_rotation = pending_.linear();
    c.before_translation = pending_.translation();
    c.axis = joint.axis;
    // A negative coordinate axis becomes the positive one with the value negated.
    for (int i = 0; i < 3; ++i) {
      if (c.axis[i] == -1.0 && c.axis[(i + 1) % 3] == 0.0 && c.axis[(i + 2) % 3] == 0.0) {
        c.axis = -c.axis;
        multiplier = -multiplier;
        offset = -offset;
      }
    }
    c.axis_index = axis_index(c.axis);
    c.prismatic = joint.type == JointType::prismatic;
    c.multiplier = multiplier;
    c.offset = offset;
    c.model_joint = j;
    c.variable = variable_of(leader);
    pending_ = Isometry::Identity();
  }

  int variable_of(int model_joint) {
    for (size_t i = 0; i < chain_.variables.size(); ++i)
      if (chain_.variables[i].model_joint == model_joint) return static_cast<int>(i);
    require(chain_.variables.size() < static_cast<size_t>(max_chain_joints), DP_ERR_UNSUPPORTED,
            "the chain " + chain_.base + " -> " + chain_.tip + " has more than " +
                std::to_string(max_chain_joints) + " joint variables");
    const UrdfJoint &joint = model_.joints[model_joint];
    ChainVariable v;
    v.name = joint.name;
    v.model_joint = model_joint;
    v.type = joint.type;
    v.limits = joint.limits;
    chain_.variables.push_back(v);
    return static_cast<int>(chain_.variables.size() - 1);
  }

  const RobotModel &model_;
  Chain &chain_;
  Isometry pending_ = Isometry::Identity();
};

}  // namespace

void Chain::set_tool(const Isometry &tip_T_tool) {
  tool = tip_T_tool;
  const Isometry after = tip_fixed * tool;
  after_rotation = after.linear();
  after_translation = after.translation();
}

std::string Chain::variable_list() const {
  std::string s;
  for (size_t i = 0; i < variables.size(); ++i) s += (i ? ", " : "") + variables[i].name;
  return s;
}

Chain make_chain(const RobotModel &model, const std::string &base, const std::string &tip,
                 const Isometry &tip_T_tool) {
  const int b = require_link(model, base, "base");
  const int t = require_link(model, tip, "tip");
  Chain chain;
  chain.base = base;
  chain.tip = tip;
  // Drop the common prefix of both root paths: what remains goes up from the base to the
  // common ancestor, then down to the tip.
  const std::vector<int> up = joints_from_root(model, b), down = joints_from_root(model, t);
  size_t common = 0;
  while (common < up.size() && common < down.size() && up[common] == down[common]) ++common;
  Builder builder(model, chain);
  for (size_t i = up.size(); i > common; --i) builder.cross(up[i - 1], false);
  for (size_t i = common; i < down.size(); ++i) builder.cross(down[i], true);
  builder.finish();
  chain.set_tool(tip_T_tool);
  return chain;
}

void check_joint_vector(const Chain &chain, const double *q, size_t n, bool within_limits,
                        const std::string &what) {
  require(q != nullptr || n == 0, DP_ERR_NULL_POINTER, what + " is NULL");
  if (n != static_cast<size_t>(chain.dof()))
    throw Error(DP_ERR_INVALID_ARGUMENT, what + " has " + std::to_string(n) +
                                             " values; the chain " + chain.base + " -> " +
                                             chain.tip + " has " + std::to_string(chain.dof()) +
                                             " joints (" + chain.variable_list() + ")");
  require_finite(q, n, what);
  if (!within_limits) return;
  for (size_t i = 0; i < n; ++i) {
    const JointLimits &l = chain.variables[i].limits;
    if (!l.has_position) continue;
    constexpr double margin = 1e-9;
    if (q[i] < l.lower - margin || q[i] > l.upper + margin)
      throw Error(DP_ERR_OUT_OF_RANGE,
                  what + "[" + std::to_string(i) + "] (" + chain.variables[i].name + ") is " +
                      std::to_string(q[i]) + ", outside its limits [" + std::to_string(l.lower) +
                      ", " + std::to_string(l.upper) + "]");
  }
}

}  // namespace dp
