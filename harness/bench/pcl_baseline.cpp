/// The one translation unit of the kinsim executable that sees PCL's headers.

#include "harness/bench/pcl_baseline.hpp"

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/pfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <algorithm>

#include "common/stopwatch.hpp"

namespace kinsim::harness {

struct PclBaseline::Clouds {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::PointCloud<pcl::Normal>::Ptr normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
};

namespace {

void to_core(const pcl::PointCloud<pcl::Normal>& in, core::NormalCloud& out) {
  out.normals.resize(in.size());
  out.curvature.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out.normals[i] = Eigen::Vector3f(in[i].normal_x, in[i].normal_y, in[i].normal_z);
    out.curvature[i] = in[i].curvature;
  }
}

}  // namespace

PclBaseline::PclBaseline(const core::OrganizedCloud& cloud) : clouds_(std::make_unique<Clouds>()) {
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

PclBaseline::~PclBaseline() = default;

double PclBaseline::normals(float radius, core::NormalCloud& out) {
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

double PclBaseline::integral_image_normals(const core::NormalOptions& fast,
                                           core::NormalCloud& out) {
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

void PclBaseline::set_normals(const core::NormalCloud& normals) {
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

double PclBaseline::pfh(const std::vector<int>& indices, float radius,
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

double PclBaseline::fpfh(float radius, int threads, std::vector<core::FpfhSignature>& out) {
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

}  // namespace kinsim::harness
