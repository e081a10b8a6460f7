// C entry points for demonstrations and key-pose ranking.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/def_sizes.hpp"
#include "capi/handles_demo.hpp"
#include "core/deadline.hpp"
#include "io/pose_csv.hpp"

using dp::Error;
using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

const char *const coordinate_names[] = {"auto", "x", "y", "z", "roll", "pitch", "yaw", "angle"};

// The size of dp_rank_def in the first release; older callers may pass no less.

template <class T>
void set_null(T **out) {
  if (out) *out = nullptr;
}

}  // namespace

extern "C" {

dp_status dp_demo_from_poses(const double *poses7, const double *times, size_t n, dp_demo **out) {
  return dp_demo_from_poses_ex(poses7, times, nullptr, n, out);
}

dp_status dp_demo_from_poses_ex(const double *poses7, const double *times, const double *confidence,
                                size_t n, dp_demo **out) {
  set_null(out);
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(poses7, "poses7");
    auto d = std::make_unique<dp_demo>();
    d->demo =
        std::make_shared<const dp::Demo>(dp::make_demo(poses7, times, n, "poses7", confidence));
    *out = dp::capi::hand_out(std::move(d));
  });
}

dp_status dp_demo_load_csv(const char *path, dp_demo **out) {
  set_null(out);
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(path, "path");
    auto d = std::make_unique<dp_demo>();
    d->demo = std::make_shared<const dp::Demo>(dp::load_pose_csv(path));
    *out = dp::capi::hand_out(std::move(d));
  });
}

void dp_demo_destroy(dp_demo *demo) { dp::capi::destroy_handle(demo, __func__); }

size_t dp_demo_count(const dp_demo *demo) {
  return dp::capi::live(demo, __func__) ? demo->demo->size() : 0;
}

int32_t dp_demo_has_times(const dp_demo *demo) {
  return dp::capi::live(demo, __func__) && demo->demo->has_times ? 1 : 0;
}

dp_status dp_demo_poses(const dp_demo *demo, double *out7, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(demo, "demo");
    const auto &p = demo->demo->poses7;
    if (dp::capi::buffer_ready(out7, capacity, demo->demo->size(), count, "out7"))
      std::copy(p.begin(), p.end(), out7);
  });
}

dp_status dp_demo_times(const dp_demo *demo, double *out, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(demo, "demo");
    const auto &t = demo->demo->times;
    if (dp::capi::buffer_ready(out, capacity, t.size(), count, "out"))
      std::copy(t.begin(), t.end(), out);
  });
}

int32_t dp_demo_has_confidence(const dp_demo *demo) {
  return dp::capi::live(demo, __func__) && demo->demo->has_confidence() ? 1 : 0;
}

dp_status dp_demo_confidences(const dp_demo *demo, double *out, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(demo, "demo");
    const dp::Demo &d = *demo->demo;
    if (!dp::capi::buffer_ready(out, capacity, d.size(), count, "out")) return;
    if (d.has_confidence())
      std::copy(d.confidence.begin(), d.confidence.end(), out);
    else
      std::fill(out, out + d.size(), 1.0);
  });
}

dp_status dp_demo_pose(const dp_demo *demo, size_t index, double pose[7], double *t) {
  return guard(__func__, [&] {
    require_ptr(demo, "demo");
    require_ptr(pose, "pose");
    const dp::Demo &d = *demo->demo;
    dp::require(index < d.size(), DP_ERR_OUT_OF_RANGE,
                "index " + std::to_string(index) + " >= pose count " + std::to_string(d.size()));
    std::copy_n(&d.poses7[7 * index], 7, pose);
    if (t) *t = d.times[index];
  });
}

void dp_rank_def_init(dp_rank_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->coordinate = DP_COORD_AUTO;
  def->fit = DP_FIT_POLYNOMIAL;
  def->degree = 7;
  def->smoothing = 1e-2;
  def->derivative = 1;
  def->min_range_m = 0.005;
  def->min_range_rad = 0.05;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->should_stop = nullptr;
  def->user = nullptr;
  def->min_confidence = 0.0;
  def->weight_by_confidence = 1;
}

dp_status dp_demo_rank(const dp_demo *demo, const dp_rank_def *def, dp_ranking **out) {
  set_null(out);
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(demo, "demo");
    const dp_rank_def d =
        dp::capi::read_def(def, dp_rank_def_init, dp::capi::rank_def_v1_size, "def");
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    auto r = std::make_unique<dp_ranking>();
    r->demo = demo->demo;
    r->ranking = dp::rank_demo(*demo->demo, d, &limits);
    *out = dp::capi::hand_out(std::move(r));
  });
}

void dp_ranking_destroy(dp_ranking *ranking) { dp::capi::destroy_handle(ranking, __func__); }

size_t dp_ranking_count(const dp_ranking *ranking) {
  return dp::capi::live(ranking, __func__) ? ranking->ranking.keyposes.size() : 0;
}

int32_t dp_ranking_coordinate(const dp_ranking *ranking) {
  return dp::capi::live(ranking, __func__) ? ranking->ranking.coordinate : DP_COORD_AUTO;
}

const char *dp_coordinate_name(int32_t coordinate) {
  if (coordinate < DP_COORD_AUTO || coordinate > DP_COORD_ANGLE) return nullptr;
  return coordinate_names[coordinate];
}

dp_status dp_coordinate_from_name(const char *name, int32_t *coordinate) {
  return guard(__func__, [&] {
    require_ptr(name, "name");
    require_ptr(coordinate, "coordinate");
    for (int32_t c = DP_COORD_AUTO; c <= DP_COORD_ANGLE; ++c) {
      if (std::strcmp(name, coordinate_names[c]) == 0) {
        *coordinate = c;
        return;
      }
    }
    throw Error(DP_ERR_UNKNOWN_NAME, "unknown coordinate '" + dp::excerpt(name) +
                                         "'; expected auto, x, y, z, roll, pitch, yaw or angle");
  });
}

int32_t dp_ranking_derivative_order(const dp_ranking *ranking) {
  return dp::capi::live(ranking, __func__) ? ranking->ranking.derivative_order : 0;
}

double dp_ranking_fit_rms(const dp_ranking *ranking) {
  return dp::capi::live(ranking, __func__) ? ranking->ranking.fit_rms : 0.0;
}

dp_status dp_ranking_keyposes(const dp_ranking *ranking, dp_keypose *out, size_t capacity,
                              size_t *count) {
  return guard(__func__, [&] {
    require_ptr(ranking, "ranking");
    const auto &keys = ranking->ranking.keyposes;
    if (!dp::capi::buffer_ready(out, capacity, keys.size(), count, "out")) return;
    const dp::Demo &d = *ranking->demo;
    for (size_t i = 0; i < keys.size(); ++i) {
      const dp::KeyPose &k = keys[i];
      out[i].index = k.index;
      out[i].t = k.t;
      out[i].value = k.value;
      out[i].fitted = k.fitted;
      out[i].derivative = k.derivative;
      std::copy_n(&d.poses7[7 * k.index], 7, out[i].pose);
    }
  });
}

dp_status dp_ranking_curve(const dp_ranking *ranking, size_t samples, double *t, double *value,
                           double *derivative) {
  return guard(__func__, [&] {
    require_ptr(ranking, "ranking");
    dp::require(samples >= 2 && samples <= 10000000, DP_ERR_OUT_OF_RANGE,
                "samples is " + std::to_string(samples) + "; expected 2..10000000");
    const dp::Ranking &r = ranking->ranking;
    const double t0 = r.times.front(), t1 = r.times.back();
    std::vector<double> ts(samples);
    for (size_t i = 0; i < samples; ++i)
      ts[i] = i + 1 == samples
                  ? t1
                  : t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(samples - 1);
    if (value) r.curve->evaluate(ts.data(), samples, 0, value);
    if (derivative) r.curve->evaluate(ts.data(), samples, r.derivative_order, derivative);
    if (t) std::copy(ts.begin(), ts.end(), t);
  });
}

}  // extern "C"
