// The tuning parameters of object planning: research knobs that a user reaches by name
// (dp_plan_def_set_param, demoplan plan --param, Python plan_object(params=...)) rather
// than as stable options, each with its range and default defined here once. The
// planner's own validation checks these values through check_plan_param, so a range
// cannot differ between the named call and the planning call.
#pragma once

#include <cstddef>
#include <string>

namespace dp::plan {

struct PlanParam {
  const char *name;
  const char *description;  // unit and meaning, one line
  double min_value;
  double max_value;      // DBL_MAX: any finite value
  bool min_exclusive;    // the minimum itself is refused
  bool integer;          // whole numbers only
  double default_value;  // from plan_defaults.hpp
};

// The table, in a fixed order (dp_plan_param_info's index).
const PlanParam *plan_params(std::size_t *count);

// The parameter called `name`, or nullptr.
const PlanParam *find_plan_param(const std::string &name);

// "budget_growth, checks_per_second, ..." for messages about unknown names.
std::string plan_param_names();

// Throws NOT_FINITE for NaN or an infinity, OUT_OF_RANGE naming the range for a value
// outside it or a fraction where a whole number is needed.
void check_plan_param(const PlanParam &p, double value);
void check_plan_param(const char *name, double value);  // name must be in the table

}  // namespace dp::plan
