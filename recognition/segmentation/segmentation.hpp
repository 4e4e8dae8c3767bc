#pragma once
/// Object segmentation of an organized frame (KTH §5.1.2, Caran §IV.C): the dominant plane
/// (a table top, a floor) found by RANSAC and removed, then what is left split into Euclidean
/// clusters, each one object. PCL's SACSegmentation and EuclideanClusterExtraction do the work
/// underneath (segmentation.cpp); nothing of PCL shows here.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/cloud/organized_cloud.hpp"
#include "recognition/segmentation/background_subtraction.hpp"

namespace kinsim::recognition {

struct SegmentationOptions {
  bool remove_plane = true;
  /// m: RANSAC inlier distance. 2 cm holds a table top's Kinect noise (axial sigma 6 mm at 2 m)
  /// and its disparity steps; objects are taller than that.
  double plane_distance = 0.02;
  int plane_iterations = 200;  ///< RANSAC's most iterations (it stops earlier when sure)
  /// RANSAC hypothesises and scores planes on at most this many points (every k-th valid
  /// pixel, evenly over the frame); the plane is then refitted by least squares to its inliers
  /// among all points, which are chosen again. A table top holds tens of thousands of points,
  /// so a sample finds it as well (within the centimetre RANSAC's seed moves it by on a noisy
  /// frame), and a VGA frame's RANSAC runs on a fifteenth of it. 0: all points, PCL alone.
  int plane_samples = 20000;
  /// m: points nearer than this to each other join one cluster. 2 cm bridges the Kinect's pixel
  /// spacing up to 3 m at QVGA (8 mm) and its dropouts, while objects stand apart by more.
  double cluster_tolerance = 0.02;
  int min_cluster_size = 50;  ///< points; smaller clusters are noise or slivers
  int max_cluster_size = 1 << 30;
  /// Organized frames find each point's neighbours in an image window that holds all points
  /// within the tolerance (organized_clusters.hpp), giving the kd-tree's clusters many times
  /// faster; on: PCL's kd-tree anyway (the reference the window search is tested against).
  /// Unorganized clouds always use the kd-tree.
  bool kd_tree_clusters = false;
  /// Keep only what stands on the plane: points on the sensor's side of it, at most
  /// max_object_height above it, whose foot falls inside the convex hull of the plane's inliers
  /// (the prism of PCL's tabletop pipeline; in an organized frame, of the largest 8-connected
  /// patch of them, the table top itself). It drops walls behind a table and the floor below
  /// it. Off: every point off the plane is clustered.
  bool objects_on_plane = false;
  double max_object_height = 0.5;  ///< m, with objects_on_plane
  /// Seeds RANSAC's sampling (PCL's model generator, a boost::mt19937): the same seed, the same
  /// plane, on every run and thread count.
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: all cores, for the per-point passes; results do not depend on it
};

struct ObjectCluster {
  std::vector<std::uint32_t> indices;  ///< pixel indices into the frame, ascending
  Eigen::Vector3f centroid;            ///< mean of the cluster's points
  Eigen::AlignedBox3f bounds;          ///< their axis-aligned box, in the frame's coordinates
};

struct Segmentation {
  std::vector<ObjectCluster> clusters;  ///< largest first; equal sizes by their first pixel
  /// The dominant plane a x + b y + c z + d = 0 with (a, b, c) a unit normal facing the sensor
  /// (the frame's viewpoint); none when remove_plane is off or no plane was found.
  std::optional<Eigen::Vector4f> plane;
  std::vector<std::uint32_t> plane_indices;  ///< its inliers' pixel indices, ascending
};

/// Segments `frame` (organized or not; invalid points are skipped). Throws
/// std::invalid_argument for options out of range (tolerances <= 0, sizes < 1).
Segmentation segment_objects(const core::OrganizedCloud& frame,
                             const SegmentationOptions& options = {});

}  // namespace kinsim::recognition
