// What the C entry points record in a dp_trajectory for its files (robot, chain, limits,
// scaling), and how they resolve the limits a def gives or leaves to the robot.
#pragma once

#include "capi/handles_robot.hpp"

namespace dp::capi {

// Acceleration limit of chain variable k from the robot's joint_limits file; 0: none.
double chain_acceleration(const dp_robot &robot, size_t k);

// Robot name, base and tip links and tool frame of the robot's chain.
void fill_chain_info(const dp_robot &robot, TrajectoryInfo &info);

// The limits per chain joint into info (max_velocity, max_acceleration and where each
// came from): the def's arrays (checked finite and > 0, naming the joint), else the
// robot's; a joint without acceleration limit takes *default_acceleration, or throws
// NULL_POINTER naming it when default_acceleration is NULL.
void resolve_limits(const dp_robot &robot, const double *def_velocity,
                    const double *def_acceleration, const double *default_acceleration,
                    TrajectoryInfo &info);

// Checks the scaling factors (0, 1], records them and puts the scaled limits into o.
void apply_scaling(double velocity_scaling, double acceleration_scaling, TrajectoryInfo &info,
                   TimingOptions &o);

}  // namespace dp::capi
