// Planners by name: our DDRRTConnect and OMPL's single-threaded geometric planners, so a
// user (or the benchmark) can pick a baseline with a string. Multi-threaded planners
// (pRRT, pSBL, CForest) are left out because a PoseValidity is called from one thread at
// a time; planners that need extra inputs (TSRRT, VFRRT, XXL, QRRT) are left out too, and
// so are LazyLBTRRT (OMPL 1.5.2 fails an assertion in LPAstarOnGraph on SE(3) problems)
// SST (it propagates randomly and never reaches a goal state exactly) and LBTRRT (it
// reports its solution only when its termination condition fires, so it always spends
// the whole budget, and it polls that condition too rarely to honour a deadline).
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dp::plan {

// Canonical names in a stable order; DDRRTConnect first.
const std::vector<std::string> &planner_names();

// Case-insensitive, ignores '-', '_' and spaces ("dd-rrt-connect" -> "DDRRTConnect").
// Throws dp::Error(DP_ERR_UNKNOWN_NAME) listing the known names.
std::string canonical_planner_name(const std::string &name);

// A new planner of that name over si. DDRRTConnect gets `seed`; OMPL planners sample
// through the space (seed those streams with Se3Setup::seed_samplers) but may draw other
// random numbers from OMPL's global generator.
ompl::base::PlannerPtr make_planner(const std::string &name,
                                    const ompl::base::SpaceInformationPtr &si, std::uint64_t seed);

// Prepares pdef for the planner: optimizing planners get a path-length objective whose
// threshold any path meets, so they return their first solution instead of spending the
// whole budget improving it (our post-processing shortens paths afterwards).
void configure_problem(const ompl::base::Planner &planner, ompl::base::ProblemDefinition &pdef);

}  // namespace dp::plan
