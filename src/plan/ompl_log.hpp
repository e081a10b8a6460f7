// OMPL prints to stderr through a process-wide output handler; a library must not. The
// first Se3Setup (or planning call) replaces that handler, once, with one that forwards
// to dp::log
// (the library's only log sink): OMPL's errors and warnings keep their level, its
// chatty per-solve information becomes DP_LOG_DEBUG.
#pragma once

namespace dp::plan {

void route_ompl_log_once();

}  // namespace dp::plan
