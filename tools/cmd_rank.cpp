// `demoplan rank --demo FILE.csv [--coordinate C] [--fit poly:N|spline:S]
//  [--derivative 1|2] [--min-confidence C] [--unweighted] [--top K] [--curve N] [--json]`
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_util.hpp"

namespace {

struct RankOptions {
  std::string demo, coordinate = "auto", fit = "spline:0.01";
  int derivative = 1;
  double min_confidence = 0;
  bool unweighted = false;
  size_t top = 0;  // 0 = all
  size_t curve = 0;
  bool json = false;
};

// Parses "poly:N" / "spline:S" into the def. Throws CLI::ValidationError.
void parse_fit(const std::string &fit, dp_rank_def &def) {
  const size_t colon = fit.find(':');
  const std::string kind = fit.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : fit.substr(colon + 1);
  try {
    if (kind == "poly" || kind == "polynomial") {
      def.fit = DP_FIT_POLYNOMIAL;
      if (!arg.empty()) {
        size_t used = 0;
        def.degree = std::stoi(arg, &used);
        if (used != arg.size()) throw std::invalid_argument(arg);
      }
      return;
    }
    if (kind == "spline") {
      def.fit = DP_FIT_SPLINE;
      if (!arg.empty()) {
        size_t used = 0;
        def.smoothing = std::stod(arg, &used);
        if (used != arg.size()) throw std::invalid_argument(arg);
      }
      return;
    }
  } catch (const std::exception &) {
    throw CLI::ValidationError("--fit", "'" + arg + "' is not a number");
  }
  throw CLI::ValidationError("--fit", "'" + fit + "': expected poly:N or spline:S");
}

struct RankingHandle {
  dp_ranking *r = nullptr;
  ~RankingHandle() { dp_ranking_destroy(r); }
};
struct DemoHandle {
  dp_demo *d = nullptr;
  ~DemoHandle() { dp_demo_destroy(d); }
};

void run(const RankOptions &o) {
  dp_rank_def def;
  dp_rank_def_init(&def);
  cli::check(dp_coordinate_from_name(o.coordinate.c_str(), &def.coordinate));
  parse_fit(o.fit, def);
  def.derivative = o.derivative;
  def.min_confidence = o.min_confidence;
  def.weight_by_confidence = o.unweighted ? 0 : 1;

  DemoHandle demo;
  cli::check(dp_demo_load_csv(o.demo.c_str(), &demo.d));
  RankingHandle ranking;
  cli::check(dp_demo_rank(demo.d, &def, &ranking.r));
  size_t n = 0;
  cli::check(dp_ranking_keyposes(ranking.r, nullptr, 0, &n));
  std::vector<dp_keypose> keys(n);
  cli::check(dp_ranking_keyposes(ranking.r, keys.data(), keys.size(), &n));
  const size_t shown = o.top ? std::min(o.top, n) : n;
  const char *coord = dp_coordinate_name(dp_ranking_coordinate(ranking.r));
  const std::string fit_text = def.fit == DP_FIT_POLYNOMIAL
                                   ? "poly:" + std::to_string(def.degree)
                                   : "spline:" + nlohmann::json(def.smoothing).dump();

  if (o.json) {
    nlohmann::json j = {{"coordinate", coord},
                        {"fit", fit_text},
                        {"derivative_order", def.derivative},
                        {"poses", n},
                        {"demonstration_poses", dp_demo_count(demo.d)},
                        {"has_confidence", dp_demo_has_confidence(demo.d) == 1},
                        {"fit_rms", dp_ranking_fit_rms(ranking.r)},
                        {"has_times", dp_demo_has_times(demo.d) == 1}};
    nlohmann::json list = nlohmann::json::array();
    for (size_t i = 0; i < shown; ++i) {
      const dp_keypose &k = keys[i];
      list.push_back({{"rank", i + 1},
                      {"index", k.index},
                      {"t", k.t},
                      {"value", k.value},
                      {"fitted", k.fitted},
                      {"derivative", k.derivative},
                      {"pose", std::vector<double>(k.pose, k.pose + 7)}});
    }
    j["keyposes"] = list;
    if (o.curve) {
      std::vector<double> t(o.curve), v(o.curve), d(o.curve);
      cli::check(dp_ranking_curve(ranking.r, o.curve, t.data(), v.data(), d.data()));
      j["curve"] = {{"t", t}, {"value", v}, {"derivative", d}};
    }
    cli::print_json(j);
    return;
  }
  std::printf("demonstration %s: %zu poses%s%s\n", o.demo.c_str(), dp_demo_count(demo.d),
              dp_demo_has_times(demo.d) ? "" : " (no t column: 1/30 s spacing)",
              dp_demo_has_confidence(demo.d)
                  ? (o.unweighted ? ", confidences not used" : ", fit weighted by confidence")
                  : "");
  if (n < dp_demo_count(demo.d))
    std::printf("%zu poses below --min-confidence %g left out\n", dp_demo_count(demo.d) - n,
                o.min_confidence);
  std::printf("coordinate %s, fit %s (rms %.3g), derivative order %d\n\n", coord, fit_text.c_str(),
              dp_ranking_fit_rms(ranking.r), def.derivative);
  std::printf("%5s %6s %9s %12s %13s   %s\n", "rank", "index", "t [s]", "value", "derivative",
              "pose x y z [m] qw qx qy qz");
  for (size_t i = 0; i < shown; ++i) {
    const dp_keypose &k = keys[i];
    std::printf("%5zu %6llu %9.4f %12.6g %13.6g   %.4f %.4f %.4f  %.4f %.4f %.4f %.4f\n", i + 1,
                static_cast<unsigned long long>(k.index), k.t, k.value, k.derivative, k.pose[0],
                k.pose[1], k.pose[2], k.pose[3], k.pose[4], k.pose[5], k.pose[6]);
  }
  if (shown < n) std::printf("(%zu more; --top 0 shows all)\n", n - shown);
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<RankOptions>();
  auto *cmd =
      app.add_subcommand("rank", "Rank the poses of a demonstration (key poses, best first)");
  cmd->add_option("--demo", o->demo, "Pose CSV file")->required();
  cmd->add_option("--coordinate", o->coordinate, "auto, x, y, z, roll, pitch, yaw or angle")
      ->capture_default_str();
  cmd->add_option("--fit", o->fit, "poly:N (degree N) or spline:S (smoothing lambda S)")
      ->capture_default_str();
  cmd->add_option("--derivative", o->derivative, "Derivative order, 1 or 2")->capture_default_str();
  cmd->add_option("--min-confidence", o->min_confidence,
                  "Leave out poses whose confidence column is below C (0..1)")
      ->capture_default_str();
  cmd->add_flag("--unweighted", o->unweighted, "Do not weight the fit by the confidence column");
  cmd->add_option("--top", o->top, "Show only the K best (0: all)");
  cmd->add_option("--curve", o->curve, "With --json: also sample the fitted curve at N times");
  cmd->add_flag("--json", o->json, "Machine-readable output");
  // Library messages name dp_rank_def's fields; the user gave these flags.
  static const cli::Renames flag_names = {{"def->degree", "the degree N of --fit poly:N"},
                                          {"def->smoothing", "the smoothing S of --fit spline:S"},
                                          {"def->derivative", "--derivative"},
                                          {"def->coordinate", "--coordinate"},
                                          {"def->fit", "--fit"},
                                          {"def->min_confidence", "--min-confidence"}};
  cmd->callback([o] { cli::user_terms(flag_names, [&] { run(*o); }); });
});

}  // namespace
