// load_mesh: the checks of our own (arguments, file) in the caller's process, then the
// file's reader: demoplan's own for STL, OBJ and PLY (mesh_read.hpp), in this process;
// for COLLADA and glTF the format framing checks and assimp, isolated by default
// (core/isolated_loader.hpp). Then the validation of what came back, whichever way it was read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/isolated_loader.hpp"
#include "core/log.hpp"
#include "core/stop.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_precheck.hpp"
#include "geometry/mesh_read.hpp"

namespace dp {
namespace {

Mesh read_with_assimp(const std::string &data, const std::string &path, const std::string &ext,
                      double scale, int32_t up_axis, CallLimits *limits) {
  precheck_mesh_data(data, path, ext);
  check_mesh_side_files(data, path, ext);
  stop_if(limits, "checking the mesh file");
  if (!isolation_enabled()) return import_mesh(path, scale, up_axis);
  char scale_text[32];
  std::snprintf(scale_text, sizeof scale_text, "%.17g", scale);
  return decode_mesh(run_isolated(mesh_loader, "mesh", path, {scale_text, std::to_string(up_axis)},
                                  "mesh file '" + path + "'", limits),
                     path);
}

}  // namespace

bool mesh_extension_supported(const std::string &path) {
  static const char *const known[] = {"stl", "obj", "ply", "dae", "gltf", "glb"};
  const std::string ext = lower_extension(path);
  return std::find(std::begin(known), std::end(known), ext) != std::end(known);
}

Mesh load_mesh(const std::string &path, double scale, int32_t up_axis, CallLimits *limits) {
  require(std::isfinite(scale) && scale > 0, DP_ERR_OUT_OF_RANGE,
          "scale must be finite and > 0, got " + std::to_string(scale));
  require(up_axis == DP_UP_AXIS_KEEP || up_axis == DP_UP_AXIS_CONVERT, DP_ERR_UNKNOWN_NAME,
          "up_axis " + std::to_string(up_axis) + " is not DP_UP_AXIS_KEEP or DP_UP_AXIS_CONVERT");
  const std::string ext = lower_extension(path);
  std::error_code ec;
  require(std::filesystem::exists(path, ec), DP_ERR_IO, path + ": file not found");
  require(
      mesh_extension_supported(path), DP_ERR_UNSUPPORTED,
      path + ": unknown mesh extension '" + ext + "' (supported: .stl .obj .ply .dae .gltf .glb)");
  const std::string data = read_mesh_file(path);
  require(!data.empty(), DP_ERR_PARSE, path + ": the file is empty");
  Mesh mesh = has_own_mesh_reader(ext) ? read_own_mesh(data, path, ext, scale, limits)
                                       : read_with_assimp(data, path, ext, scale, up_axis, limits);
  if (mesh.dropped_primitives > 0)
    log(DP_LOG_WARNING, path + ": dropped " + std::to_string(mesh.dropped_primitives) +
                            " line/point primitives (only triangles are kept)");
  if (mesh.triangles.empty())
    throw Error(DP_ERR_BAD_MESH,
                path + ": no triangles" +
                    (mesh.dropped_primitives ? " (only " + std::to_string(mesh.dropped_primitives) +
                                                   " line/point primitives)"
                                             : std::string()));
  finish_mesh(mesh, path);
  return mesh;
}

}  // namespace dp
