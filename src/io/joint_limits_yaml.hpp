// MoveIt's joint_limits.yaml (docs/file-formats.md): per-joint velocity and acceleration
// limits that a URDF lacks or that should override it, and the default scaling factors.
//
// The reader takes exactly the subset of YAML such files use: nested block maps of
// scalars ("key: value", "key:" followed by a more indented map), comments, blank lines,
// an optional "---" document start. Anything else (lists, flow maps, anchors, tabs in
// the indentation, multi-line scalars, duplicate keys) is DP_ERR_PARSE naming the line.
// Keys are checked against MoveIt's: unknown ones are DP_ERR_PARSE naming line and key.
#pragma once

#include <string>
#include <vector>

namespace dp::io {

struct JointLimitsEntry {
  std::string joint;
  int line = 0;               // line of the joint's key in the file (1-based)
  bool has_velocity = false;  // has_velocity_limits: true with max_velocity
  double max_velocity = 0.0;  // rad/s or m/s, > 0
  int velocity_line = 0;
  bool has_acceleration = false;  // has_acceleration_limits: true with max_acceleration
  double max_acceleration = 0.0;  // rad/s^2 or m/s^2, > 0
  int acceleration_line = 0;
};

struct JointLimitsFile {
  std::string source;                    // the file name, for messages
  std::vector<JointLimitsEntry> joints;  // in file order
  // default_velocity_scaling_factor / default_acceleration_scaling_factor, in (0, 1];
  // 1 when absent.
  double default_velocity_scaling = 1.0;
  double default_acceleration_scaling = 1.0;
};

// Parses the text of a joint_limits.yaml; `source` names it in messages
// ("<source>:<line>: ..."). Throws dp::Error: PARSE (syntax outside the subset, unknown
// or duplicate keys, a value of the wrong kind, has_*_limits: true without its max_*),
// NOT_FINITE (.inf, .nan), OUT_OF_RANGE (a limit <= 0, a scaling factor outside (0, 1]).
// Values that MoveIt would ignore (max_velocity without has_velocity_limits: true) and
// keys demoplan does not use (position, jerk, effort limits) are reported with a
// DP_LOG_WARNING or ignored as docs/file-formats.md says.
JointLimitsFile parse_joint_limits_yaml(const std::string &text, const std::string &source);

// Reads and parses a file. Throws dp::Error(DP_ERR_IO) when it cannot be read.
JointLimitsFile read_joint_limits_yaml(const std::string &file);

}  // namespace dp::io
