#include "render/io/pcd_io.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scratch_dir.hpp"
#include <unistd.h>

namespace kinsim {
namespace {

namespace fs = std::filesystem;

// Byte identity with PCL itself is checked in tests/reference; these pin the format without
// needing PCL.
class PcdTest : public testing::ScratchDirTest {};

using testing::slurp;

template <typename T>
T at(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

Frame test_frame() {
  Frame f;
  f.reset(SensorModel::kinect_qvga());
  const std::size_t i = 5 * 320 + 7;
  f.points[i] = {0.25f, -0.5f, 1.75f};
  f.rgb[i] = {10, 20, 30};
  f.instance_id[i] = 42;
  return f;
}

TEST_F(PcdTest, FrameHeaderAndLayout) {
  const Frame f = test_frame();
  const fs::path file = dir_ / "frame.pcd";
  write_frame_pcd(file, f);
  const std::string bytes = slurp(file);
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS x y z rgba label\n"
      "SIZE 4 4 4 4 4\n"
      "TYPE F F F U U\n"
      "COUNT 1 1 1 1 1\n"
      "WIDTH 320\n"
      "HEIGHT 240\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS 76800\n"
      "DATA binary\n";
  ASSERT_EQ(bytes.size(), header.size() + 76800u * 20u);
  EXPECT_EQ(bytes.substr(0, header.size()), header);

  const std::size_t hit = header.size() + (5 * 320 + 7) * 20;
  EXPECT_EQ(at<float>(bytes, hit), 0.25f);
  EXPECT_EQ(at<float>(bytes, hit + 4), -0.5f);
  EXPECT_EQ(at<float>(bytes, hit + 8), 1.75f);
  EXPECT_EQ(at<std::uint32_t>(bytes, hit + 12), 0xff0a141eu);
  EXPECT_EQ(at<std::uint32_t>(bytes, hit + 16), 42u);

  const std::size_t miss = header.size();
  EXPECT_TRUE(std::isnan(at<float>(bytes, miss)));
  EXPECT_TRUE(std::isnan(at<float>(bytes, miss + 8)));
  EXPECT_EQ(at<std::uint32_t>(bytes, miss + 12), 0xff000000u);
  EXPECT_EQ(at<std::uint32_t>(bytes, miss + 16), 0u);
}

TEST_F(PcdTest, ViewpointLine) {
  const fs::path file = dir_ / "vp.pcd";
  Eigen::Isometry3d vp = Eigen::Isometry3d::Identity();
  vp.translation() = Eigen::Vector3d(1.5, -2.0, 0.125);
  vp.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  write_frame_pcd(file, test_frame(), vp);
  const std::string bytes = slurp(file);
  EXPECT_NE(bytes.find("\nVIEWPOINT 1.5 -2 0.125 0.707107 0 0 0.707107\n"), std::string::npos)
      << bytes.substr(0, 300);
}

TEST_F(PcdTest, RejectsMismatchedFrame) {
  Frame f = test_frame();
  f.rgb.pop_back();
  EXPECT_THROW(write_frame_pcd(dir_ / "bad.pcd", f), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "bad.pcd"));
}

TEST_F(PcdTest, PointSetFieldsFollowPclTypes) {
  PointSet s;
  s.points = {{1, 2, 3}, {4, 5, 6}};
  const fs::path file = dir_ / "pts.pcd";

  write_points_pcd(file, s);
  std::string bytes = slurp(file);
  EXPECT_NE(bytes.find("\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                       "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n"),
            std::string::npos)
      << bytes;
  EXPECT_EQ(at<float>(bytes, bytes.size() - 4), 6.0f);

  s.colors = {{255, 0, 0}, {0, 0, 255}};
  write_points_pcd(file, s);
  bytes = slurp(file);
  EXPECT_NE(bytes.find("\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\n"), std::string::npos);
  EXPECT_EQ(at<std::uint32_t>(bytes, bytes.size() - 4), 0xff0000ffu);

  s.normals = {{0, 0, 1}, {0, 1, 0}};
  write_points_pcd(file, s);
  bytes = slurp(file);
  EXPECT_NE(bytes.find("\nFIELDS x y z rgb normal_x normal_y normal_z curvature\n"
                       "SIZE 4 4 4 4 4 4 4 4\nTYPE F F F U F F F F\nCOUNT 1 1 1 1 1 1 1 1\n"),
            std::string::npos)
      << bytes;
  const std::size_t last = bytes.size() - 32;
  EXPECT_EQ(at<float>(bytes, last), 4.0f);
  EXPECT_EQ(at<float>(bytes, last + 20), 1.0f);  // normal_y
  EXPECT_EQ(at<float>(bytes, last + 28), 0.0f);  // curvature

  s.colors.clear();
  write_points_pcd(file, s);
  bytes = slurp(file);
  EXPECT_NE(bytes.find("\nFIELDS x y z normal_x normal_y normal_z curvature\n"), std::string::npos);
  EXPECT_EQ(bytes.size() - bytes.find("DATA binary\n") - 12, 2u * 28u);

  s.normals.pop_back();
  EXPECT_THROW(write_points_pcd(file, s), std::runtime_error);
}

}  // namespace
}  // namespace kinsim
