/// The one translation unit that sees Open3D's headers: the Open3D baseline module of `kinsim
/// bench core` (kinsim_open3d_baseline.so), loaded by baseline_module.cpp.

#include "harness/bench/open3d_baseline.hpp"

#include <omp.h>

#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/utility/Logging.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "common/stopwatch.hpp"

namespace kinsim::harness {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

class Open3d final : public Open3dBaseline {
 public:
  Open3d(const core::OrganizedCloud& cloud, int threads) : size_(cloud.size()) {
    // Open3D sizes its parallel loops from OMP_NUM_THREADS when it is set (otherwise from the
    // physical cores); the runtime's own default follows omp_set_num_threads.
    ::setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    omp_set_num_threads(threads);
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
    viewpoint_ = cloud.viewpoint.cast<double>();
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.valid(i)) {
        index_.push_back(i);
        points_.points_.push_back(cloud.points[i].cast<double>());
      }
  }

  double normals(float radius, int max_nn, core::NormalCloud& out) override {
    open3d::geometry::PointCloud pc;
    pc.points_ = points_.points_;
    Stopwatch clock;
    if (max_nn > 0)
      pc.EstimateNormals(open3d::geometry::KDTreeSearchParamHybrid(double(radius), max_nn));
    else
      pc.EstimateNormals(open3d::geometry::KDTreeSearchParamRadius(double(radius)));
    const double ms = clock.millis();
    out.normals.assign(size_, Eigen::Vector3f::Constant(kNaN));
    out.curvature.assign(size_, kNaN);
    for (std::size_t k = 0; k < index_.size(); ++k) {
      Eigen::Vector3d n = pc.normals_[k];
      if (n.dot(viewpoint_ - pc.points_[k]) < 0.0) n = -n;
      out.normals[index_[k]] = n.cast<float>();
    }
    return ms;
  }

  void set_normals(const core::NormalCloud& normals) override {
    points_.normals_.resize(index_.size());
    for (std::size_t k = 0; k < index_.size(); ++k)
      points_.normals_[k] = normals.normals[index_[k]].cast<double>();
  }

  double fpfh(float radius, std::vector<core::FpfhSignature>& out) override {
    Stopwatch clock;
    const auto feature = open3d::pipelines::registration::ComputeFPFHFeature(
        points_, open3d::geometry::KDTreeSearchParamRadius(double(radius)));
    const double ms = clock.millis();
    core::FpfhSignature nan;
    nan.fill(kNaN);
    out.assign(size_, nan);
    for (std::size_t k = 0; k < index_.size(); ++k)
      for (int b = 0; b < 33; ++b) out[index_[k]][b] = float(feature->data_(b, long(k)));
    return ms;
  }

 private:
  std::size_t size_;
  std::vector<std::size_t> index_;       ///< grid index of each Open3D point
  open3d::geometry::PointCloud points_;  ///< the valid points, with set_normals()'s normals
  Eigen::Vector3d viewpoint_;
};

}  // namespace

}  // namespace kinsim::harness

/// The module's one entry point, looked up by name (baseline_module.cpp).
extern "C" kinsim::harness::Open3dBaseline* kinsim_open3d_baseline_create(
    const kinsim::core::OrganizedCloud& cloud, int threads) {
  return new kinsim::harness::Open3d(cloud, threads);
}
