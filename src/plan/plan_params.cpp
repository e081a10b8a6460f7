// The table of tuning parameters (plan_params.hpp) and the check of a value against it.
#include "plan/plan_params.hpp"

#include <cfloat>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "plan/plan_defaults.hpp"

namespace dp::plan {
namespace {

constexpr double kAny = DBL_MAX;

const PlanParam kParams[] = {
    {"first_try_time", "s: budget of the first, unguided try and of the first attempt on a segment",
     0, kAny, true, false, defaults::first_try_time},
    {"budget_growth",
     "factor by which a failing segment's attempt budget grows, up to segment_time", 1, 1000, false,
     false, defaults::budget_growth},
    {"split_try_time",
     "s: attempt on a segment with an unused candidate before it is inserted; 0: at once", 0, kAny,
     false, false, defaults::split_try_time},
    {"range",
     "planning distance units: extension step of planners with a range; 0: the planner's own", 0,
     kAny, false, false, defaults::range},
    {"checks_per_second",
     "collision checks per budget second; > 0 makes budgets counts of checks (reproducible); 0: "
     "seconds",
     0, kAny, false, false, 0},
    {"max_step_m", "m: extra cap on the translation between checked poses; 0: none", 0, kAny, false,
     false, 0},
    {"max_step_rad", "rad: extra cap on the rotation between checked poses; 0: none", 0, kAny,
     false, false, 0},
    {"rotation_length",
     "m per rad: L of the planning distance |dp| + L angle; 0: the part's radius", 0, kAny, false,
     false, 0},
    {"max_candidates", "ranked key poses taken as candidates, best first; 0: no limit", 0,
     4294967295.0, false, true, static_cast<double>(defaults::max_candidates)},
    {"min_separation_s", "s: a ranked pose this close in time to a candidate taken is passed over",
     0, kAny, false, false, defaults::min_separation_s},
    {"free_pose_radius",
     "planning distance units: search radius for a free pose around a colliding candidate", 0, kAny,
     true, false, defaults::free_pose_radius},
};

std::string range_text(const PlanParam &p) {
  std::ostringstream m;
  if (p.max_value == kAny) {
    m << (p.min_exclusive ? "> " : ">= ") << p.min_value;
  } else {
    m << "in " << (p.min_exclusive ? "(" : "[") << p.min_value << ", " << p.max_value << "]";
  }
  if (p.integer) m << ", a whole number";
  return m.str();
}

}  // namespace

const PlanParam *plan_params(std::size_t *count) {
  *count = sizeof kParams / sizeof kParams[0];
  return kParams;
}

const PlanParam *find_plan_param(const std::string &name) {
  for (const PlanParam &p : kParams)
    if (name == p.name) return &p;
  return nullptr;
}

std::string plan_param_names() {
  std::string names;
  for (const PlanParam &p : kParams) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

void check_plan_param(const PlanParam &p, double value) {
  require(std::isfinite(value), DP_ERR_NOT_FINITE,
          std::string(p.name) + " must be finite, got " + (std::isnan(value) ? "NaN" : "infinity"));
  const bool above = p.min_exclusive ? value > p.min_value : value >= p.min_value;
  const bool whole = !p.integer || std::floor(value) == value;
  if (above && value <= p.max_value && whole) return;
  std::ostringstream m;
  m << p.name << " = " << value << " must be " << range_text(p) << " (" << p.description << ")";
  throw Error(DP_ERR_OUT_OF_RANGE, m.str());
}

void check_plan_param(const char *name, double value) {
  const PlanParam *p = find_plan_param(name);
  require(p != nullptr, DP_ERR_INTERNAL, std::string("no tuning parameter ") + name);
  check_plan_param(*p, value);
}

}  // namespace dp::plan
