// Mesh files through assimp. assimp is permissive (it "loads" some garbage and some
// loaders trust the indices they read), so this file checks the indices before
// post-processing dereferences them. It runs in the isolated loader by default
// (mesh_load.cpp), so a crash or hang of assimp's never reaches the caller.
#include "geometry/mesh_import.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/log.hpp"
#include "geometry/mesh_precheck.hpp"

namespace dp {
namespace {

// Before post-processing (which dereferences indices), every face must index a vertex of
// its mesh and every vertex must be finite.
void check_raw_scene(const aiScene &scene, const std::string &path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh &mesh = *scene.mMeshes[m];
    const std::string where = path + ": mesh " + std::to_string(m);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D &p = mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(
            DP_ERR_BAD_MESH,
            where + " vertex " + std::to_string(v) + " is " +
                (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z) ? "NaN" : "infinite"));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace &face = mesh.mFaces[f];
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw Error(DP_ERR_BAD_MESH, where + " face " + std::to_string(f) + " uses vertex " +
                                           std::to_string(face.mIndices[k]) +
                                           ", but the mesh has only " +
                                           std::to_string(mesh.mNumVertices) + " vertices");
    }
  }
}

// assimp reports everything as one error string; an index it rejects is a bad mesh, the
// rest is a file that could not be parsed.
Error import_error(const std::string &path, const std::string &ext, const std::string &msg) {
  if (msg.find("index out of range") != std::string::npos)
    return Error(DP_ERR_BAD_MESH, path + ": " + msg);
  if (msg.find("No suitable reader") != std::string::npos)
    return Error(DP_ERR_PARSE, path + ": not a valid ." + ext + " file (" + msg + ")");
  return Error(DP_ERR_PARSE, path + ": " + msg);
}

Eigen::Affine3d to_eigen(const aiMatrix4x4 &m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return Eigen::Affine3d(e);
}

// Appends the triangles of one mesh instance, keeping only the vertices they use.
void append_instance(const aiMesh &in, const Eigen::Affine3d &T, Mesh &out) {
  std::vector<int64_t> remap(in.mNumVertices, -1);
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace &face = in.mFaces[f];
    if (face.mNumIndices != 3) {
      ++out.dropped_primitives;  // lines and points (polygons are triangulated already)
      continue;
    }
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const unsigned idx = face.mIndices[k];
      if (remap[idx] < 0) {
        remap[idx] = static_cast<int64_t>(out.vertices.size());
        const aiVector3D &p = in.mVertices[idx];
        out.vertices.push_back(T * Eigen::Vector3d(p.x, p.y, p.z));
      }
      tri[k] = static_cast<uint32_t>(remap[idx]);
    }
    out.triangles.push_back(tri);
  }
}

// Walks the node tree, composing transforms from the root, so that every instance of a
// mesh lands where the file places it.
void collect(const aiScene &scene, const aiNode &node, const Eigen::Affine3d &parent, Mesh &out,
             int depth, const std::string &path) {
  require(depth < 1000, DP_ERR_PARSE, path + ": node tree deeper than 1000 levels");
  const Eigen::Affine3d T = parent * to_eigen(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    require(node.mMeshes[i] < scene.mNumMeshes, DP_ERR_PARSE,
            path + ": node '" + node.mName.C_Str() + "' refers to a missing mesh");
    append_instance(*scene.mMeshes[node.mMeshes[i]], T, out);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) collect(scene, *node.mChildren[c], T, out, depth + 1, path);
}

}  // namespace

Mesh import_mesh(const std::string &path, double scale, int32_t up_axis) {
  const std::string ext = lower_extension(path);
  Assimp::Importer importer;
  // assimp rotates every COLLADA file to Y-up unless told not to; KEEP reads the
  // coordinates as stored, CONVERT lets assimp go to Y-up and then turns Y-up into Z-up.
  importer.SetPropertyInteger(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION,
                              up_axis == DP_UP_AXIS_KEEP ? 1 : 0);
  // A file without geometry must stay empty, not grow a fake skeleton mesh.
  importer.SetPropertyInteger(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, 1);
  // Position is all that matters: dropping the rest lets vertices join by position alone.
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);

  const aiScene *raw = importer.ReadFile(path, 0);
  if (!raw) throw import_error(path, ext, importer.GetErrorString());
  require(raw->mRootNode != nullptr && raw->mNumMeshes > 0, DP_ERR_PARSE,
          path + ": no mesh data found (the file is empty or not a valid ." + ext + " file)");
  check_raw_scene(*raw, path);

  const aiScene *scene = importer.ApplyPostProcessing(
      aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene) throw Error(DP_ERR_PARSE, path + ": " + importer.GetErrorString());

  Eigen::Affine3d root = Eigen::Affine3d::Identity();
  root.linear() *= scale;
  if (up_axis == DP_UP_AXIS_CONVERT && ext == "dae") {
    Eigen::Matrix3d y_up_to_z_up;  // +90 deg about x, written exactly
    y_up_to_z_up << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    root.linear() = root.linear() * y_up_to_z_up;
  }

  Mesh mesh;
  collect(*scene, *scene->mRootNode, root, mesh, 0, path);
  return mesh;
}

}  // namespace dp
