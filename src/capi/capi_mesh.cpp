// C entry points for meshes.
#include <cstddef>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/handles_geometry.hpp"

using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

// The size of dp_mesh_load_def in the first release; older callers may pass no less.
constexpr size_t mesh_load_def_v1_size = offsetof(dp_mesh_load_def, time_limit_s);

}  // namespace

extern "C" {

void dp_mesh_load_def_init(dp_mesh_load_def *def) {
  if (!def) return;
  def->struct_size = sizeof(dp_mesh_load_def);
  def->scale = 1.0;
  def->up_axis = DP_UP_AXIS_KEEP;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->should_stop = nullptr;
  def->user = nullptr;
}

dp_status dp_mesh_load(const char *path, const dp_mesh_load_def *def, dp_mesh **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(path, "path");
    const dp_mesh_load_def d =
        dp::capi::read_def(def, dp_mesh_load_def_init, mesh_load_def_v1_size, "def");
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    auto m = std::make_unique<dp_mesh>();
    m->mesh = std::make_shared<const dp::Mesh>(dp::load_mesh(path, d.scale, d.up_axis, &limits));
    *out = dp::capi::hand_out(std::move(m));
  });
}

dp_status dp_mesh_from_arrays(const double *vertices, size_t n_vertices, const uint32_t *indices,
                              size_t n_triangles, dp_mesh **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(vertices, "vertices");
    require_ptr(indices, "indices");
    auto m = std::make_unique<dp_mesh>();
    m->mesh = std::make_shared<const dp::Mesh>(
        dp::mesh_from_arrays(vertices, n_vertices, indices, n_triangles));
    *out = dp::capi::hand_out(std::move(m));
  });
}

void dp_mesh_destroy(dp_mesh *mesh) { dp::capi::destroy_handle(mesh, __func__); }

size_t dp_mesh_triangle_count(const dp_mesh *mesh) {
  return dp::capi::live(mesh, __func__) ? mesh->mesh->triangles.size() : 0;
}

size_t dp_mesh_vertex_count(const dp_mesh *mesh) {
  return dp::capi::live(mesh, __func__) ? mesh->mesh->vertices.size() : 0;
}

size_t dp_mesh_dropped_primitives(const dp_mesh *mesh) {
  return dp::capi::live(mesh, __func__) ? mesh->mesh->dropped_primitives : 0;
}

dp_status dp_mesh_bounds(const dp_mesh *mesh, double min_xyz[3], double max_xyz[3]) {
  return guard(__func__, [&] {
    require_ptr(mesh, "mesh");
    require_ptr(min_xyz, "min_xyz");
    require_ptr(max_xyz, "max_xyz");
    for (int i = 0; i < 3; ++i) {
      min_xyz[i] = mesh->mesh->min[i];
      max_xyz[i] = mesh->mesh->max[i];
    }
  });
}

dp_status dp_mesh_vertices(const dp_mesh *mesh, double *out3, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(mesh, "mesh");
    const auto &v = mesh->mesh->vertices;
    if (dp::capi::buffer_ready(out3, capacity, v.size(), count, "out3"))
      for (size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) out3[3 * i + k] = v[i][k];
  });
}

dp_status dp_mesh_triangles(const dp_mesh *mesh, uint32_t *out3, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(mesh, "mesh");
    const auto &t = mesh->mesh->triangles;
    if (dp::capi::buffer_ready(out3, capacity, t.size(), count, "out3"))
      for (size_t i = 0; i < t.size(); ++i)
        for (int k = 0; k < 3; ++k) out3[3 * i + k] = t[i][k];
  });
}

}  // extern "C"
