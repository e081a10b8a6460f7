#include "robot/joint_planner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "plan/dd_rrt_connect.hpp"
#include "plan/ompl_log.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace dp {

bool segment_valid(const std::vector<double> &a, const std::vector<double> &b, double resolution,
                   const ConfigValid &valid) {
  double largest = 0;
  for (size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / resolution)));
  std::vector<double> q(a.size());
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    for (size_t i = 0; i < a.size(); ++i) q[i] = a[i] + t * (b[i] - a[i]);
    if (!valid(q.data())) return false;
  }
  return true;
}

namespace {

// Greedy shortcut: from each kept waypoint jump to the farthest later one that a valid
// straight segment reaches.
std::vector<std::vector<double>> shortcut(const std::vector<std::vector<double>> &path,
                                          double resolution, const ConfigValid &valid,
                                          const std::function<bool()> &stop) {
  std::vector<std::vector<double>> out{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t next = i + 1;
    for (size_t j = path.size() - 1; j > i + 1 && !stop(); --j)
      if (segment_valid(path[i], path[j], resolution, valid)) {
        next = j;
        break;
      }
    out.push_back(path[next]);
    i = next;
  }
  return out;
}

}  // namespace

JointPlan plan_joint_path(const std::vector<double> &a, const std::vector<double> &b,
                          const ConfigValid &valid, const JointPlanOptions &options,
                          const std::function<bool()> &stop) {
  const size_t n = a.size();
  require(n > 0 && b.size() == n && options.lower.size() == n && options.upper.size() == n,
          DP_ERR_INVALID_ARGUMENT, "joint planning: sizes of the configurations and bounds differ");
  plan::route_ompl_log_once();
  JointPlan out;
  // The straight segment first: often enough, and then exactly the shortest path.
  if (segment_valid(a, b, options.resolution, valid)) {
    out.status = JointPlanStatus::solved;
    out.waypoints = {a, b};
    return out;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (size_t i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned>(i), std::min({options.lower[i], a[i], b[i]}));
    // OMPL needs a non-empty interval even for a joint that cannot move.
    bounds.setHigh(static_cast<unsigned>(i),
                   std::max({options.upper[i], a[i], b[i], bounds.low[i] + 1e-9}));
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&valid](const ob::State *s) {
    return valid(s->as<ob::RealVectorStateSpace::StateType>()->values);
  });
  si->setStateValidityCheckingResolution(
      std::min(0.5, options.resolution / std::max(space->getMaximumExtent(), 1e-9)));
  si->setup();
  ob::ScopedState<> start(space), goal(space);
  for (size_t i = 0; i < n; ++i) {
    start[static_cast<unsigned>(i)] = a[i];
    goal[static_cast<unsigned>(i)] = b[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<plan::DDRRTConnect>(si);
  planner->setSeed(static_cast<unsigned long>(options.random_seed));
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status =
      planner->solve(ob::PlannerTerminationCondition([&stop] { return stop(); }));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.status = stop() ? JointPlanStatus::stopped : JointPlanStatus::failed;
    return out;
  }
  auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<std::vector<double>> raw;
  for (const ob::State *s : path->getStates()) {
    const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    raw.emplace_back(v, v + n);
  }
  out.waypoints = shortcut(raw, options.resolution, valid, stop);
  out.status = JointPlanStatus::solved;
  return out;
}

}  // namespace dp
