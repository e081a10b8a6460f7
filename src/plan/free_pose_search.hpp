// The nearest collision-free pose to a colliding one (a demonstration key pose that
// touches the obstacle because the hand pressed the part against it, or tracking noise).
// The paper takes "the nearest collision-free random pose"; we search the neighbourhood
// outward instead: shells of growing radius, each probed with the 12 axis moves (6
// translations, 6 rotations about the part's axes) and filled with seeded random
// perturbations of position and rotation whose size is measured by the planning
// distance |dp| + L theta; we stop at the first shell with a free pose, keeping its
// closest free sample. Deterministic for a given seed.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "core/stop_check.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {

struct FreePoseSearchOptions {
  double first_radius = 1e-3;  // outer radius of the first shell (distance units, m)
  double growth = 1.5;         // ratio of consecutive shell radii
  double max_radius = 0.02;    // give up beyond this (distance units, m)
  int samples_per_shell = 32;
};

// Throws dp::Error(DP_ERR_OUT_OF_RANGE) naming the bad field.
void validate_options(const FreePoseSearchOptions &options);

struct FreePoseSearchResult {
  bool found = false;
  bool stopped = false;  // the stop check ended the search
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double distance = 0;  // |dp| + L theta from the original pose
  double translation_m = 0;
  double rotation_rad = 0;
  int shells = 0;  // shells searched
};

// Searches around `pose` (which the caller found invalid or out of bounds).
FreePoseSearchResult find_free_pose_near(const Se3Setup &setup, const Eigen::Isometry3d &pose,
                                         std::uint64_t seed, const FreePoseSearchOptions &options,
                                         const StopCheck &stop);

}  // namespace dp::plan
