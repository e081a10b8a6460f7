#include "plan/bisection_bridge.hpp"

#include <algorithm>

#include "core/rng.hpp"
#include "plan/free_pose_search.hpp"
#include "plan/se3_motion_validator.hpp"

namespace dp::plan {

namespace {

class Bridge {
 public:
  Bridge(const Se3Setup &setup, std::uint64_t seed, const StopCheck &stop, const BridgeOptions &o)
      : setup_(setup), seed_(seed), stop_(stop), o_(o) {}

  // Appends the poses after a up to b to out; false if a -> b cannot be joined.
  bool join(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, int depth, Path &out) {
    if (stop_()) return false;
    if (setup_.check_motion(a, b)) {
      out.push_back(b);
      return true;
    }
    if (depth <= 0 || setup_.checker().interrupted()) return false;
    Eigen::Isometry3d mid = interpolate_pose(a, b, 0.5);
    // In a straight tunnel (a groove, a pair of mortises) the positions between two free
    // poses are usually fine and the interpolated rotation is what collides: the part
    // must turn where the tunnel leaves room, not on the way. So the midpoint's position
    // is tried with either end's rotation before any search.
    if (!setup_.is_valid(mid)) {
      for (const Eigen::Isometry3d *end : {&b, &a}) {
        Eigen::Isometry3d snapped = mid;
        snapped.linear() = end->linear();
        if (setup_.is_valid(snapped)) {
          mid = snapped;
          break;
        }
      }
    }
    if (!setup_.is_valid(mid)) {
      FreePoseSearchOptions f;
      f.first_radius = o_.first_radius;
      f.growth = 1.5;
      f.max_radius = std::max(f.first_radius,
                              std::min(o_.max_radius, o_.radius_fraction * setup_.distance(a, b)));
      f.samples_per_shell = o_.samples_per_shell;
      const FreePoseSearchResult found =
          find_free_pose_near(setup_, mid, mix_seed(seed_, ++calls_), f, stop_);
      if (!found.found) return false;
      mid = found.pose;
    }
    return join(a, mid, depth - 1, out) && join(mid, b, depth - 1, out);
  }

 private:
  const Se3Setup &setup_;
  std::uint64_t seed_;
  const StopCheck &stop_;
  const BridgeOptions &o_;
  std::uint64_t calls_ = 0;
};

}  // namespace

std::optional<Path> bridge_by_bisection(const Se3Setup &setup, const Eigen::Isometry3d &a,
                                        const Eigen::Isometry3d &b, std::uint64_t seed,
                                        const StopCheck &stop, const BridgeOptions &options) {
  Bridge bridge(setup, seed, stop, options);
  Path out{a};
  if (!bridge.join(a, b, options.max_depth, out)) return std::nullopt;
  return out;
}

}  // namespace dp::plan
