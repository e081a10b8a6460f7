// Pose CSV reader (DESIGN.md "Pose CSV"): a header row names the columns; position as
// x,y,z or x_mm,y_mm,z_mm; orientation as qw..qz, roll..yaw, roll_deg..yaw_deg or
// r11..r33; optional t and confidence (0..1). Other columns are ignored.
#pragma once

#include <string>

#include "demo/demo.hpp"

namespace dp {

// Reads and validates a pose CSV into a demonstration. Throws dp::Error with the file,
// row (1-based, as an editor shows it) and column in the message.
Demo load_pose_csv(const std::string &path);

// Parses CSV text (the file's content); `source` names it in messages.
Demo parse_pose_csv(const std::string &text, const std::string &source);

}  // namespace dp
