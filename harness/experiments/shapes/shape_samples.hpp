#pragma once
/// Labeled per-point descriptors of the primitive shape classes, read from noisy rendered
/// views: the training and test data of `kinsim experiment shapes` and the online system's
/// classifier. Each view renders one instance (standing on the floor, as the online system's
/// shapes do, so the wider neighbourhoods of points near the bottom hold floor) twice, noise-free
/// for the ground truth (shape_truth.hpp) and with the Kinect noise for the descriptors, whose
/// normals are computed from the noisy points as the online system computes them.

#include <cstdint>
#include <vector>

#include "procedural/shape_classes.hpp"
#include "recognition/online/online_pipeline.hpp"
#include "recognition/svm/feature_rows.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim::harness {

/// One instance and the views of it.
struct ShapeInstanceViews {
  procedural::ShapeClass shape = procedural::ShapeClass::kPlane;
  std::uint64_t seed = 0;            ///< instance (size and proportions)
  std::vector<double> azimuths_deg;  ///< relative to the side the shape shows (+x)
  std::vector<double> distances;     ///< m
  double sensor_height = 1.0;
  std::uint64_t noise_seed = 0;  ///< mixed with the view's position in the list
};

struct ShapeSampleOptions {
  SensorModel sensor = SensorModel::kinect_qvga();
  /// Normals and descriptors exactly as the online pipeline computes them.
  recognition::OnlinePipelineOptions perception;
  int points_per_class = 40;  ///< per view: scored points of each class, evenly spread
  bool floor = true;          ///< the instance stands on a floor (its points are not scored)
  int threads = 0;            ///< instances in parallel; 0: all cores
};

struct ShapeSamples {
  recognition::FeatureRows features;  ///< perception.features' kind, one row per point
  std::vector<int> labels;            ///< ShapeClass index per row
  std::vector<int> instance;          ///< index into the instance list per row
  int views = 0;
};

/// Renders every view of every instance; the rows come in instance, view, pixel order, the
/// same for any thread count.
ShapeSamples render_shape_samples(const std::vector<ShapeInstanceViews>& instances,
                                  const ShapeSampleOptions& options);

/// The columns [first, first + count) of `rows` (the PFH part of the combined features).
recognition::FeatureRows feature_columns(const recognition::FeatureRows& rows, std::size_t first,
                                         std::size_t count);

/// The online system's perception settings: the motion detector's and its normals' defaults
/// (as `kinsim validate-motion` runs), PFH+FPFH+curvature at 4 cm, 64 signatures.
recognition::OnlinePipelineOptions default_online_options(int threads);

}  // namespace kinsim::harness
