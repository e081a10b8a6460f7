// Pose CSV: every column form of DESIGN.md parses to the same poses, and every kind of
// broken file gets its own status with the line and column in the message.
#include "io/pose_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"

namespace {

dp_status status_of(const std::string &text, std::string *message = nullptr) {
  try {
    dp::parse_pose_csv(text, "demo.csv");
  } catch (const dp::Error &e) {
    if (message) *message = e.what();
    return e.status();
  }
  return DP_OK;
}

// The same two poses in every form: (0.1, 0.2, 0.3) with no rotation, and
// (1, 2, 3) with roll 0.1, pitch 0.2, yaw 0.3.
const double kRoll = 0.1, kPitch = 0.2, kYaw = 0.3;

void expect_reference(const dp::Demo &d, double tol) {
  ASSERT_EQ(d.size(), 2u);
  const dp::Isometry a = dp::pose_from7(&d.poses7[0], "a"), b = dp::pose_from7(&d.poses7[7], "b");
  EXPECT_NEAR((a.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 0, tol);
  EXPECT_NEAR((a.linear() - Eigen::Matrix3d::Identity()).norm(), 0, tol);
  EXPECT_NEAR((b.translation() - Eigen::Vector3d(1, 2, 3)).norm(), 0, tol);
  EXPECT_NEAR((b.linear() - dp::rpy_to_matrix(kRoll, kPitch, kYaw)).norm(), 0, tol);
}

TEST(PoseCsv, QuaternionWithTimes) {
  const Eigen::Quaterniond q(dp::rpy_to_matrix(kRoll, kPitch, kYaw));
  char text[512];
  std::snprintf(
      text, sizeof text,
      "t,x,y,z,qw,qx,qy,qz\n0.5,0.1,0.2,0.3,1,0,0,0\n0.75,1,2,3,%.17g,%.17g,%.17g,%.17g\n", q.w(),
      q.x(), q.y(), q.z());
  const dp::Demo d = dp::parse_pose_csv(text, "demo.csv");
  expect_reference(d, 1e-12);
  EXPECT_TRUE(d.has_times);
  EXPECT_EQ(d.times[0], 0.5);
  EXPECT_EQ(d.times[1], 0.75);
}

TEST(PoseCsv, RpyRadiansWithoutTimesUsesDefaultSpacing) {
  const dp::Demo d =
      dp::parse_pose_csv("x,y,z,roll,pitch,yaw\n0.1,0.2,0.3,0,0,0\n1,2,3,0.1,0.2,0.3\n", "d");
  expect_reference(d, 1e-12);
  EXPECT_FALSE(d.has_times);
  EXPECT_DOUBLE_EQ(d.times[1], 1.0 / 30.0);
}

TEST(PoseCsv, MillimetresDegreesSpacesCommentsAndExtraColumns) {
  const double deg = 180.0 / M_PI;
  char text[512];
  std::snprintf(
      text, sizeof text,
      "# captured by hand\n frame , x_mm, y_mm, z_mm, roll_deg, pitch_deg, yaw_deg, note\n"
      "\n1, 100, 200, 300, 0, 0, 0, a\n2, 1000, 2000, 3000, %.17g, %.17g, %.17g, b\n",
      kRoll * deg, kPitch * deg, kYaw * deg);
  expect_reference(dp::parse_pose_csv(text, "d"), 1e-12);
}

TEST(PoseCsv, RotationMatrixColumns) {
  const Eigen::Matrix3d R = dp::rpy_to_matrix(kRoll, kPitch, kYaw);
  std::string text =
      "x,y,z,r11,r12,r13,r21,r22,r23,r31,r32,r33\n0.1,0.2,0.3,1,0,0,0,1,0,0,0,1\n1,2,3";
  char buf[64];
  for (int k = 0; k < 9; ++k) {
    std::snprintf(buf, sizeof buf, ",%.17g", R(k / 3, k % 3));
    text += buf;
  }
  expect_reference(dp::parse_pose_csv(text + "\n", "d"), 1e-12);
}

TEST(PoseCsv, BadFiles) {
  std::string msg;
  EXPECT_EQ(status_of("", &msg), DP_ERR_PARSE);
  EXPECT_NE(msg.find("empty"), std::string::npos);
  EXPECT_EQ(status_of("# only a comment\n\n"), DP_ERR_PARSE);
  EXPECT_EQ(status_of("1,2,3,1,0,0,0\n1,2,3,1,0,0,0\n", &msg), DP_ERR_PARSE);
  EXPECT_NE(msg.find("header"), std::string::npos);
  EXPECT_EQ(status_of("a,b,c\n1,2,3\n4,5,6\n", &msg), DP_ERR_UNKNOWN_NAME);
  EXPECT_NE(msg.find("position"), std::string::npos);
  EXPECT_EQ(status_of("x,y,z\n1,2,3\n4,5,6\n", &msg), DP_ERR_UNKNOWN_NAME);
  EXPECT_NE(msg.find("orientation"), std::string::npos);
  EXPECT_EQ(status_of("x,y,qw,qx,qy,qz\n", &msg), DP_ERR_UNKNOWN_NAME);
  EXPECT_NE(msg.find("lacks z"), std::string::npos);
  EXPECT_EQ(status_of("x,y,z,roll,pitch,yaw,qw,qx,qy,qz\n"), DP_ERR_UNKNOWN_NAME);
  EXPECT_EQ(status_of("x,y,z,x,roll,pitch,yaw\n"), DP_ERR_PARSE);
  // Ragged row: line 3 has a cell missing.
  EXPECT_EQ(status_of("x,y,z,roll,pitch,yaw\n0,0,0,0,0,0\n0,0,0,0,0\n", &msg), DP_ERR_PARSE);
  EXPECT_NE(msg.find("line 3"), std::string::npos);
  EXPECT_EQ(status_of("x,y,z,roll,pitch,yaw\n0,0,0,0,0,0\n0,0,zz,0,0,0\n", &msg), DP_ERR_PARSE);
  EXPECT_NE(msg.find("column 3 'z'"), std::string::npos);
  EXPECT_EQ(status_of("x,y,z,roll,pitch,yaw\n0,0,0,0,0,0\n0,0,nan,0,0,0\n"), DP_ERR_NOT_FINITE);
  EXPECT_EQ(status_of("x,y,z,roll,pitch,yaw\n0,0,0,0,0,0\n0,0,,0,0,0\n"), DP_ERR_PARSE);
  EXPECT_EQ(status_of("x,y,z,roll,pitch,yaw\n0,0,0,0,0,0\n"), DP_ERR_TOO_FEW_POSES);
  // Bad quaternion on the second data row = line 3.
  EXPECT_EQ(status_of("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,0,0,0,0,0\n", &msg),
            DP_ERR_BAD_QUATERNION);
  EXPECT_NE(msg.find("line 3"), std::string::npos);
  EXPECT_EQ(status_of("x,y,z,r11,r12,r13,r21,r22,r23,r31,r32,r33\n0,0,0,1,0,0,0,1,0,0,0,1\n"
                      "0,0,0,2,0,0,0,1,0,0,0,1\n"),
            DP_ERR_BAD_QUATERNION);
  // Timestamps that repeat or go backwards, named by line.
  EXPECT_EQ(
      status_of("t,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n", &msg),
      DP_ERR_BAD_TIMESTAMPS);
  EXPECT_NE(msg.find("line 4"), std::string::npos);
  EXPECT_EQ(status_of("t,x,y,z,roll,pitch,yaw\n1,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n"),
            DP_ERR_BAD_TIMESTAMPS);
}

TEST(PoseCsv, MissingFileIsIo) {
  try {
    dp::load_pose_csv("/nonexistent/demo.csv");
    FAIL();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_IO);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/demo.csv"), std::string::npos);
  }
}

// Issue 16: defects an integrator met with real exports and odd but legal input.
TEST(PoseCsv, ByteOrderMarkKeepsTheTimeColumn) {
  const dp::Demo d = dp::parse_pose_csv(
      "\xEF\xBB\xBFt,x,y,z,qw,qx,qy,qz\n0.5,0,0,0,1,0,0,0\n0.75,1,0,0,1,0,0,0\n", "bom.csv");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_TRUE(d.has_times);
  EXPECT_EQ(d.times[0], 0.5);
  EXPECT_EQ(d.times[1], 0.75);
}

TEST(PoseCsv, NulInsideACellIsNotANumber) {
  std::string msg;
  const std::string text =
      std::string("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,1") + '\0' + "23,1,0,0,0\n";
  EXPECT_EQ(status_of(text, &msg), DP_ERR_PARSE);
  EXPECT_NE(msg.find("line 3, column 3 'z'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1\\x0023"), std::string::npos) << msg;  // quoted, NUL escaped
  EXPECT_EQ(std::string(msg.c_str()), msg);                   // no NUL in the message
}

TEST(PoseCsv, DenormalsAreNumbersOverflowIsNot) {
  const dp::Demo d =
      dp::parse_pose_csv("x,y,z,qw,qx,qy,qz\n5e-324,0,0,1,0,0,0\n1,0,0,1,0,0,0\n", "d.csv");
  EXPECT_EQ(d.poses7[0], 5e-324);
  std::string msg;
  EXPECT_EQ(status_of("x,y,z,qw,qx,qy,qz\n1e400,0,0,1,0,0,0\n1,0,0,1,0,0,0\n", &msg), DP_ERR_PARSE);
  EXPECT_NE(msg.find("beyond the range of a double"), std::string::npos) << msg;
}

TEST(PoseCsv, HugeCellIsQuotedShort) {
  std::string msg;
  const std::string cell(8 << 20, '7');
  EXPECT_EQ(status_of("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0," + cell + "x,1,0,0,0\n", &msg),
            DP_ERR_PARSE);
  EXPECT_LT(msg.size(), 400u);
  EXPECT_NE(msg.find("(8388609 bytes)"), std::string::npos) << msg;
}

TEST(PoseCsv, OnlyRegularFilesAreRead) {
  for (const char *path : {"/tmp", "/dev/zero", "/dev/null"}) {
    try {
      dp::load_pose_csv(path);
      ADD_FAILURE() << path;
    } catch (const dp::Error &e) {
      EXPECT_EQ(e.status(), DP_ERR_IO) << path;
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace

namespace {

// The quality columns `demoplan capture` writes: `confidence` is kept, the rest ignored.
TEST(PoseCsv, ConfidenceColumnIsKept) {
  const dp::Demo d = dp::parse_pose_csv(
      "t,x,y,z,qw,qx,qy,qz,moving_cameras,fixed_cameras,moving_rms_px,fixed_rms_px,confidence\n"
      "0.0,0,0,0,1,0,0,0,2,3,0.4,0.3,0.92\n"
      "0.1,0,0,0.01,1,0,0,0,1,3,2.5,0.3,0.25\n",
      "capture.csv");
  ASSERT_TRUE(d.has_confidence());
  EXPECT_EQ(d.confidence, (std::vector<double>{0.92, 0.25}));
  const dp::Demo without =
      dp::parse_pose_csv("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n1,0,0,1,0,0,0\n", "a.csv");
  EXPECT_FALSE(without.has_confidence());
  EXPECT_EQ(without.confidence_at(1), 1.0);
}

TEST(PoseCsv, BadConfidenceNamesTheLine) {
  std::string message;
  EXPECT_EQ(
      status_of("x,y,z,qw,qx,qy,qz,confidence\n0,0,0,1,0,0,0,0.5\n# a comment\n1,0,0,1,0,0,0,1.5\n",
                &message),
      DP_ERR_OUT_OF_RANGE);
  EXPECT_NE(message.find("demo.csv: line 4"), std::string::npos) << message;
  EXPECT_NE(message.find("is 1.5"), std::string::npos) << message;
  EXPECT_EQ(status_of("x,y,z,qw,qx,qy,qz,confidence\n0,0,0,1,0,0,0,\n1,0,0,1,0,0,0,1\n", &message),
            DP_ERR_PARSE);
  EXPECT_NE(message.find("'confidence': empty cell"), std::string::npos) << message;
}

}  // namespace
