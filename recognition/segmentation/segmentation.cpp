// The one translation unit of kinsim::recognition's segmentation that sees PCL.
#include "recognition/segmentation/segmentation.hpp"

#include <algorithm>
#include <stdexcept>

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/sac_model_plane.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <Eigen/Eigenvalues>

#include "common/parallel.hpp"
#include "core/motion/connected_regions.hpp"
#include "recognition/segmentation/organized_clusters.hpp"
#include "recognition/segmentation/plane_prism.hpp"

namespace kinsim::recognition {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/// PCL's plane model draws its samples from a boost::mt19937 that it seeds with 12345 (or the
/// clock); this one seeds it with ours, so the seed picks the samples and nothing else does.
class SeededPlaneModel : public pcl::SampleConsensusModelPlane<pcl::PointXYZ> {
 public:
  SeededPlaneModel(const Cloud::ConstPtr& cloud, const pcl::Indices& indices, std::uint64_t seed)
      : pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud, indices, false) {
    // mt19937 takes 32 bits: fold the high half in so every bit of the seed counts.
    rng_alg_.seed(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
  }
};

/// SACSegmentation with the seeded plane model in place of its own; everything else (RANSAC,
/// the least-squares refinement of the best model, the final inlier selection) is PCL's.
class SeededPlaneSegmentation : public pcl::SACSegmentation<pcl::PointXYZ> {
 public:
  explicit SeededPlaneSegmentation(std::uint64_t seed) : seed_(seed) {}

 protected:
  bool initSACModel(const int model_type) override {
    if (model_type != pcl::SACMODEL_PLANE)
      return pcl::SACSegmentation<pcl::PointXYZ>::initSACModel(model_type);
    model_.reset(new SeededPlaneModel(input_, *indices_, seed_));
    return true;
  }

 private:
  std::uint64_t seed_;
};

void check(const SegmentationOptions& o) {
  if (!(o.plane_distance > 0)) throw std::invalid_argument("plane_distance must be > 0");
  if (o.plane_iterations < 1) throw std::invalid_argument("plane_iterations must be >= 1");
  if (o.plane_samples < 0) throw std::invalid_argument("plane_samples must be >= 0");
  if (!(o.cluster_tolerance > 0)) throw std::invalid_argument("cluster_tolerance must be > 0");
  if (o.min_cluster_size < 1) throw std::invalid_argument("min_cluster_size must be >= 1");
  if (o.max_cluster_size < o.min_cluster_size)
    throw std::invalid_argument("max_cluster_size must be >= min_cluster_size");
  if (o.objects_on_plane && !(o.max_object_height > 0))
    throw std::invalid_argument("max_object_height must be > 0");
}

Cloud::Ptr to_pcl(const core::OrganizedCloud& frame, const std::vector<std::uint32_t>& pixels) {
  Cloud::Ptr cloud(new Cloud);
  cloud->resize(pixels.size());
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const Eigen::Vector3f& p = frame.points[pixels[k]];
    (*cloud)[k] = pcl::PointXYZ(p.x(), p.y(), p.z());
  }
  return cloud;
}

/// RANSAC plane over `pixels` (on an even sample of them when there are more than
/// plane_samples); fills the plane and its inliers among all `pixels`, ascending.
void fit_plane(const core::OrganizedCloud& frame, const std::vector<std::uint32_t>& pixels,
               const SegmentationOptions& o, Segmentation& out) {
  if (pixels.size() < 3) return;
  std::vector<std::uint32_t> sample;
  const std::size_t limit = std::size_t(o.plane_samples);
  const std::size_t stride =
      limit > 0 && pixels.size() > limit ? (pixels.size() + limit - 1) / limit : 1;
  sample.reserve(pixels.size() / stride + 1);
  for (std::size_t k = 0; k < pixels.size(); k += stride) sample.push_back(pixels[k]);
  if (sample.size() < 3) return;
  SeededPlaneSegmentation sac(o.seed);
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(o.plane_distance);
  sac.setMaxIterations(o.plane_iterations);
  sac.setNumberOfThreads(-1);  // PCL's parallel RANSAC keeps whichever thread finishes first
  sac.setInputCloud(to_pcl(frame, sample));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (inliers.indices.size() < 3 || coefficients.values.size() != 4) return;
  Eigen::Vector4f plane(coefficients.values[0], coefficients.values[1], coefficients.values[2],
                        coefficients.values[3]);
  plane /= plane.head<3>().norm();
  if (plane.head<3>().dot(frame.viewpoint) + plane[3] < 0) plane = -plane;
  out.plane = plane;
  if (stride == 1) {
    out.plane_indices.reserve(inliers.indices.size());
    for (const int k : inliers.indices) out.plane_indices.push_back(pixels[std::size_t(k)]);
    std::sort(out.plane_indices.begin(), out.plane_indices.end());
    return;
  }
  // As PCL refines RANSAC's best plane on its inliers and selects them again, so here with all
  // points: the inliers of the sample's plane among all points, the least-squares plane of
  // those (centroid and smallest eigenvector of their scatter, summed in pixel order), and its
  // inliers, by the test PCL's selectWithinDistance makes.
  const auto select = [&](const Eigen::Vector4f& model) {
    const Eigen::Vector3f n = model.head<3>();
    std::vector<std::uint8_t> in(pixels.size(), 0);
    parallel_for(
        pixels.size(), o.threads,
        [&](std::size_t k) {
          in[k] = double(std::abs(n.dot(frame.points[pixels[k]]) + model[3])) < o.plane_distance;
        },
        4096);
    std::vector<std::uint32_t> chosen;
    for (std::size_t k = 0; k < pixels.size(); ++k)
      if (in[k]) chosen.push_back(pixels[k]);
    return chosen;
  };
  const std::vector<std::uint32_t> first = select(plane);
  if (first.size() >= 3) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::uint32_t i : first) mean += frame.points[i].cast<double>();
    mean /= double(first.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const std::uint32_t i : first) {
      const Eigen::Vector3d d = frame.points[i].cast<double>() - mean;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    Eigen::Vector3d n = eigen.eigenvectors().col(0).normalized();
    if (n.dot(plane.head<3>().cast<double>()) < 0) n = -n;
    plane << n.cast<float>(), float(-n.dot(mean));
    out.plane = plane;
  }
  out.plane_indices = select(plane);
}

/// The points left for clustering: not on the plane and, with objects_on_plane, in its prism.
std::vector<std::uint32_t> off_plane(const core::OrganizedCloud& frame,
                                     const std::vector<std::uint32_t>& pixels,
                                     const SegmentationOptions& o, const Segmentation& seg) {
  std::vector<std::uint8_t> keep(frame.size(), 0);
  for (const std::uint32_t i : pixels) keep[i] = 1;
  for (const std::uint32_t i : seg.plane_indices) keep[i] = 0;
  if (o.objects_on_plane && seg.plane) {
    // The hull is that of the largest 8-connected patch of inliers in the image: the table top
    // itself, not the strips of walls and objects that cross its height elsewhere in the view.
    std::vector<Eigen::Vector3f> on_plane;
    if (frame.organized()) {
      std::vector<std::uint8_t> mask(frame.size(), 0);
      for (const std::uint32_t i : seg.plane_indices) mask[i] = 1;
      std::vector<int> region_pixels;
      const std::vector<core::RegionSpan> regions =
          core::connected_regions(mask, frame.width, frame.height, 1, region_pixels);
      const auto largest = std::max_element(
          regions.begin(), regions.end(),
          [](const core::RegionSpan& a, const core::RegionSpan& b) { return a.size() < b.size(); });
      if (largest != regions.end())
        for (std::size_t q = largest->begin; q < largest->end; ++q)
          on_plane.push_back(frame.points[std::size_t(region_pixels[q])]);
    } else {
      for (const std::uint32_t i : seg.plane_indices) on_plane.push_back(frame.points[i]);
    }
    const PlanePrism prism(*seg.plane, on_plane, 0.0, o.max_object_height);
    parallel_for(
        pixels.size(), o.threads,
        [&](std::size_t k) {
          const std::uint32_t i = pixels[k];
          if (keep[i] && !prism.contains(frame.points[i])) keep[i] = 0;
        },
        4096);
  }
  std::vector<std::uint32_t> left;
  for (const std::uint32_t i : pixels)
    if (keep[i]) left.push_back(i);
  return left;
}

ObjectCluster make_cluster(const core::OrganizedCloud& frame, std::vector<std::uint32_t> indices) {
  std::sort(indices.begin(), indices.end());
  ObjectCluster c;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  c.bounds.setEmpty();
  for (const std::uint32_t i : indices) {
    sum += frame.points[i].cast<double>();
    c.bounds.extend(frame.points[i]);
  }
  c.centroid = (sum / double(indices.size())).cast<float>();
  c.indices = std::move(indices);
  return c;
}

/// PCL prints a warning per degenerate RANSAC attempt on stderr (thousands on an empty or
/// planeless frame); the result already says what was found, so its console is quiet meanwhile.
class QuietPcl {
 public:
  QuietPcl() : level_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(level_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL level_;
};

}  // namespace

Segmentation segment_objects(const core::OrganizedCloud& frame, const SegmentationOptions& o) {
  check(o);
  const QuietPcl quiet;
  std::vector<std::uint32_t> pixels;
  pixels.reserve(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (frame.valid(i)) pixels.push_back(std::uint32_t(i));

  Segmentation seg;
  if (o.remove_plane) fit_plane(frame, pixels, o, seg);
  const std::vector<std::uint32_t> left = off_plane(frame, pixels, o, seg);
  if (left.size() < std::size_t(o.min_cluster_size)) return seg;

  if (frame.organized() && !o.kd_tree_clusters) {
    for (std::vector<std::uint32_t>& c : organized_euclidean_clusters(
             frame, left, o.cluster_tolerance, o.min_cluster_size, o.max_cluster_size))
      seg.clusters.push_back(make_cluster(frame, std::move(c)));
  } else {
    // EuclideanClusterExtraction links points within the tolerance in space, not in the image,
    // so a cluster survives the holes that dropouts and shadows punch in an organized frame;
    // its clusters are the connected components of that graph, whatever order the tree
    // returns neighbours in.
    const Cloud::Ptr cloud = to_pcl(frame, left);
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(cloud);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    extraction.setClusterTolerance(o.cluster_tolerance);
    extraction.setMinClusterSize(o.min_cluster_size);
    extraction.setMaxClusterSize(o.max_cluster_size);
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(cloud);
    std::vector<pcl::PointIndices> found;
    extraction.extract(found);
    for (const pcl::PointIndices& f : found) {
      std::vector<std::uint32_t> indices;
      indices.reserve(f.indices.size());
      for (const int k : f.indices) indices.push_back(left[std::size_t(k)]);
      seg.clusters.push_back(make_cluster(frame, std::move(indices)));
    }
  }
  std::sort(seg.clusters.begin(), seg.clusters.end(),
            [](const ObjectCluster& a, const ObjectCluster& b) {
              if (a.indices.size() != b.indices.size()) return a.indices.size() > b.indices.size();
              return a.indices.front() < b.indices.front();
            });
  return seg;
}

}  // namespace kinsim::recognition
