#include "harness/experiments/shapes/shape_samples.hpp"

#include "common/parallel.hpp"
#include "core/motion/motion_normals.hpp"
#include "core/search/organized_search.hpp"
#include "dataset/model_stage.hpp"
#include "harness/experiments/shapes/shape_truth.hpp"
#include "harness/frame_cloud.hpp"
#include "harness/motion_run_options.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/noise/noise_model.hpp"

namespace kinsim::harness {

namespace {

using recognition::FeatureRows;

/// Angle that turns the view so the shape shows its open or front side to azimuth 0: the
/// corner opens towards +x and +y.
double facing_deg(procedural::ShapeClass shape) {
  return shape == procedural::ShapeClass::kCorner ? 45.0 : 0.0;
}

ShapeSamples render_instance(const ShapeInstanceViews& views, int instance_index,
                             const ShapeSampleOptions& options) {
  DatasetInstance instance;
  instance.generator = procedural::shape_class_name(views.shape);
  instance.class_name = instance.generator;
  instance.key = instance.generator + "-" + std::to_string(views.seed);
  instance.seed = views.seed;
  instance.instance_id = 1;
  instance.class_id = 1;
  const ModelStage stage(instance, options.floor);
  const NoiseModel noise(*NoiseConfig::preset("kinect"));
  recognition::PointFeatureOptions features = options.perception.features;
  features.threads = 1;
  core::NormalOptions normal_options = options.perception.normals;
  normal_options.threads = 1;
  const int classes = int(shape_class_names().size());
  ShapeSamples out;
  out.features = FeatureRows(recognition::point_feature_dims(features.kind));
  Frame clean, noisy;
  core::OrganizedCloud cloud;
  std::uint64_t view = 0;
  for (double distance : views.distances)
    for (double azimuth : views.azimuths_deg) {
      const Eigen::Isometry3d camera =
          stage.camera(azimuth + facing_deg(views.shape), distance, views.sensor_height);
      stage.render(options.sensor, camera, nullptr, 0, clean);
      stage.render(options.sensor, camera, &noise, splitmix64(views.noise_seed + view++), noisy);
      const std::vector<int> truth = shape_truth(clean, views.shape, stage.bounds(),
                                                 features.radius, ModelStage::kObjectLabel);
      to_organized_cloud(noisy, cloud);
      const core::NormalCloud normals = core::estimate_motion_normals(cloud, normal_options);
      // Each class's scored points that survived the noise, evenly spread over the view.
      std::vector<std::vector<int>> per_class(static_cast<std::size_t>(classes));
      for (std::size_t i = 0; i < truth.size(); ++i)
        if (truth[i] >= 0 && cloud.points[i].allFinite() && normals.normals[i].allFinite())
          per_class[std::size_t(truth[i])].push_back(int(i));
      std::vector<int> picked, labels;
      for (int c = 0; c < classes; ++c)
        for (int i :
             recognition::spread_sample(per_class[std::size_t(c)], options.points_per_class)) {
          picked.push_back(i);
          labels.push_back(c);
        }
      ++out.views;
      if (picked.empty()) continue;
      const core::OrganizedWindowSearch search(cloud);
      const core::DescriptorInput in{cloud.points, normals.normals, search};
      const FeatureRows rows = recognition::point_features(in, normals.curvature, picked, features);
      out.features.values.insert(out.features.values.end(), rows.values.begin(), rows.values.end());
      out.labels.insert(out.labels.end(), labels.begin(), labels.end());
      out.instance.insert(out.instance.end(), labels.size(), instance_index);
    }
  return out;
}

}  // namespace

ShapeSamples render_shape_samples(const std::vector<ShapeInstanceViews>& instances,
                                  const ShapeSampleOptions& options) {
  std::vector<ShapeSamples> parts(instances.size());
  parallel_for(instances.size(), options.threads,
               [&](std::size_t i) { parts[i] = render_instance(instances[i], int(i), options); });
  ShapeSamples all;
  all.features = FeatureRows(recognition::point_feature_dims(options.perception.features.kind));
  for (const ShapeSamples& p : parts) {
    all.features.values.insert(all.features.values.end(), p.features.values.begin(),
                               p.features.values.end());
    all.labels.insert(all.labels.end(), p.labels.begin(), p.labels.end());
    all.instance.insert(all.instance.end(), p.instance.begin(), p.instance.end());
    all.views += p.views;
  }
  return all;
}

FeatureRows feature_columns(const FeatureRows& rows, std::size_t first, std::size_t count) {
  FeatureRows out(count);
  out.values.reserve(rows.rows() * count);
  for (std::size_t r = 0; r < rows.rows(); ++r)
    out.push_back(rows.row(r) + first, rows.row(r) + first + count);
  return out;
}

recognition::OnlinePipelineOptions default_online_options(int threads) {
  const MotionRunOptions motion;
  recognition::OnlinePipelineOptions o;
  o.motion = motion.motion;
  o.normals = motion.normal_options(threads);
  o.threads = threads;
  return o;
}

}  // namespace kinsim::harness
