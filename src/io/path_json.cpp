#include "io/path_json.hpp"

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/pose.hpp"

namespace dp::io {
using namespace dp::plan;  // the results a path file holds

namespace {

nlohmann::ordered_json pose_json(const double *p7) {
  return nlohmann::ordered_json(std::vector<double>(p7, p7 + 7));
}

// n poses of 7 numbers; a count that disagrees with the isometries is a bug.
nlohmann::ordered_json poses_json(const std::vector<double> &poses7, size_t n, const char *what) {
  require(poses7.size() == 7 * n, DP_ERR_INTERNAL,
          std::string("path file: ") + what + ": " + std::to_string(poses7.size()) +
              " numbers for " + std::to_string(n) + " poses");
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (size_t i = 0; i < n; ++i) a.push_back(pose_json(&poses7[7 * i]));
  return a;
}

}  // namespace

nlohmann::ordered_json path_to_json(const ObjectPlanResult &result, const PathNumbers &numbers) {
  const GuidedResult &r = result.guided;
  nlohmann::ordered_json j;
  j["format"] = "demoplan.path";
  j["version"] = 1;
  j["units"] = "m";
  j["pose_layout"] = "x y z qw qx qy qz";
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["poses"] = poses_json(numbers.poses7, r.path.size(), "poses");
  j["raw_poses"] = poses_json(numbers.raw7, r.raw_path.size(), "raw_poses");
  j["used_key_poses"] = r.used_key_poses;
  j["candidates"] = result.candidates;
  j["subdivision_candidates"] = result.subdivision_candidates;
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const SegmentReport &s : r.segments)
    segments.push_back({{"from", s.from},
                        {"to", s.to},
                        {"planner", s.planner},
                        {"time_s", s.time},
                        {"attempts", s.attempts},
                        {"solved", s.solved},
                        {"poses", s.states}});
  j["segments"] = segments;
  nlohmann::ordered_json attempts = nlohmann::ordered_json::array();
  for (const AttemptReport &a : r.attempts)
    attempts.push_back({{"from", a.from},
                        {"to", a.to},
                        {"planner", a.planner},
                        {"budget_s", a.budget},
                        {"time_s", a.time},
                        {"solved", a.solved},
                        {"outcome", a.outcome}});
  j["attempts"] = attempts;
  nlohmann::ordered_json replaced = nlohmann::ordered_json::array();
  require(numbers.replaced7.size() == r.replaced.size(), DP_ERR_INTERNAL,
          "path file: replaced: " + std::to_string(numbers.replaced7.size()) + " pose pairs for " +
              std::to_string(r.replaced.size()) + " candidates");
  for (size_t i = 0; i < r.replaced.size(); ++i) {
    const ReplacedCandidate &c = r.replaced[i];
    replaced.push_back({{"index", c.index},
                        {"original", pose_json(numbers.replaced7[i].data())},
                        {"replacement", pose_json(numbers.replaced7[i].data() + 7)},
                        {"distance", c.distance},
                        {"translation_m", c.translation_m},
                        {"rotation_rad", c.rotation_rad},
                        {"method", c.method}});
  }
  j["replaced"] = replaced;
  nlohmann::ordered_json skipped = nlohmann::ordered_json::array();
  for (const SkippedCandidate &c : r.skipped)
    skipped.push_back({{"index", c.index}, {"reason", c.reason}});
  j["skipped"] = skipped;
  j["validity_checks"] = r.validity_checks;
  j["total_time_s"] = r.total_time;
  j["postprocess_time_s"] = r.postprocess_time;
  j["postprocessed"] = r.postprocessed;
  j["rotation_length_m"] = result.rotation_length;
  nlohmann::ordered_json cert;
  cert["resolution_m"] = result.resolution;
  cert["part_radius_m"] = result.part_radius;
  if (std::isfinite(result.min_clearance))
    cert["min_clearance_m"] = result.min_clearance;
  else
    cert["min_clearance_m"] = nullptr;
  cert["clearance_step_m"] = result.clearance_step;
  cert["clearance_margin_m"] = result.clearance_margin;
  j["certification"] = cert;
  return j;
}

void write_path_json(const ObjectPlanResult &result, const PathNumbers &numbers,
                     const std::string &file) {
  const std::string text = path_to_json(result, numbers).dump(1) + "\n";
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  require(static_cast<bool>(f), DP_ERR_IO, "cannot open '" + file + "' for writing");
  f << text;
  f.close();
  require(static_cast<bool>(f), DP_ERR_IO, "cannot write '" + file + "'");
}

}  // namespace dp::io
