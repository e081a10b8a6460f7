// Handle struct behind the opaque dp_tracker: a working object, one thread at a time.
#pragma once

#include <memory>

#include "vision/tracker.hpp"

struct dp_tracker {
  std::unique_ptr<dp::vision::Tracker> tracker;
};
