/// PCL's computePairFeatures (features/src/pfh.cpp) on 4-vectors with a zero w, as PCL runs it:
/// Eigen evaluates a Vector4f dot product and norm as one SIMD packet reduced (x + z) + (y + w),
/// not x + y + z, so the same expressions on the same types give PCL's rounding bit for bit.

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "core/features/descriptors.hpp"

namespace kinsim::core {

namespace {

Eigen::Vector4f extend(const Eigen::Vector3f& v) {
  return Eigen::Vector4f(v.x(), v.y(), v.z(), 0.0f);
}

}  // namespace

bool pair_features(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                   const Eigen::Vector3f& n2, float& f1, float& f2, float& f3, float& f4) {
  Eigen::Vector4f dp2p1 = extend(p2) - extend(p1);
  f4 = dp2p1.norm();
  if (f4 == 0.0f) {
    f1 = f2 = f3 = f4 = 0.0f;
    return false;
  }
  Eigen::Vector4f n1_copy = extend(n1), n2_copy = extend(n2);
  const float angle1 = n1_copy.dot(dp2p1) / f4;
  const float angle2 = n2_copy.dot(dp2p1) / f4;
  /// The source is the point whose normal is closer to the line, so (p, q) and (q, p) give the
  /// same features.
  if (std::acos(std::fabs(angle1)) > std::acos(std::fabs(angle2))) {
    std::swap(n1_copy, n2_copy);
    dp2p1 *= -1.0f;
    f3 = -angle2;
  } else {
    f3 = angle1;
  }
  Eigen::Vector4f v = dp2p1.cross3(n1_copy);
  v[3] = 0.0f;
  const float v_norm = v.norm();
  if (v_norm == 0.0f) {
    f1 = f2 = f3 = f4 = 0.0f;
    return false;
  }
  v /= v_norm;
  Eigen::Vector4f w = n1_copy.cross3(v);
  w[3] = 0.0f;
  f2 = v.dot(n2_copy);
  f1 = std::atan2(w.dot(n2_copy), n1_copy.dot(n2_copy));
  return true;
}

}  // namespace kinsim::core
