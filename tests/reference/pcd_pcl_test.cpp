// Our PCD writers checked against PCL 1.13 itself: PCL must read what we write, and what we
// write must be byte for byte what pcl::io::savePCDFileBinary writes for the same cloud.

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>
#include "tests/support/scratch_dir.hpp"

#include "render/io/pcd_io.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;

class PcdReferenceTest : public testing::ScratchDirTest {};

using testing::slurp;

/// A QVGA frame with a pattern of hits and holes, colours and labels.
Frame patterned_frame() {
  Frame f;
  f.reset(SensorModel::kinect_qvga());
  for (int v = 0; v < f.height(); ++v) {
    for (int u = 0; u < f.width(); ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width() + u;
      if ((u * 7 + v * 3) % 11 == 0) continue;  // no return
      const float z = 0.6f + 0.013f * static_cast<float>((u + 2 * v) % 300);
      f.points[i] = f.sensor.ray(static_cast<float>(u), static_cast<float>(v)) * z;
      f.rgb[i] = {static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(v),
                  static_cast<std::uint8_t>(u ^ v)};
      f.instance_id[i] = static_cast<std::uint16_t>(1 + (u / 40) + 8 * (v / 60));
    }
  }
  return f;
}

Eigen::Isometry3d some_viewpoint() {
  Eigen::Isometry3d vp = Eigen::Isometry3d::Identity();
  vp.translation() = Eigen::Vector3d(0.123456789, -1.5, 2.0 / 3.0);
  vp.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitX()))
                    .toRotationMatrix();
  return vp;
}

/// The PCL cloud the frame stands for, built the way a PCL user would.
pcl::PointCloud<pcl::PointXYZRGBL> to_pcl(const Frame& f, const Eigen::Isometry3d& vp) {
  pcl::PointCloud<pcl::PointXYZRGBL> cloud(static_cast<std::uint32_t>(f.width()),
                                           static_cast<std::uint32_t>(f.height()));
  for (std::size_t i = 0; i < f.size(); ++i) {
    pcl::PointXYZRGBL& p = cloud[i];
    p.x = f.points[i].x();
    p.y = f.points[i].y();
    p.z = f.points[i].z();
    p.r = f.rgb[i][0];
    p.g = f.rgb[i][1];
    p.b = f.rgb[i][2];
    p.label = f.instance_id[i];
  }
  cloud.is_dense = false;
  cloud.sensor_origin_ << vp.translation().cast<float>(), 0.0f;
  cloud.sensor_orientation_ = Eigen::Quaterniond(vp.rotation()).cast<float>();
  return cloud;
}

template <typename Cloud>
std::string pcl_bytes_of(const fs::path& file, const Cloud& cloud) {
  EXPECT_EQ(pcl::io::savePCDFileBinary(file.string(), cloud), 0);
  return slurp(file);
}

/// Header up to and including "DATA binary\n", for readable failure messages.
std::string header_of(const std::string& bytes) {
  return bytes.substr(0, bytes.find("DATA binary\n") + 12);
}

TEST_F(PcdReferenceTest, FrameBytesEqualPclsOwn) {
  const Frame f = patterned_frame();
  for (const Eigen::Isometry3d& vp :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), some_viewpoint()}) {
    write_frame_pcd(dir_ / "ours.pcd", f, vp);
    const std::string ours = slurp(dir_ / "ours.pcd");
    const std::string theirs = pcl_bytes_of(dir_ / "pcl.pcd", to_pcl(f, vp));
    EXPECT_EQ(header_of(ours), header_of(theirs));
    EXPECT_EQ(ours.size(), theirs.size());
    EXPECT_TRUE(ours == theirs) << "data sections differ";
  }
}

TEST_F(PcdReferenceTest, PclReadsFrameAsPointXYZRGBL) {
  const Frame f = patterned_frame();
  const Eigen::Isometry3d vp = some_viewpoint();
  const fs::path file = dir_ / "frame.pcd";
  write_frame_pcd(file, f, vp);

  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), cloud), 0);
  EXPECT_EQ(cloud.width, 320u);
  EXPECT_EQ(cloud.height, 240u);
  EXPECT_TRUE(cloud.isOrganized());
  EXPECT_FALSE(cloud.is_dense);
  ASSERT_EQ(cloud.size(), f.size());
  std::size_t holes = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const pcl::PointXYZRGBL& p = cloud[i];
    if (std::isnan(f.points[i].x())) {
      ++holes;
      ASSERT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z)) << i;
    } else {
      ASSERT_EQ(p.x, f.points[i].x()) << i;
      ASSERT_EQ(p.y, f.points[i].y()) << i;
      ASSERT_EQ(p.z, f.points[i].z()) << i;
    }
    ASSERT_EQ(p.r, f.rgb[i][0]) << i;
    ASSERT_EQ(p.g, f.rgb[i][1]) << i;
    ASSERT_EQ(p.b, f.rgb[i][2]) << i;
    ASSERT_EQ(p.a, 255) << i;
    ASSERT_EQ(p.label, f.instance_id[i]) << i;
  }
  EXPECT_GT(holes, 0u);
  // The unstructured access of an organized cloud matches (u, v) addressing.
  EXPECT_EQ(cloud.at(7, 5).label, f.instance_id[5 * 320 + 7]);

  const Eigen::Vector3f t = vp.translation().cast<float>();
  EXPECT_EQ(cloud.sensor_origin_[3], 0.0f);
  // VIEWPOINT holds 6 significant digits, so the pose comes back to about 1e-6.
  EXPECT_TRUE(cloud.sensor_origin_.head<3>().isApprox(t, 1e-5f));
  const Eigen::Quaternionf q = Eigen::Quaterniond(vp.rotation()).cast<float>();
  EXPECT_NEAR(cloud.sensor_orientation_.w(), q.w(), 1e-5f);
  EXPECT_NEAR(cloud.sensor_orientation_.x(), q.x(), 1e-5f);
  EXPECT_NEAR(cloud.sensor_orientation_.y(), q.y(), 1e-5f);
  EXPECT_NEAR(cloud.sensor_orientation_.z(), q.z(), 1e-5f);
}

TEST_F(PcdReferenceTest, ExactViewpointWhenRepresentable) {
  Frame f = patterned_frame();
  Eigen::Isometry3d vp = Eigen::Isometry3d::Identity();
  vp.translation() = Eigen::Vector3d(0.5, -1.25, 3.0);
  vp.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  write_frame_pcd(dir_ / "f.pcd", f, vp);
  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((dir_ / "f.pcd").string(), cloud), 0);
  EXPECT_EQ(cloud.sensor_origin_, Eigen::Vector4f(0.5f, -1.25f, 3.0f, 0.0f));
  const Eigen::Quaternionf q = Eigen::Quaterniond(vp.rotation()).cast<float>();
  EXPECT_NEAR(cloud.sensor_orientation_.angularDistance(q), 0.0f, 1e-5f);
}

TEST_F(PcdReferenceTest, PclReadsFrameAsPointCloud2) {
  const Frame f = patterned_frame();
  const fs::path file = dir_ / "frame.pcd";
  write_frame_pcd(file, f);
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), blob, origin, orientation), 0);
  EXPECT_EQ(blob.width, 320u);
  EXPECT_EQ(blob.height, 240u);
  EXPECT_FALSE(blob.is_dense);
  EXPECT_EQ(blob.point_step, 20u);
  EXPECT_EQ(blob.row_step, 20u * 320u);
  ASSERT_EQ(blob.fields.size(), 5u);
  const char* names[] = {"x", "y", "z", "rgba", "label"};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(blob.fields[k].name, names[k]);
    EXPECT_EQ(blob.fields[k].offset, 4 * k);
    EXPECT_EQ(blob.fields[k].count, 1u);
    EXPECT_EQ(blob.fields[k].datatype,
              k < 3 ? pcl::PCLPointField::FLOAT32 : pcl::PCLPointField::UINT32);
  }
  EXPECT_EQ(origin, Eigen::Vector4f::Zero());
  EXPECT_EQ(orientation.coeffs(), Eigen::Quaternionf::Identity().coeffs());
  const std::string bytes = slurp(file);
  const std::size_t data = header_of(bytes).size();
  ASSERT_EQ(blob.data.size(), bytes.size() - data);
  EXPECT_TRUE(std::memcmp(blob.data.data(), bytes.data() + data, blob.data.size()) == 0);
}

PointSet sample_points(bool colours, bool normals) {
  PointSet s;
  for (int i = 0; i < 1000; ++i) {
    const float a = 0.01f * static_cast<float>(i);
    s.points.emplace_back(std::cos(a), std::sin(a), 0.001f * static_cast<float>(i));
    if (colours)
      s.colors.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(3 * i),
                          static_cast<std::uint8_t>(255 - i % 256)});
    if (normals)
      s.normals.emplace_back(Eigen::Vector3f(std::cos(a), std::sin(a), 0.5f).normalized());
  }
  return s;
}

template <typename PointT>
void fill(PointT& p, const PointSet& s, std::size_t i) {
  p.x = s.points[i].x();
  p.y = s.points[i].y();
  p.z = s.points[i].z();
  if constexpr (pcl::traits::has_color_v<PointT>) {
    p.r = s.colors[i][0];
    p.g = s.colors[i][1];
    p.b = s.colors[i][2];
  }
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    p.normal_x = s.normals[i].x();
    p.normal_y = s.normals[i].y();
    p.normal_z = s.normals[i].z();
  }
}

template <typename PointT>
void expect_points_match_pcl(const fs::path& dir, bool colours, bool normals) {
  const PointSet s = sample_points(colours, normals);
  write_points_pcd(dir / "ours.pcd", s);
  pcl::PointCloud<PointT> cloud;
  for (std::size_t i = 0; i < s.size(); ++i) {
    PointT p;
    fill(p, s, i);
    cloud.push_back(p);
  }
  const std::string theirs = pcl_bytes_of(dir / "pcl.pcd", cloud);
  const std::string ours = slurp(dir / "ours.pcd");
  EXPECT_EQ(header_of(ours), header_of(theirs));
  EXPECT_TRUE(ours == theirs) << "data sections differ";

  pcl::PointCloud<PointT> back;
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "ours.pcd").string(), back), 0);
  EXPECT_EQ(back.width, s.size());
  EXPECT_EQ(back.height, 1u);
  EXPECT_TRUE(back.is_dense);
  ASSERT_EQ(back.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    PointT want;
    fill(want, s, i);
    ASSERT_EQ(back[i].getVector3fMap(), want.getVector3fMap()) << i;
    if constexpr (pcl::traits::has_color_v<PointT>) {
      ASSERT_EQ(back[i].rgba, want.rgba) << i;
    }
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      ASSERT_EQ(back[i].getNormalVector3fMap(), want.getNormalVector3fMap()) << i;
    }
  }
}

TEST_F(PcdReferenceTest, PointSetXYZ) {
  expect_points_match_pcl<pcl::PointXYZ>(dir_, false, false);
}
TEST_F(PcdReferenceTest, PointSetXYZRGB) {
  expect_points_match_pcl<pcl::PointXYZRGB>(dir_, true, false);
}
TEST_F(PcdReferenceTest, PointSetNormal) {
  expect_points_match_pcl<pcl::PointNormal>(dir_, false, true);
}
TEST_F(PcdReferenceTest, PointSetXYZRGBNormal) {
  expect_points_match_pcl<pcl::PointXYZRGBNormal>(dir_, true, true);
}

TEST_F(PcdReferenceTest, PointSetAsPointCloud2) {
  const PointSet s = sample_points(true, true);
  write_points_pcd(dir_ / "p.pcd", s);
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile((dir_ / "p.pcd").string(), blob), 0);
  EXPECT_EQ(blob.width, 1000u);
  EXPECT_EQ(blob.height, 1u);
  EXPECT_EQ(blob.point_step, 32u);
  ASSERT_EQ(blob.fields.size(), 8u);
  EXPECT_EQ(blob.fields[3].name, "rgb");
  EXPECT_EQ(blob.fields[7].name, "curvature");
}

TEST_F(PcdReferenceTest, EmptyPointSet) {
  write_points_pcd(dir_ / "empty.pcd", PointSet{});
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.height = 1;  // what PCL sets once points are added; a default cloud says 0
  EXPECT_EQ(slurp(dir_ / "empty.pcd"), pcl_bytes_of(dir_ / "pcl.pcd", cloud));
  // Read back as PCL's untyped cloud: pcl::fromPCLPointCloud2 binds a reference to the first
  // point of an empty cloud (undefined behaviour that UBSan reports inside PCL 1.13).
  pcl::PCLPointCloud2 back;
  EXPECT_EQ(pcl::io::loadPCDFile((dir_ / "empty.pcd").string(), back), 0);
  EXPECT_EQ(std::size_t(back.width) * back.height, 0u);
  EXPECT_TRUE(back.data.empty());
}

}  // namespace
}  // namespace kinsim
