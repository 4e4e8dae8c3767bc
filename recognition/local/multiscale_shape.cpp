#include "recognition/local/multiscale_shape.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/search/organized_search.hpp"

namespace kinsim::recognition {

namespace {

/// Samples per window side on an organized cloud (see the header).
constexpr int kSamplesPerSide = 17;

/// Running sums of one scale's neighbourhood.
struct ScaleSums {
  std::size_t points = 0, normals = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  Eigen::Matrix3d pp = Eigen::Matrix3d::Zero(), nn = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 6, 6> qa = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> qb = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The point's tangent frame: u, v across, n the normal.
struct TangentFrame {
  Eigen::Vector3d origin, u, v, n;
};

void add_neighbour(const core::DescriptorInput& in, std::size_t j, const TangentFrame& f,
                   ScaleSums& s) {
  const Eigen::Vector3d p = in.points[j].cast<double>() - f.origin;
  s.p += p, s.pp += p * p.transpose(), ++s.points;
  const double x = p.dot(f.u), y = p.dot(f.v), z = p.dot(f.n);
  Eigen::Matrix<double, 6, 1> phi;
  phi << x * x, x * y, y * y, x, y, 1.0;
  s.qa += phi * phi.transpose();
  s.qb += phi * z;
  const Eigen::Vector3f& n = in.normals[j];
  if (!n.allFinite()) return;
  const Eigen::Vector3d nd = n.cast<double>();
  s.n += nd, s.nn += nd * nd.transpose(), ++s.normals;
}

void scale_values(const ScaleSums& s, double radius, float* out) {
  std::fill(out, out + kShapeValuesPerScale, 0.0f);
  if (s.points < 6 || s.normals < 6) return;
  const Eigen::Vector3d pm = s.p / double(s.points), nm = s.n / double(s.normals);
  const Eigen::Matrix3d pc = s.pp / double(s.points) - pm * pm.transpose();
  const Eigen::Matrix3d nc = s.nn / double(s.normals) - nm * nm.transpose();
  const Eigen::Vector3d pe =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(pc, Eigen::EigenvaluesOnly).eigenvalues();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> normal_scatter(nc);
  const Eigen::Vector3d ne = normal_scatter.eigenvalues();
  const double sum = pe.sum();
  if (sum > 0) out[0] = float(pe[0] / sum), out[1] = float(pe[1] / sum);
  for (int k = 0; k < 3; ++k) out[2 + k] = float(std::max(0.0, ne[k]));
  // The plane through the normal tips has the scatter's least direction as its normal.
  out[5] = float(std::abs(normal_scatter.eigenvectors().col(0).dot(nm)));
  // Quadric z = a x² + b xy + c y² + d x + e y + f: curvatures from its second derivatives.
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(s.qa);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::Matrix<double, 6, 1> q = ldlt.solve(s.qb);
  if (!q.allFinite()) return;
  Eigen::Matrix2d hessian;
  hessian << 2 * q[0], q[1], q[1], 2 * q[2];
  const Eigen::Vector2d k =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(hessian, Eigen::EigenvaluesOnly).eigenvalues();
  const double k1 = std::abs(k[0]) >= std::abs(k[1]) ? k[0] : k[1];
  const double k2 = std::abs(k[0]) >= std::abs(k[1]) ? k[1] : k[0];
  out[6] = float(std::clamp(k1 * radius, -4.0, 4.0));
  out[7] = k1 != 0 ? float(std::clamp(k2 / k1, -1.0, 1.0)) : 0.0f;
}

}  // namespace

MultiScaleShape multiscale_shape(const core::DescriptorInput& in, int index, float radius) {
  MultiScaleShape out{};
  const std::size_t i = std::size_t(index);
  TangentFrame f;
  f.origin = in.points[i].cast<double>();
  f.n = in.normals[i].cast<double>().normalized();
  f.u = f.n.unitOrthogonal();
  f.v = f.n.cross(f.u);
  const auto* organized = dynamic_cast<const core::OrganizedWindowSearch*>(&in.search);
  std::vector<int> nb;
  std::vector<float> d2;
  for (std::size_t scale = 0; scale < kShapeScales; ++scale) {
    const float r = radius * float(1 << scale);
    const float r2 = r * r;
    ScaleSums sums;
    if (organized) {
      const core::PixelWindow w = organized->window(i, r);
      const int width = int(organized->cloud().width);
      const int stride =
          std::max(1, (std::max(w.u1 - w.u0, w.v1 - w.v0) + kSamplesPerSide) / kSamplesPerSide);
      // Centred on the point's own pixel so it is always a sample.
      const int pu = index % width, pv = index / width;
      const int u0 = pu - (pu - w.u0) / stride * stride, v0 = pv - (pv - w.v0) / stride * stride;
      for (int v = v0; v <= w.v1; v += stride)
        for (int u = u0; u <= w.u1; u += stride) {
          const std::size_t j = std::size_t(v) * std::size_t(width) + std::size_t(u);
          const Eigen::Vector3f& p = in.points[j];
          if (!p.allFinite() || (p - in.points[i]).squaredNorm() > r2) continue;
          add_neighbour(in, j, f, sums);
        }
    } else {
      in.search.radius_search(i, r, nb, d2);
      for (int j : nb) add_neighbour(in, std::size_t(j), f, sums);
    }
    scale_values(sums, double(r), out.data() + scale * kShapeValuesPerScale);
  }
  return out;
}

}  // namespace kinsim::recognition
