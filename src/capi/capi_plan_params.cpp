// C entry points of the named tuning parameters of dp_plan_def (plan/plan_params.hpp has
// their ranges and defaults): the query of names and ranges, and set/get by name. The
// values live in the def's own fields, so a def set by name and one set field by field
// are the same to dp_plan_object.
#include <cstddef>
#include <cstring>

#include "capi/barrier.hpp"
#include "capi/def_sizes.hpp"
#include "plan/plan_params.hpp"

using dp::Error;
using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

// Where each parameter lives in dp_plan_def.
struct ParamField {
  const char *name;
  std::size_t offset;
  bool is_uint32;  // else double
};

const ParamField kFields[] = {
    {"first_try_time", offsetof(dp_plan_def, first_try_time), false},
    {"budget_growth", offsetof(dp_plan_def, budget_growth), false},
    {"split_try_time", offsetof(dp_plan_def, split_try_time), false},
    {"range", offsetof(dp_plan_def, range), false},
    {"checks_per_second", offsetof(dp_plan_def, checks_per_second), false},
    {"max_step_m", offsetof(dp_plan_def, max_step_m), false},
    {"max_step_rad", offsetof(dp_plan_def, max_step_rad), false},
    {"rotation_length", offsetof(dp_plan_def, rotation_length), false},
    {"max_candidates", offsetof(dp_plan_def, max_candidates), true},
    {"min_separation_s", offsetof(dp_plan_def, min_separation_s), false},
    {"free_pose_radius", offsetof(dp_plan_def, free_pose_radius), false},
};

// The parameter and its field; UNKNOWN_NAME listing the names, BAD_STRUCT_SIZE when the
// caller's def (an older header's) is too small to hold the field.
const ParamField &field_of(const dp_plan_def &def, const char *name,
                           const dp::plan::PlanParam **param) {
  *param = dp::plan::find_plan_param(name);
  if (!*param)
    throw Error(DP_ERR_UNKNOWN_NAME, std::string("unknown tuning parameter '") + name +
                                         "' (known: " + dp::plan::plan_param_names() + ")");
  for (const ParamField &f : kFields)
    if (std::strcmp(f.name, name) == 0) {
      const std::size_t end = f.offset + (f.is_uint32 ? sizeof(uint32_t) : sizeof(double));
      dp::capi::check_struct_size(def.struct_size, dp::capi::plan_def_v1_size, sizeof(dp_plan_def),
                                  "def");
      dp::require(def.struct_size >= end, DP_ERR_BAD_STRUCT_SIZE,
                  std::string("def->struct_size ") + std::to_string(def.struct_size) +
                      " is too small to hold " + name + " (a def from an older header)");
      return f;
    }
  throw Error(DP_ERR_INTERNAL, std::string("tuning parameter ") + name + " has no field");
}

}  // namespace

extern "C" {

size_t dp_plan_param_count(void) {
  std::size_t n = 0;
  dp::plan::plan_params(&n);
  return n;
}

dp_status dp_plan_param_info(size_t i, dp_param_info *out) {
  return guard(__func__, [&] {
    require_ptr(out, "out");
    std::size_t n = 0;
    const dp::plan::PlanParam *params = dp::plan::plan_params(&n);
    dp::require(i < n, DP_ERR_OUT_OF_RANGE,
                "parameter " + std::to_string(i) + " is out of range (there are " +
                    std::to_string(n) + ")");
    const dp::plan::PlanParam &p = params[i];
    *out = dp_param_info{p.name,         p.description,           p.min_value,
                         p.max_value,    p.min_exclusive ? 1 : 0, p.integer ? 1 : 0,
                         p.default_value};
  });
}

dp_status dp_plan_def_set_param(dp_plan_def *def, const char *name, double value) {
  return guard(__func__, [&] {
    require_ptr(def, "def");
    require_ptr(name, "name");
    const dp::plan::PlanParam *param = nullptr;
    const ParamField &f = field_of(*def, name, &param);
    dp::plan::check_plan_param(*param, value);
    char *at = reinterpret_cast<char *>(def) + f.offset;
    if (f.is_uint32) {
      const uint32_t v = static_cast<uint32_t>(value);
      std::memcpy(at, &v, sizeof v);
    } else {
      std::memcpy(at, &value, sizeof value);
    }
  });
}

dp_status dp_plan_def_get_param(const dp_plan_def *def, const char *name, double *value) {
  return guard(__func__, [&] {
    require_ptr(def, "def");
    require_ptr(name, "name");
    require_ptr(value, "value");
    const dp::plan::PlanParam *param = nullptr;
    const ParamField &f = field_of(*def, name, &param);
    const char *at = reinterpret_cast<const char *>(def) + f.offset;
    if (f.is_uint32) {
      uint32_t v = 0;
      std::memcpy(&v, at, sizeof v);
      *value = v;
    } else {
      std::memcpy(value, at, sizeof *value);
    }
  });
}

}  // extern "C"
