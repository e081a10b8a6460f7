// URDF loading: the vendor files in the shared data, every supported element from small
// inline robots, and each kind of bad input with its status and message.
#include "robot/urdf_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "robot/resource_path.hpp"
#include "robot_data.hpp"

namespace {

namespace fs = std::filesystem;

// Captures warnings sent to dp::log during a scope.
class LogCapture {
 public:
  LogCapture() { dp::set_log_sink(&LogCapture::sink, this, DP_LOG_WARNING); }
  ~LogCapture() { dp::set_log_sink(nullptr, nullptr, DP_LOG_WARNING); }
  std::string joined() {
    std::lock_guard<std::mutex> l(m_);
    std::string s;
    for (const auto &x : messages_) s += x + "\n";
    return s;
  }

 private:
  static void sink(int32_t, const char *message, void *user) {
    auto *self = static_cast<LogCapture *>(user);
    std::lock_guard<std::mutex> l(self->m_);
    self->messages_.emplace_back(message);
  }
  std::mutex m_;
  std::vector<std::string> messages_;
};

dp::RobotModel parse(const std::string &xml, const dp::UrdfOptions &o = {}) {
  return dp::parse_urdf(xml, "", o, "test.urdf");
}

// Runs f, expects a dp::Error with `status` whose message contains `fragment`.
using dp_test::expect_error;

const char *const two_links = R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/>
    <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1" upper="2" velocity="3" effort="4"/>
  </joint>
</robot>)";

TEST(UrdfModel, ParsesJointOriginAxisAndLimits) {
  const dp::RobotModel m = parse(two_links);
  EXPECT_EQ(m.name, "r");
  ASSERT_EQ(m.links.size(), 2u);
  ASSERT_EQ(m.joints.size(), 1u);
  EXPECT_EQ(m.links[m.root_link].name, "a");
  const dp::UrdfJoint &j = m.joints[0];
  EXPECT_EQ(j.type, dp::JointType::revolute);
  EXPECT_EQ(m.links[j.parent_link].name, "a");
  EXPECT_EQ(m.links[j.child_link].name, "b");
  EXPECT_NEAR((j.origin.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 0, 1e-15);
  EXPECT_NEAR((j.origin.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0,
              1e-15);
  EXPECT_NEAR((j.axis - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-15);  // normalised
  EXPECT_TRUE(j.limits.has_position);
  EXPECT_DOUBLE_EQ(j.limits.lower, -1);
  EXPECT_DOUBLE_EQ(j.limits.upper, 2);
  EXPECT_DOUBLE_EQ(j.limits.velocity, 3);
  EXPECT_DOUBLE_EQ(j.limits.effort, 4);
  EXPECT_EQ(m.find_joint("j"), 0);
  EXPECT_EQ(m.find_link("nope"), -1);
}

TEST(UrdfModel, ParsesJointTypesMimicAndPrimitives) {
  const dp::RobotModel m = parse(R"(<robot name="r">
    <link name="a">
      <collision><origin xyz="0 0 0.5"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
      <collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
    </link>
    <link name="b"><collision><geometry><sphere radius="0.07"/></geometry></collision></link>
    <link name="c"/><link name="d"/>
    <joint name="wheel" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint>
    <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/>
      <limit lower="0" upper="0.2" velocity="0.1" effort="10"/></joint>
    <joint name="follow" type="prismatic"><parent link="c"/><child link="d"/>
      <limit lower="0" upper="0.4" velocity="0.2" effort="10"/>
      <mimic joint="slide" multiplier="2" offset="0.01"/></joint>
  </robot>)");
  const dp::UrdfJoint &wheel = m.joints[m.find_joint("wheel")];
  EXPECT_EQ(wheel.type, dp::JointType::continuous);
  EXPECT_FALSE(wheel.limits.has_position);
  const dp::UrdfJoint &follow = m.joints[m.find_joint("follow")];
  EXPECT_EQ(follow.mimic.joint, m.find_joint("slide"));
  EXPECT_DOUBLE_EQ(follow.mimic.multiplier, 2);
  EXPECT_DOUBLE_EQ(follow.mimic.offset, 0.01);
  const auto &a = m.links[m.find_link("a")].collision;
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].type, dp::ShapeType::box);
  EXPECT_EQ(a[0].size, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(a[0].origin.translation().z(), 0.5);
  EXPECT_EQ(a[1].type, dp::ShapeType::cylinder);
  EXPECT_EQ(a[1].size, Eigen::Vector3d(0.05, 0.4, 0));
  const auto &b = m.links[m.find_link("b")].collision;
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].type, dp::ShapeType::sphere);
  EXPECT_DOUBLE_EQ(b[0].size.x(), 0.07);
}

TEST(UrdfModel, VendorNextageSkipsXacroAndResolvesMeshes) {
  REQUIRE_FILE(dp_test::vendor_nextage());
  LogCapture log;
  const dp::RobotModel m = dp::load_urdf(dp_test::vendor_nextage(), {});
  EXPECT_EQ(m.name, "NextageOpen");
  EXPECT_GT(m.skipped_xacro, 0u);
  EXPECT_NE(log.joined().find("xacro"), std::string::npos) << log.joined();
  int revolute = 0;
  for (const dp::UrdfJoint &j : m.joints) revolute += j.type == dp::JointType::revolute;
  EXPECT_EQ(revolute, 15);
  EXPECT_EQ(m.joints.size(), 15u);  // the transmissions inside xacro macros are gone
  EXPECT_EQ(m.links[m.root_link].name, "WAIST");
  const dp::UrdfJoint &chest = m.joints[m.find_joint("CHEST_JOINT0")];
  EXPECT_DOUBLE_EQ(chest.limits.lower, -2.84489);
  EXPECT_DOUBLE_EQ(chest.limits.velocity, 0.5);
  EXPECT_DOUBLE_EQ(m.joints[m.find_joint("LARM_JOINT1")].limits.effort, 200);
  for (const dp::UrdfLink &l : m.links) {
    ASSERT_EQ(l.collision.size(), 1u) << l.name;
    EXPECT_EQ(l.collision[0].type, dp::ShapeType::mesh);
    EXPECT_TRUE(fs::is_regular_file(l.collision[0].mesh_path)) << l.collision[0].mesh_path;
  }
  EXPECT_DOUBLE_EQ(m.links[m.find_link("WAIST")].collision[0].origin.translation().z(), 0.97);
}

TEST(UrdfModel, VendorUr5eHasFixedFramesAndStlMeshes) {
  REQUIRE_FILE(dp_test::vendor_ur5e());
  const dp::RobotModel m = dp::load_urdf(dp_test::vendor_ur5e(), {});
  EXPECT_EQ(m.links[m.root_link].name, "base_link");
  int moving = 0;
  for (const dp::UrdfJoint &j : m.joints) moving += j.moves();
  EXPECT_EQ(moving, 6);
  EXPECT_EQ(m.joints[m.find_joint("flange-tool0")].type, dp::JointType::fixed);
  EXPECT_DOUBLE_EQ(m.joints[m.find_joint("elbow_joint")].limits.upper, 3.141592653589793);
  const auto &shoulder = m.links[m.find_link("shoulder_link")].collision;
  ASSERT_EQ(shoulder.size(), 1u);
  EXPECT_EQ(fs::path(shoulder[0].mesh_path).filename(), "shoulder.stl");
}

TEST(UrdfModel, PackageDirsAreSearchedFirst) {
  REQUIRE_FILE(dp_test::vendor_ur5e());
  const std::string dir = dp_test::shared_robot("ur5e");
  std::vector<std::string> tried;
  const std::string found = dp::resolve_resource(
      "package://ur_description/meshes/ur5e/collision/base.stl", "", {dir}, &tried);
  EXPECT_EQ(found,
            fs::path(dir + "/ur_description/meshes/ur5e/collision/base.stl").lexically_normal());
  // A folder named like the package is the package itself.
  const std::string pkg = dp_test::shared_robot("ur5e/ur_description");
  EXPECT_EQ(dp::resolve_resource("package://ur_description/meshes/ur5e/collision/base.stl", "",
                                 {pkg}, nullptr),
            found);
  EXPECT_EQ(dp::resolve_resource("package://ur_description/nope.stl", "", {dir}, &tried), "");
  EXPECT_FALSE(tried.empty());
}

TEST(UrdfModel, MissingMeshIsIoUnlessOptional) {
  const std::string xml = R"(<robot name="r"><link name="a"><collision><geometry>
      <mesh filename="package://nothing_here/m.stl"/></geometry></collision></link></robot>)";
  expect_error([&] { parse(xml); }, DP_ERR_IO, "package://nothing_here/m.stl");
  dp::UrdfOptions lenient;
  lenient.require_meshes = false;
  LogCapture log;
  const dp::RobotModel m = parse(xml, lenient);
  EXPECT_TRUE(m.links[0].collision.empty());
  EXPECT_NE(log.joined().find("dropped"), std::string::npos);
  expect_error(
      [&] {
        parse(R"(<robot name="r"><link name="a"><collision><geometry>
      <mesh filename="http://example.com/m.stl"/></geometry></collision></link></robot>)");
      },
      DP_ERR_UNSUPPORTED, "only package://");
}

TEST(UrdfModel, MalformedInputsHaveSpecificMessages) {
  expect_error([] { parse("<robot name='r'><link name='a'></robot>"); }, DP_ERR_PARSE,
               "XML error at line 1");
  expect_error([] { parse("<robbot name='r'/>"); }, DP_ERR_PARSE, "root element is <robbot>");
  expect_error([] { parse("<robot name='r'/>"); }, DP_ERR_PARSE, "no <link>");
  expect_error([] { parse("<robot name='r'><link/></robot>"); }, DP_ERR_PARSE, "has no name");
  expect_error([] { parse("<robot name='r'><link name='a'/><link name='a'/></robot>"); },
               DP_ERR_PARSE, "link 'a' is defined twice");
  const std::string joint =
      "<joint name='j' type='fixed'><parent link='a'/><child link='%'/></joint>";
  auto with_child = [&](const std::string &child) {
    std::string j = joint;
    j.replace(j.find('%'), 1, child);
    return "<robot name='r'><link name='a'/><link name='b'/>" + j + "</robot>";
  };
  expect_error([&] { parse(with_child("ghost")); }, DP_ERR_PARSE,
               "names child link 'ghost', which is not defined");
  expect_error([&] { parse(with_child("a")); }, DP_ERR_PARSE, "connects link 'a' to itself");
  expect_error([] { parse("<robot name='r'><link name='a'/><link name='b'/></robot>"); },
               DP_ERR_PARSE, "2 root links ('a', 'b')");
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'/><link name='b'/><link name='c'/>"
            "<joint name='ab' type='fixed'><parent link='a'/><child link='b'/></joint>"
            "<joint name='cb' type='fixed'><parent link='c'/><child link='b'/></joint></robot>");
      },
      DP_ERR_PARSE, "child of two joints, 'ab' and 'cb'");
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'/><link name='b'/><link name='c'/>"
            "<joint name='ab' type='fixed'><parent link='a'/><child link='b'/></joint>"
            "<joint name='bc' type='fixed'><parent link='b'/><child link='c'/></joint>"
            "<joint name='ca' type='fixed'><parent link='c'/><child link='a'/></joint></robot>");
      },
      DP_ERR_PARSE, "cycle");
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'/><link name='b'/>"
            "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
            "<origin xyz='${x} 0 0'/><limit lower='0' upper='1' velocity='1' "
            "effort='1'/></joint></robot>");
      },
      DP_ERR_PARSE, "expand the file with xacro");
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'/><link name='b'/>"
            "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
            "<limit lower='0' upper='1' velocity='1' effort='1'/><mimic "
            "joint='k'/></joint></robot>");
      },
      DP_ERR_PARSE, "mimics joint 'k', which is not defined");
  // urdfdom's own checks come back with its message.
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'/><link name='b'/>"
            "<joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint></robot>");
      },
      DP_ERR_PARSE, "urdfdom rejected the model");
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'/><link name='b'/>"
            "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
            "<limit lower='2' upper='1' velocity='1' effort='1'/></joint></robot>");
      },
      DP_ERR_PARSE, "lower limit");
  expect_error(
      [] {
        parse(
            "<robot name='r'><link name='a'><collision><geometry><box size='0 1 1'/></geometry>"
            "</collision></link></robot>");
      },
      DP_ERR_PARSE, "size that is not > 0");
}

TEST(UrdfModel, DeeplyNestedXmlIsAParseErrorNotAStackOverflow) {
  // Issue 15: 20,000 nested elements overflowed TinyXML's recursion (a crash).
  std::string deep = "<robot name='r'>\n<link name='a'>";
  for (int i = 0; i < 20000; ++i) deep += "<visual>";
  for (int i = 0; i < 20000; ++i) deep += "</visual>";
  deep += "</link></robot>";
  expect_error([&] { parse(deep); }, DP_ERR_PARSE,
               "line 2: elements nested deeper than 256 levels");
  // A long chain of links is flat XML: 2,000 links load.
  std::string chain = "<robot name='r'><link name='l0'/>";
  for (int i = 1; i < 2000; ++i)
    chain += "<joint name='j" + std::to_string(i) + "' type='fixed'><parent link='l" +
             std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) +
             "'/></joint><link name='l" + std::to_string(i) + "'/>";
  chain += "</robot>";
  EXPECT_NO_THROW(parse(chain));
}

TEST(UrdfModel, UnreadableFileIsIo) {
  expect_error([] { dp::load_urdf("/nonexistent/robot.urdf", {}); }, DP_ERR_IO, "file not found");
  expect_error([] { dp::load_urdf(fs::temp_directory_path().string(), {}); }, DP_ERR_IO,
               "is a directory");
  const fs::path empty =
      fs::temp_directory_path() / ("dp_empty_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(empty).close();
  expect_error([&] { dp::load_urdf(empty.string(), {}); }, DP_ERR_PARSE, "XML error");
  fs::remove(empty);
}

}  // namespace
