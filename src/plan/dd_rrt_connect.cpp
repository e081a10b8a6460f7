#include "plan/dd_rrt_connect.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "plan/seeded_sampler.hpp"

namespace dp::plan {
namespace ob = ompl::base;

namespace {

void require_param(bool ok, const std::string &name, double v, const char *range) {
  if (ok) return;
  std::ostringstream m;
  m << "DDRRTConnect: " << name << " = " << v << " is outside " << range;
  throw Error(std::isfinite(v) ? DP_ERR_OUT_OF_RANGE : DP_ERR_NOT_FINITE, m.str());
}

// Frees an OMPL state on scope exit (solve() has several exits).
struct StateGuard {
  const ob::SpaceInformationPtr &si;
  ob::State *s;
  ~StateGuard() { si->freeState(s); }
};

}  // namespace

DDRRTConnect::DDRRTConnect(const ob::SpaceInformationPtr &si) : ob::Planner(si, "DDRRTConnect") {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.directed = true;
  declareParam<double>("range", this, &DDRRTConnect::setRange, &DDRRTConnect::getRange,
                       "0.:1.:10000.");
  declareParam<double>("domain_radius", this, &DDRRTConnect::setDomainRadius,
                       &DDRRTConnect::getDomainRadius, "0.:1.:10000.");
  declareParam<double>("goal_bias", this, &DDRRTConnect::setGoalBias, &DDRRTConnect::getGoalBias,
                       "0.:.05:1.");
  declareParam<double>("alpha", this, &DDRRTConnect::setAlpha, &DDRRTConnect::getAlpha,
                       "0.:.05:.95");
  declareParam<unsigned long>("seed", this, &DDRRTConnect::setSeed, &DDRRTConnect::getSeed,
                              "0:1:4294967295");
  rng_own_.reseed(mix_seed(seed_, 0));
}

DDRRTConnect::~DDRRTConnect() {
  free_memory();
  if (scratch_) si_->freeState(scratch_);
}

void DDRRTConnect::setRange(double range) {
  require_param(std::isfinite(range) && range >= 0, "range", range, "[0, inf) (0 = auto)");
  range_ = range;
}

void DDRRTConnect::setDomainRadius(double radius) {
  require_param(std::isfinite(radius) && radius >= 0, "domain_radius", radius,
                "[0, inf) (0 = auto: 2 x range)");
  domain_radius_ = radius;
}

void DDRRTConnect::setGoalBias(double bias) {
  require_param(bias >= 0 && bias <= 1, "goal_bias", bias, "[0, 1]");
  goal_bias_ = bias;
}

void DDRRTConnect::setAlpha(double alpha) {
  require_param(alpha >= 0 && alpha < 1, "alpha", alpha, "[0, 1)");
  alpha_ = alpha;
}

void DDRRTConnect::setSeed(unsigned long seed) {
  seed_ = seed;
  rng_own_.reseed(mix_seed(seed_, 0));
  sampler_.reset();
}

void DDRRTConnect::setup() {
  Planner::setup();
  range_used_ = range_ > 0 ? range_ : 0.2 * si_->getMaximumExtent();
  radius_used_ = domain_radius_ > 0 ? domain_radius_ : 2.0 * range_used_;
  auto dist = [this](const Node *a, const Node *b) { return node_distance(a, b); };
  if (!start_) start_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Node *>(this));
  if (!goal_) goal_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Node *>(this));
  start_->setDistanceFunction(dist);
  goal_->setDistanceFunction(dist);
  if (!scratch_) scratch_ = si_->allocState();
}

void DDRRTConnect::free_memory() {
  std::vector<Node *> nodes;
  for (Tree *t : {&start_, &goal_}) {
    if (!*t) continue;
    (*t)->list(nodes);
    for (Node *n : nodes) {
      si_->freeState(n->state);
      delete n;
    }
    (*t)->clear();
  }
  roots_start_.clear();
  roots_goal_.clear();
}

void DDRRTConnect::clear() {
  Planner::clear();
  free_memory();
  sampler_.reset();
  rng_own_.reseed(mix_seed(seed_, 0));
  start_turn_ = true;
  stats_ = Stats{};
  connection_ = {nullptr, nullptr};
}

double DDRRTConnect::node_distance(const Node *a, const Node *b) const {
  return si_->distance(a->state, b->state);
}

void DDRRTConnect::add_root(Tree &tree, const ob::State *s) {
  auto *n = new Node;
  n->state = si_->cloneState(s);
  n->root = n->state;
  tree->add(n);
  (&tree == &start_ ? roots_start_ : roots_goal_).push_back(n);
}

void DDRRTConnect::on_failure(Node *node) {
  ++stats_.failed_extensions;
  if (std::isinf(node->radius)) {
    node->radius = radius_used_;
    ++stats_.bounded_nodes;
  } else if (alpha_ > 0) {
    node->radius = std::max(0.1 * radius_used_, node->radius * (1.0 - alpha_));
  }
}

void DDRRTConnect::on_success(Node *node) {
  if (alpha_ > 0 && std::isfinite(node->radius)) node->radius *= 1.0 + alpha_;
}

bool DDRRTConnect::sample_target(bool first_start, const ob::PlannerTerminationCondition &ptc,
                                 ob::State *out, bool *use_start, Node **near) {
  Node query;
  query.state = out;
  for (int rejected = 0; !ptc; ++rejected) {
    sampler_->sampleUniform(out);
    // The sample goes to the first tree (alternating) whose dynamic domain holds it.
    for (bool s : {first_start, !first_start}) {
      Node *n = (s ? start_ : goal_)->nearest(&query);
      if (si_->distance(n->state, out) <= n->radius || rejected >= kMaxRejections) {
        if (rejected >= kMaxRejections) ++stats_.forced_samples;
        *use_start = s;
        *near = n;
        return true;
      }
    }
    ++stats_.rejected_samples;
  }
  return false;
}

DDRRTConnect::Grow DDRRTConnect::extend(Tree &tree, bool start_tree, Node *near,
                                        const ob::State *target, Node **added) {
  const double d = si_->distance(near->state, target);
  if (d <= 0.0) {  // the target is this node: nothing to add
    *added = near;
    return Grow::reached;
  }
  const ob::State *x = target;
  bool reach = true;
  if (d > range_used_) {
    si_->getStateSpace()->interpolate(near->state, target, range_used_ / d, scratch_);
    x = scratch_;
    reach = false;
  }
  // checkMotion assumes its first state valid; in the goal tree the edge runs x -> near
  // (OMPL's convention for directed spaces), so x is checked first there.
  const auto &space = si_->getStateSpace();
  const bool symmetric = space->hasSymmetricInterpolate();
  const bool ok = (start_tree || symmetric) ? si_->checkMotion(near->state, x)
                                            : si_->isValid(x) && si_->checkMotion(x, near->state);
  if (!ok) {
    on_failure(near);
    return Grow::trapped;
  }
  auto *n = new Node;
  n->state = si_->cloneState(x);
  n->parent = near;
  n->root = near->root;
  tree->add(n);
  on_success(near);
  *added = n;
  return reach ? Grow::reached : Grow::advanced;
}

ob::PlannerStatus DDRRTConnect::solve(const ob::PlannerTerminationCondition &ptc) {
  checkValidity();
  auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
  if (!goal) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;

  while (const ob::State *st = pis_.nextStart()) add_root(start_, st);
  if (start_->size() == 0) return ob::PlannerStatus::INVALID_START;
  if (!goal->couldSample()) return ob::PlannerStatus::INVALID_GOAL;

  if (!sampler_) {
    const ob::StateSpace *space = si_->getStateSpace().get();
    // A space that allocates seeded samplers itself (Se3Setup: seeded streams, task
    // constraints) keeps them; otherwise our own seeded sampler where it applies.
    // Either way the stream starts from this planner's seed.
    sampler_ = si_->allocStateSampler();
    if (auto *seeded = dynamic_cast<SeededStateSampler *>(sampler_.get()))
      seeded->reseed(mix_seed(seed_, 1));
    else if (SeededStateSampler::supports(space))
      sampler_ = std::make_shared<SeededStateSampler>(space, mix_seed(seed_, 1));
    // (else: reproducible only through OMPL's seed)
  }

  StateGuard target{si_, si_->allocState()};
  Node query;
  bool solved = false;

  while (!ptc) {
    // Goal states enter the goal tree as OMPL's RRTConnect does: one at first, more as
    // the tree grows (for goal regions that can be sampled repeatedly).
    if (goal_->size() == 0 || pis_.getSampledGoalsCount() < goal_->size() / 2) {
      const ob::State *g = goal_->size() == 0 ? pis_.nextGoal(ptc) : pis_.nextGoal();
      if (g) add_root(goal_, g);
      if (goal_->size() == 0) break;  // no valid goal state before ptc
    }

    bool forward = start_turn_;
    start_turn_ = !start_turn_;
    ++stats_.iterations;

    Node *near = nullptr;
    if (goal_bias_ > 0 && rng_own_.uniform01() < goal_bias_) {
      const auto &roots = forward ? roots_goal_ : roots_start_;
      const std::size_t k = static_cast<std::size_t>(rng_own_.uniform01() * roots.size());
      si_->copyState(target.s, roots[std::min(k, roots.size() - 1)]->state);
      query.state = target.s;
      near = (forward ? start_ : goal_)->nearest(&query);
    } else if (!sample_target(forward, ptc, target.s, &forward, &near)) {
      break;
    }
    Tree &grow = forward ? start_ : goal_;
    Tree &other = forward ? goal_ : start_;

    Node *added = nullptr;
    if (extend(grow, forward, near, target.s, &added) == Grow::trapped) continue;

    // Connect: step the other tree towards the new node until it is reached or blocked.
    Node *reached = nullptr;
    Grow g = Grow::advanced;
    query.state = added->state;
    while (g == Grow::advanced && !ptc)
      g = extend(other, !forward, other->nearest(&query), added->state, &reached);
    if (g != Grow::reached) continue;

    Node *s_end = forward ? added : reached;
    Node *g_end = forward ? reached : added;
    if (!goal->isStartGoalPairValid(s_end->root, g_end->root)) continue;

    // s_end and g_end hold the same state: keep it once.
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    std::vector<const Node *> chain;
    for (const Node *n = s_end; n; n = n->parent) chain.push_back(n);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
    for (const Node *n = g_end->parent; n; n = n->parent) path->append(n->state);
    connection_ = {s_end->state, g_end->state};
    pdef_->addSolutionPath(path, false, 0.0, getName());
    solved = true;
    break;
  }

  stats_.start_nodes = start_->size();
  stats_.goal_nodes = goal_->size();
  return solved ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
}

DDRRTConnect::Stats DDRRTConnect::stats() const {
  Stats s = stats_;
  s.start_nodes = start_ ? start_->size() : 0;
  s.goal_nodes = goal_ ? goal_->size() : 0;
  return s;
}

void DDRRTConnect::getPlannerData(ob::PlannerData &data) const {
  Planner::getPlannerData(data);
  std::vector<Node *> nodes;
  if (start_) start_->list(nodes);
  for (const Node *n : nodes) {
    if (!n->parent)
      data.addStartVertex(ob::PlannerDataVertex(n->state, 1));
    else
      data.addEdge(ob::PlannerDataVertex(n->parent->state, 1), ob::PlannerDataVertex(n->state, 1));
  }
  nodes.clear();
  if (goal_) goal_->list(nodes);
  for (const Node *n : nodes) {
    if (!n->parent)
      data.addGoalVertex(ob::PlannerDataVertex(n->state, 2));
    else  // goal-tree edges point towards the goal, like the path
      data.addEdge(ob::PlannerDataVertex(n->state, 2), ob::PlannerDataVertex(n->parent->state, 2));
  }
  if (connection_.first && connection_.second && connection_.first != connection_.second)
    data.addEdge(data.vertexIndex(ob::PlannerDataVertex(connection_.first)),
                 data.vertexIndex(ob::PlannerDataVertex(connection_.second)));
}

}  // namespace dp::plan
