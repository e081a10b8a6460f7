// Process-wide log sink: the only global state of the library.
#pragma once

#include <string>

#include "demoplan.h"

namespace dp {

void set_log_sink(dp_log_fn fn, void *user, int32_t min_level);
// Delivers a message to the sink if one is installed and level >= its minimum.
void log(int32_t level, const std::string &message);

}  // namespace dp
