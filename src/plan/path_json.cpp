#include "plan/path_json.hpp"

#include <cmath>

#include <fstream>

#include "core/error.hpp"
#include "core/pose.hpp"

namespace dp::plan {
namespace {

nlohmann::ordered_json pose_json(const Eigen::Isometry3d &T) {
  double p[7];
  pose_to7(T, p);
  return nlohmann::ordered_json(std::vector<double>(p, p + 7));
}

nlohmann::ordered_json poses_json(const std::vector<Eigen::Isometry3d> &path) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto &T : path) a.push_back(pose_json(T));
  return a;
}

}  // namespace

nlohmann::ordered_json path_to_json(const ObjectPlanResult &result) {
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
  j["poses"] = poses_json(r.path);
  j["raw_poses"] = poses_json(r.raw_path);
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
  for (const ReplacedCandidate &c : r.replaced)
    replaced.push_back({{"index", c.index},
                        {"original", pose_json(c.original)},
                        {"replacement", pose_json(c.replacement)},
                        {"distance", c.distance},
                        {"translation_m", c.translation_m},
                        {"rotation_rad", c.rotation_rad},
                        {"method", c.method}});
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

void write_path_json(const ObjectPlanResult &result, const std::string &file) {
  const std::string text = path_to_json(result).dump(1) + "\n";
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  require(static_cast<bool>(f), DP_ERR_IO, "cannot open '" + file + "' for writing");
  f << text;
  f.close();
  require(static_cast<bool>(f), DP_ERR_IO, "cannot write '" + file + "'");
}

}  // namespace dp::plan
