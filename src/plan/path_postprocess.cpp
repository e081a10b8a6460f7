#include "plan/path_postprocess.hpp"

#include <algorithm>

#include "core/rng.hpp"
#include "plan/se3_motion_validator.hpp"

namespace dp::plan {

namespace {

// Edge checks that end early when `stop` fires; stopped() tells such an end from a
// collision.
class EdgeChecker {
 public:
  EdgeChecker(const Se3Setup &setup, const StopCheck &stop, double margin = 0)
      : setup_(setup),
        stop_(stop),
        margin_(margin),
        scope_(setup.checker(), [&stop] { return stop(); }) {}
  // An edge on (a piece of) the path as planned: the certified check.
  bool ok(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const {
    return check_edge(setup_.checker(), a, b, false);
  }
  // A new edge a shortcut creates: also keeps the clearance margin, so shortcuts never
  // graze what the planned path did not (the robot that follows them deviates a little).
  bool ok_new(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const {
    return setup_.check_motion_clear(a, b, margin_);
  }
  // A piece of an edge of the (certified) path.
  bool ok_piece(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const {
    return setup_.checker().has_clearance() || ok(a, b);
  }
  bool stopped() const { return stop_(); }

 private:
  const Se3Setup &setup_;
  const StopCheck &stop_;
  double margin_;
  InterruptScope scope_;
};

// Drops consecutive duplicates (zero-length edges) that shortcuts can create.
Path dedupe(const Se3Setup &setup, const Path &p) {
  Path out;
  for (const auto &T : p)
    if (out.empty() || setup.distance(out.back(), T) > 1e-12) out.push_back(T);
  if (out.size() == 1 && p.size() > 1) out.push_back(p.back());
  return out;
}

// From each kept vertex, jump to the farthest vertex reachable by a valid edge among
// i + gap for gap = n-1-i, halved each try: O(n log n) edge checks.
bool skip_vertices(const EdgeChecker &edges, Path &p) {
  Path out{p.front()};
  std::size_t i = 0;
  while (i + 1 < p.size()) {
    std::size_t next = i + 1;
    for (std::size_t gap = p.size() - 1 - i; gap >= 2; gap /= 2) {
      if (edges.ok_new(p[i], p[i + gap])) {
        next = i + gap;
        break;
      }
      if (edges.stopped()) return false;
    }
    out.push_back(p[next]);
    i = next;
  }
  p.swap(out);
  return true;
}

// Random shortcuts between two points inside edges a and b (a < b): the path
// v[0..a], q1, q2, v[b+1..] replaces v[a+1..b] when its three new edges are valid and
// it is shorter.
bool random_shortcuts(const Se3Setup &setup, const EdgeChecker &edges, Path &p, std::uint64_t seed,
                      int attempts) {
  Rng rng(seed);
  for (int k = 0; k < attempts && p.size() >= 3; ++k) {
    std::vector<double> cum{0.0};
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      cum.push_back(cum.back() + setup.distance(p[i], p[i + 1]));
    const double total = cum.back();
    if (total <= 0) break;
    double s1 = rng.uniform(0, total), s2 = rng.uniform(0, total);
    if (s1 > s2) std::swap(s1, s2);
    auto edge_of = [&](double s) {
      const auto it = std::upper_bound(cum.begin(), cum.end(), s);
      return std::min<std::size_t>(static_cast<std::size_t>(it - cum.begin()) - 1, p.size() - 2);
    };
    const std::size_t a = edge_of(s1), b = edge_of(s2);
    if (a == b) continue;
    auto at = [&](std::size_t e, double s) {
      const double len = cum[e + 1] - cum[e];
      return interpolate_pose(p[e], p[e + 1], len > 0 ? (s - cum[e]) / len : 0.0);
    };
    const Eigen::Isometry3d q1 = at(a, s1), q2 = at(b, s2);
    const double old_len = s2 - s1;
    const double new_len = setup.distance(q1, q2);
    if (new_len >= old_len - 1e-9) continue;
    // The new edge first: it is the one that usually fails. The other two are pieces
    // of certified edges; a discrete check samples them at other poses, so it re-checks
    // them, a clearance certificate covers every pose of the edge already.
    if (!edges.ok_new(q1, q2) || !edges.ok_piece(p[a], q1) || !edges.ok_piece(q2, p[b + 1])) {
      if (edges.stopped()) return false;
      continue;
    }
    Path out(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(a) + 1);
    out.push_back(q1);
    out.push_back(q2);
    out.insert(out.end(), p.begin() + static_cast<std::ptrdiff_t>(b) + 1, p.end());
    p = dedupe(setup, out);
  }
  return true;
}

// Corner cutting: vertex j becomes the points at 3/4 of the edge before it and 1/4 of
// the edge after it, if the three edges this creates are valid.
bool cut_corners(const Se3Setup &setup, const EdgeChecker &edges, Path &p, int passes) {
  for (int pass = 0; pass < passes; ++pass) {
    bool changed = false;
    for (std::size_t j = 1; j + 1 < p.size();) {
      const double through = setup.distance(p[j - 1], p[j]) + setup.distance(p[j], p[j + 1]);
      if (setup.distance(p[j - 1], p[j + 1]) >= through * (1 - 1e-3)) {  // no corner here
        ++j;
        continue;
      }
      const Eigen::Isometry3d qa = interpolate_pose(p[j - 1], p[j], 0.75);
      const Eigen::Isometry3d qb = interpolate_pose(p[j], p[j + 1], 0.25);
      if (edges.ok_piece(p[j - 1], qa) && edges.ok_new(qa, qb) && edges.ok_piece(qb, p[j + 1])) {
        p[j] = qa;
        p.insert(p.begin() + static_cast<std::ptrdiff_t>(j) + 1, qb);
        j += 2;
        changed = true;
      } else {
        if (edges.stopped()) return false;
        ++j;
      }
    }
    if (!changed) break;
  }
  return true;
}

}  // namespace

double path_length(const Se3Setup &setup, const Path &path) {
  double len = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) len += setup.distance(path[i], path[i + 1]);
  return len;
}

bool validate_path(const Se3Setup &setup, const Path &path, const StopCheck &stop, bool *complete,
                   std::size_t *bad_index) {
  if (complete) *complete = false;
  if (path.empty()) return false;
  const EdgeChecker edges(setup, stop);
  if (!setup.is_valid(path.front())) {
    if (bad_index) *bad_index = 0;
    if (complete) *complete = true;
    return false;
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!edges.ok(path[i], path[i + 1])) {
      if (edges.stopped()) return false;
      if (bad_index) *bad_index = i;
      if (complete) *complete = true;
      return false;
    }
  }
  if (complete) *complete = true;
  return true;
}

PostprocessResult postprocess_path(Se3Setup &setup, const Path &path, std::uint64_t seed,
                                   const StopCheck &stop, const PostprocessOptions &options,
                                   const StopCheck *budget) {
  PostprocessResult r;
  r.path = path;
  r.length_before = r.length_after = path_length(setup, path);
  if (path.size() < 3) {
    r.note = "nothing to simplify";
    return r;
  }
  Path p = dedupe(setup, path);
  {
    // Every change a stage applies was certified first, so when the budget ends a stage
    // p is still a valid path: keep it. The call's own stop discards it.
    const StopCheck &stage_stop = budget ? *budget : stop;
    const EdgeChecker edges(setup, stage_stop, options.clearance_margin);
    if (!skip_vertices(edges, p) ||
        !random_shortcuts(setup, edges, p, seed, options.shortcut_attempts) ||
        !cut_corners(setup, edges, p, options.smoothing_passes)) {
      if (stop()) {
        r.note =
            "post-processing cut short by the time limit or a cancel; path returned as planned";
        return r;
      }
      r.note = "post-processing stopped at its time budget (PostprocessOptions::time_factor)";
    }
  }
  // With clearance certificates every edge of p is certified already: the edges a stage
  // made by check_motion_clear, the others pieces of certified edges (a piece of a
  // certified edge is certified: every pose on it was proven free). The discrete rule
  // samples pieces at other poses, so without a clearance function p is re-checked.
  bool complete = true;
  if (!setup.checker().has_clearance() && !validate_path(setup, p, stop, &complete)) {
    r.note = complete ? "simplified path failed the final dense check; path returned as planned"
                      : "final dense check cut short by the time limit or a cancel; path returned "
                        "as planned";
    return r;
  }
  r.path = std::move(p);
  r.simplified = true;
  r.length_after = path_length(setup, r.path);
  return r;
}

}  // namespace dp::plan
