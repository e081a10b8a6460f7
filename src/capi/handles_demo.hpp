// Handle structs behind the opaque dp_demo and dp_ranking types. Both are immutable
// after creation, so const shared ownership is all they need.
#pragma once

#include <memory>

#include "demo/demo.hpp"
#include "demo/ranking.hpp"

struct dp_demo {
  std::shared_ptr<const dp::Demo> demo;
};

struct dp_ranking {
  std::shared_ptr<const dp::Demo> demo;  // the poses the key poses refer to
  dp::Ranking ranking;
};
