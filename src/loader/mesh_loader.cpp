// demoplan-mesh-loader: meshes through assimp (geometry/mesh_import.hpp), isolated.
#include <cstdlib>

#include "core/error.hpp"
#include "geometry/mesh_import.hpp"
#include "loader/loader_main.hpp"

int main(int argc, char **argv) {
  return dp::loader_main(
      argc, argv,
      [](const std::string &kind, const std::string &file, const std::vector<std::string> &args) {
        dp::require(kind == "mesh" && args.size() == 2, DP_ERR_INVALID_ARGUMENT,
                    "demoplan-mesh-loader: expected kind 'mesh' with a scale and an up axis");
        return dp::encode_mesh(dp::import_mesh(file, std::strtod(args[0].c_str(), nullptr),
                                               static_cast<int32_t>(std::atoi(args[1].c_str()))));
      });
}
