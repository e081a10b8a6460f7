// DD-RRT-Connect: RRT-Connect (Kuffner and LaValle 2000) with the dynamic-domain
// sampling of Yershova, Jaillet, Simeon and LaValle (ICRA 2005), as an OMPL planner
// usable in any geometric setup.
//
// Each tree node has a domain radius, infinite at first. A random sample is kept only
// if it lies within the radius of its nearest node, so nodes on the obstacle boundary
// stop attracting samples from the far side of the obstacle (their Voronoi regions are
// mostly unreachable) while the frontier keeps exploring.
//
// Two trees: a sample goes to the first tree, alternating, whose dynamic domain holds
// it; the other tree then tries to connect to the new node, as in RRT-Connect. (Giving
// each tree its own turn would stall a tree that lies inside a narrow passage: all its
// nodes are boundary nodes, so almost every sample would be rejected for it.) After
// 256 rejections in a row the sample is kept anyway, so the planner degrades to
// RRT-Connect, never to a standstill.
//
// Variant (adaptive, Jaillet et al. IROS 2005): when an extension from a node fails
// (collision), an unbounded node gets radius R = domain_radius, a bounded one shrinks
// by (1 - alpha), floored at R / 10 so it can still grow a little; a successful
// extension from a bounded node grows it by (1 + alpha). alpha = 0 is the original
// DD-RRT (radius R on first failure, never changed afterwards). Failures of the connect
// phase count too: they also reveal a boundary node.
//
// Goal bias: with probability goal_bias the extension targets a root of the other tree
// (no domain test), a cheap try at the straight line.
//
// Randomness comes from a per-planner Rng seeded with the "seed" parameter (default 0)
// and a SeededStateSampler, so a planner's result depends only on its seed and problem,
// not on OMPL's process-wide seed or on other planners. clear() restarts the stream.
// (For spaces SeededStateSampler does not cover, the space's own sampler is used and
// the global OMPL seed decides.) The ptc is checked before every sample, every rejected
// sample and every connect step; edge checks of a Se3Setup are interruptible too.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/rng.hpp"

namespace dp::plan {

class DDRRTConnect : public ompl::base::Planner {
 public:
  explicit DDRRTConnect(const ompl::base::SpaceInformationPtr &si);
  ~DDRRTConnect() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData &data) const override;

  // Extension step (distance units). 0 = auto: 0.2 of the space's maximum extent.
  void setRange(double range);
  double getRange() const { return range_; }
  // R. 0 = auto: 2 x range.
  void setDomainRadius(double radius);
  double getDomainRadius() const { return domain_radius_; }
  void setGoalBias(double bias);
  double getGoalBias() const { return goal_bias_; }
  // Adaptive factor in [0, 1); 0 = non-adaptive DD-RRT.
  void setAlpha(double alpha);
  double getAlpha() const { return alpha_; }
  void setSeed(unsigned long seed);
  unsigned long getSeed() const { return seed_; }

  struct Stats {
    std::uint64_t iterations = 0;
    std::uint64_t rejected_samples = 0;   // outside both trees' domains
    std::uint64_t forced_samples = 0;     // kept after kMaxRejections rejections
    std::uint64_t failed_extensions = 0;  // extend or connect steps that hit an obstacle
    std::uint64_t bounded_nodes = 0;      // nodes whose radius is finite
    std::size_t start_nodes = 0, goal_nodes = 0;
  };
  Stats stats() const;

 private:
  struct Node {
    ompl::base::State *state = nullptr;
    Node *parent = nullptr;
    const ompl::base::State *root = nullptr;
    double radius = std::numeric_limits<double>::infinity();
  };
  using Tree = std::shared_ptr<ompl::NearestNeighbors<Node *>>;
  enum class Grow { trapped, advanced, reached };
  static constexpr int kMaxRejections = 256;

  Grow extend(Tree &tree, bool start_tree, Node *near, const ompl::base::State *target,
              Node **added);
  void on_failure(Node *node);
  void on_success(Node *node);
  bool sample_target(bool first_start, const ompl::base::PlannerTerminationCondition &ptc,
                     ompl::base::State *out, bool *use_start, Node **near);
  void add_root(Tree &tree, const ompl::base::State *s);
  void free_memory();
  double node_distance(const Node *a, const Node *b) const;

  double range_ = 0.0, domain_radius_ = 0.0, goal_bias_ = 0.05, alpha_ = 0.1;
  double range_used_ = 0.0, radius_used_ = 0.0;  // resolved auto values
  unsigned long seed_ = 0;
  Rng rng_own_;
  ompl::base::StateSamplerPtr sampler_;
  Tree start_, goal_;
  std::vector<Node *> roots_start_, roots_goal_;
  bool start_turn_ = true;  // which tree grows next; kept across solve() calls
  Stats stats_;
  ompl::base::State *scratch_ = nullptr;
  std::pair<const ompl::base::State *, const ompl::base::State *> connection_{nullptr, nullptr};
};

}  // namespace dp::plan
