#pragma once
/// A synthetic organized frame from analytic geometry: a floor plane, a tilted back wall and a
/// sphere seen by a 640x480 pinhole camera (f = 525), depth quantized to 1 mm so neighbourhoods
/// are not exactly planar, and a few invalid pixels. Shared by the core and PCL reference tests.

#include <cmath>
#include <limits>

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::testing {

inline core::OrganizedCloud synthetic_frame(int width = 640, int height = 480,
                                            double quantum = 0.001) {
  core::OrganizedCloud cloud;
  cloud.width = width;
  cloud.height = height;
  cloud.intrinsics = {525.0, 525.0, (width - 1) / 2.0, (height - 1) / 2.0};
  cloud.points.resize(std::size_t(width) * height);
  const Eigen::Vector3d centre(0.15, 0.05, 1.2);
  const double radius = 0.25;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d ray((u - cloud.intrinsics.cx) / cloud.intrinsics.fx,
                                (v - cloud.intrinsics.cy) / cloud.intrinsics.fy, 1.0);
      double t = std::numeric_limits<double>::infinity();
      /// Back wall n·p = d, tilted about the vertical axis.
      const Eigen::Vector3d wall_n = Eigen::Vector3d(0.3, 0.0, 1.0).normalized();
      const double tw = 2.0 * wall_n.z() / wall_n.dot(ray);
      if (tw > 0) t = std::min(t, tw);
      /// Floor y = 0.45 (the optical y axis points down).
      if (ray.y() > 1e-6) t = std::min(t, 0.45 / ray.y());
      /// Sphere.
      const double b = ray.dot(centre), c = centre.squaredNorm() - radius * radius,
                   a = ray.squaredNorm();
      const double disc = b * b - a * c;
      if (disc >= 0) {
        const double ts = (b - std::sqrt(disc)) / a;
        if (ts > 0) t = std::min(t, ts);
      }
      Eigen::Vector3f p = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
      if (std::isfinite(t) && (u * 7 + v * 13) % 97 != 0) {
        const double z = std::round(t / quantum) * quantum;
        p = (ray * z).cast<float>();
      }
      cloud.points[std::size_t(v) * width + u] = p;
    }
  return cloud;
}

}  // namespace kinsim::testing
