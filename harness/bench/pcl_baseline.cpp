/// The one translation unit that sees PCL's headers: the PCL baseline module of `kinsim bench
/// core` (kinsim_pcl_baseline.so), loaded by baseline_module.cpp.

#include "harness/bench/pcl_baseline.hpp"

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/pfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <stdexcept>

#include "common/stopwatch.hpp"

namespace kinsim::harness {

namespace {

void to_core(const pcl::PointCloud<pcl::Normal>& in, core::NormalCloud& out) {
  out.normals.resize(in.size());
  out.curvature.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out.normals[i] = Eigen::Vector3f(in[i].normal_x, in[i].normal_y, in[i].normal_z);
    out.curvature[i] = in[i].curvature;
  }
}

class Pcl final : public PclBaseline {
 public:
  explicit Pcl(const core::OrganizedCloud& cloud);
  double normals(float radius, core::NormalCloud& out) override;
  double integral_image_normals(const core::NormalOptions& fast, core::NormalCloud& out) override;
  void set_normals(const core::NormalCloud& normals) override;
  double pfh(const std::vector<int>& indices, float radius,
             std::vector<core::PfhSignature>& out) override;
  double fpfh(float radius, int threads, std::vector<core::FpfhSignature>& out) override;
  double save_pcd(const std::string& path, bool compressed) override;
  double load_pcd(const std::string& path) override;

 private:
  struct Clouds {
    pcl::PointCloud<pcl::PointXYZ>::Ptr points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::PointCloud<pcl::Normal>::Ptr normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  };
  std::unique_ptr<Clouds> clouds_;
};

Pcl::Pcl(const core::OrganizedCloud& cloud) : clouds_(std::make_unique<Clouds>()) {
  auto& p = *clouds_->points;
  p.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    p[i] = pcl::PointXYZ(cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z());
  p.width = cloud.width;
  p.height = cloud.height;
  p.is_dense = false;
  p.sensor_origin_ =
      Eigen::Vector4f(cloud.viewpoint.x(), cloud.viewpoint.y(), cloud.viewpoint.z(), 0.0f);
}

double Pcl::normals(float radius, core::NormalCloud& out) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(clouds_->points);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  /// The core's radius is a float; widening it keeps r² bit-identical on both sides.
  ne.setRadiusSearch(double(radius));
  pcl::PointCloud<pcl::Normal> result;
  Stopwatch clock;
  ne.compute(result);
  const double ms = clock.millis();
  to_core(result, out);
  return ms;
}

double Pcl::integral_image_normals(const core::NormalOptions& fast, core::NormalCloud& out) {
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
  ne.setMaxDepthChangeFactor(fast.max_depth_change_factor);
  ne.setNormalSmoothingSize(fast.normal_smoothing_size);
  ne.setInputCloud(clouds_->points);
  pcl::PointCloud<pcl::Normal> result;
  Stopwatch clock;
  ne.compute(result);
  const double ms = clock.millis();
  to_core(result, out);
  return ms;
}

void Pcl::set_normals(const core::NormalCloud& normals) {
  auto& n = *clouds_->normals;
  n.resize(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Eigen::Vector3f& v = normals.normals[i];
    n[i] = pcl::Normal(v.x(), v.y(), v.z());
    n[i].curvature = normals.curvature[i];
  }
  n.width = clouds_->points->width;
  n.height = clouds_->points->height;
  n.is_dense = false;
}

double Pcl::pfh(const std::vector<int>& indices, float radius,
                std::vector<core::PfhSignature>& out) {
  pcl::PFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::PFHSignature125> pfh;
  pfh.setInputCloud(clouds_->points);
  pfh.setInputNormals(clouds_->normals);
  pfh.setIndices(std::make_shared<pcl::Indices>(indices.begin(), indices.end()));
  pfh.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  pfh.setRadiusSearch(double(radius));
  pcl::PointCloud<pcl::PFHSignature125> result;
  Stopwatch clock;
  pfh.compute(result);
  const double ms = clock.millis();
  out.resize(result.size());
  for (std::size_t i = 0; i < result.size(); ++i)
    std::copy(std::begin(result[i].histogram), std::end(result[i].histogram), out[i].begin());
  return ms;
}

double Pcl::fpfh(float radius, int threads, std::vector<core::FpfhSignature>& out) {
  pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh(
      static_cast<unsigned>(threads));
  fpfh.setInputCloud(clouds_->points);
  fpfh.setInputNormals(clouds_->normals);
  fpfh.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  fpfh.setRadiusSearch(double(radius));
  pcl::PointCloud<pcl::FPFHSignature33> result;
  Stopwatch clock;
  fpfh.compute(result);
  const double ms = clock.millis();
  out.resize(result.size());
  for (std::size_t i = 0; i < result.size(); ++i)
    std::copy(std::begin(result[i].histogram), std::end(result[i].histogram), out[i].begin());
  return ms;
}

double Pcl::save_pcd(const std::string& path, bool compressed) {
  pcl::PointCloud<pcl::PointNormal> cloud;
  pcl::concatenateFields(*clouds_->points, *clouds_->normals, cloud);
  cloud.sensor_origin_ = clouds_->points->sensor_origin_;
  Stopwatch clock;
  const int status = compressed ? pcl::io::savePCDFileBinaryCompressed(path, cloud)
                                : pcl::io::savePCDFileBinary(path, cloud);
  const double ms = clock.millis();
  if (status != 0) throw std::runtime_error(path + ": PCL could not write it");
  return ms;
}

double Pcl::load_pcd(const std::string& path) {
  pcl::PointCloud<pcl::PointNormal> cloud;
  Stopwatch clock;
  const int status = pcl::io::loadPCDFile(path, cloud);
  const double ms = clock.millis();
  if (status != 0) throw std::runtime_error(path + ": PCL could not read it");
  return ms;
}

}  // namespace

}  // namespace kinsim::harness

/// The module's one entry point, looked up by name (baseline_module.cpp).
extern "C" kinsim::harness::PclBaseline* kinsim_pcl_baseline_create(
    const kinsim::core::OrganizedCloud& cloud) {
  return new kinsim::harness::Pcl(cloud);
}
