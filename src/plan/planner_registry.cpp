#include "plan/planner_registry.hpp"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <cctype>
#include <functional>
#include <limits>
#include <utility>

#include "core/error.hpp"
#include "plan/dd_rrt_connect.hpp"

namespace dp::plan {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

template <class P>
Factory make() {
  return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
}

// SORRTstar is left out: Debian 12's OMPL 1.6 leaks about 40 bytes per state of its
// informed sampler at every solve (LeakSanitizer, in the EveryPlanner test), so a cell
// controller planning all day would grow without bound.
const std::vector<std::pair<std::string, Factory>> &table() {
  static const std::vector<std::pair<std::string, Factory>> t = {
      {"DDRRTConnect", make<DDRRTConnect>()},
      {"RRTConnect", make<og::RRTConnect>()},
      {"RRT", make<og::RRT>()},
      {"BiTRRT", make<og::BiTRRT>()},
      {"TRRT", make<og::TRRT>()},
      {"LazyRRT", make<og::LazyRRT>()},
      {"RRTstar", make<og::RRTstar>()},
      {"InformedRRTstar", make<og::InformedRRTstar>()},
      {"RRTsharp", make<og::RRTsharp>()},
      {"RRTXstatic", make<og::RRTXstatic>()},
      {"KPIECE1", make<og::KPIECE1>()},
      {"BKPIECE1", make<og::BKPIECE1>()},
      {"LBKPIECE1", make<og::LBKPIECE1>()},
      {"EST", make<og::EST>()},
      {"BiEST", make<og::BiEST>()},
      {"ProjEST", make<og::ProjEST>()},
      {"SBL", make<og::SBL>()},
      {"STRIDE", make<og::STRIDE>()},
      {"PDST", make<og::PDST>()},
      {"PRM", make<og::PRM>()},
      {"PRMstar", make<og::PRMstar>()},
      {"LazyPRM", make<og::LazyPRM>()},
      {"LazyPRMstar", make<og::LazyPRMstar>()},
      {"SPARS", make<og::SPARS>()},
      {"SPARStwo", make<og::SPARStwo>()},
      {"FMT", make<og::FMT>()},
      {"BFMT", make<og::BFMT>()},
      {"BITstar", make<og::BITstar>()},
      {"ABITstar", make<og::ABITstar>()},
      {"AITstar", make<og::AITstar>()},
      {"RLRT", make<og::RLRT>()},
      {"BiRLRT", make<og::BiRLRT>()},
  };
  return t;
}

std::string fold(const std::string &s) {
  std::string out;
  for (char c : s)
    if (c != '-' && c != '_' && c != ' ')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

const std::vector<std::string> &planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto &e : table()) n.push_back(e.first);
    return n;
  }();
  return names;
}

std::string canonical_planner_name(const std::string &name) {
  const std::string key = fold(name);
  for (const auto &e : table())
    if (fold(e.first) == key) return e.first;
  std::string known;
  for (const auto &n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error(DP_ERR_UNKNOWN_NAME, "unknown planner '" + name + "'; known planners: " + known);
}

ob::PlannerPtr make_planner(const std::string &name, const ob::SpaceInformationPtr &si,
                            std::uint64_t seed) {
  const std::string canon = canonical_planner_name(name);
  for (const auto &e : table()) {
    if (e.first != canon) continue;
    ob::PlannerPtr p = e.second(si);
    if (auto *dd = dynamic_cast<DDRRTConnect *>(p.get()))
      dd->setSeed(static_cast<unsigned long>(seed));
    return p;
  }
  throw Error(DP_ERR_INTERNAL, "planner table lost '" + canon + "'");
}

void configure_problem(const ob::Planner &planner, ob::ProblemDefinition &pdef) {
  if (!planner.getSpecs().optimizingPaths) return;
  auto objective =
      std::make_shared<ob::PathLengthOptimizationObjective>(planner.getSpaceInformation());
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef.setOptimizationObjective(objective);
}

}  // namespace dp::plan
