// Collision meshes of URDF links through the geometry module's loader: the vendor meshes
// load (COLLADA kept z-up, STL), files are shared, URDF scales apply, and an unreadable
// mesh names its link.
#include "robot/link_geometry.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "robot_data.hpp"

namespace {

namespace fs = std::filesystem;

TEST(LinkGeometry, VendorNextageMeshesLoadUpright) {
  REQUIRE_FILE(dp_test::vendor_nextage());
  const dp::RobotModel m = dp::load_urdf(dp_test::vendor_nextage(), {});
  const dp::LinkMeshes lm = dp::load_link_meshes(m);
  ASSERT_EQ(lm.meshes.size(), m.links.size());
  for (size_t l = 0; l < m.links.size(); ++l) {
    ASSERT_EQ(lm.meshes[l].size(), 1u) << m.links[l].name;
    ASSERT_NE(lm.meshes[l][0], nullptr);
    EXPECT_GT(lm.meshes[l][0]->triangles.size(), 10u) << m.links[l].name;
  }
  // The waist mesh holds the stand: taller (z) than wide, which a Y_UP -> Z_UP rotation
  // applied to already z-up coordinates would turn on its side.
  const dp::Mesh &waist = *lm.meshes[m.find_link("WAIST")][0];
  const Eigen::Vector3d extent = waist.max - waist.min;
  EXPECT_GT(extent.z(), extent.x());
  EXPECT_GT(extent.z(), extent.y());
}

TEST(LinkGeometry, VendorUr5eStlMeshesLoad) {
  REQUIRE_FILE(dp_test::vendor_ur5e());
  const dp::RobotModel m = dp::load_urdf(dp_test::vendor_ur5e(), {});
  const dp::LinkMeshes lm = dp::load_link_meshes(m);
  int meshes = 0;
  for (const auto &link : lm.meshes)
    for (const auto &mesh : link) meshes += mesh != nullptr;
  EXPECT_EQ(meshes, 7);
}

TEST(LinkGeometry, SharedFilesLoadOnceAndScalesApply) {
  const fs::path dir = fs::temp_directory_path() / ("dp_link_geometry_" + std::to_string(getpid()));
  fs::create_directories(dir);
  {
    std::ofstream stl(dir / "tri.stl");
    stl << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
           "endloop\nendfacet\nendsolid t\n";
  }
  const std::string xml = R"(<robot name="r">
    <link name="a"><collision><geometry><mesh filename="tri.stl"/></geometry></collision>
      <collision><geometry><box size="1 1 1"/></geometry></collision></link>
    <link name="b"><collision><geometry><mesh filename="tri.stl"/></geometry></collision>
      <collision><geometry><mesh filename="tri.stl" scale="2 3 4"/></geometry></collision></link>
    <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)";
  const dp::RobotModel m = dp::parse_urdf(xml, dir.string(), {});
  int calls = 0;
  const dp::LinkMeshes lm = dp::load_link_meshes(m, [&](const std::string &path) {
    ++calls;
    return dp::load_urdf_mesh(path);
  });
  EXPECT_EQ(calls, 2);  // one file, two scales
  EXPECT_EQ(lm.meshes[0][1], nullptr);
  EXPECT_EQ(lm.meshes[0][0], lm.meshes[1][0]);
  EXPECT_EQ(lm.meshes[1][1]->max, Eigen::Vector3d(2, 3, 0));
  fs::remove_all(dir);
}

TEST(LinkGeometry, UnreadableMeshNamesTheLink) {
  const fs::path dir = fs::temp_directory_path() / ("dp_link_bad_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.stl") << "this is not a mesh";
  const dp::RobotModel m = dp::parse_urdf(
      R"(<robot name="r"><link name="arm"><collision><geometry><mesh filename="bad.stl"/></geometry></collision></link></robot>)",
      dir.string(), {});
  try {
    dp::load_link_meshes(m);
    ADD_FAILURE() << "garbage mesh loaded";
  } catch (const dp::Error &e) {
    EXPECT_TRUE(e.status() == DP_ERR_PARSE || e.status() == DP_ERR_BAD_MESH) << e.what();
    EXPECT_NE(std::string(e.what()).find("link 'arm': collision mesh 'bad.stl'"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
