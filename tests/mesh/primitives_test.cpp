#include "render/mesh/primitives.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace kinsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d vertex(const TriangleMesh& m, std::uint32_t i) {
  return m.vertices[i].cast<double>();
}

/// Divergence theorem: sum of a . (b x c) / 6 is the enclosed volume when every triangle
/// winds counter-clockwise seen from outside, and negative when they wind inward.
double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles) {
    v += vertex(m, t[0]).dot(vertex(m, t[1]).cross(vertex(m, t[2]))) / 6.0;
  }
  return v;
}

double area(const TriangleMesh& m) {
  double a = 0.0;
  for (const auto& t : m.triangles) {
    a += 0.5 * (vertex(m, t[1]) - vertex(m, t[0])).cross(vertex(m, t[2]) - vertex(m, t[0])).norm();
  }
  return a;
}

Eigen::Vector3d face_normal(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  return (vertex(m, t[1]) - vertex(m, t[0])).cross(vertex(m, t[2]) - vertex(m, t[0]));
}

Eigen::Vector3d centroid(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  return (vertex(m, t[0]) + vertex(m, t[1]) + vertex(m, t[2])) / 3.0;
}

/// For a convex solid around the origin every outward normal points away from the origin.
void expect_outward_convex(const TriangleMesh& m) {
  for (const auto& t : m.triangles) {
    ASSERT_GT(face_normal(m, t).dot(centroid(m, t)), 0.0);
  }
}

void expect_well_formed(const TriangleMesh& m) {
  ASSERT_FALSE(m.triangles.empty());
  EXPECT_EQ(m.uvs.size(), m.vertices.size());
  for (const auto& t : m.triangles) {
    for (std::uint32_t i : t) ASSERT_LT(i, m.vertices.size());
  }
  TriangleMesh copy = m;
  EXPECT_EQ(copy.drop_degenerate(), 0u);
}

double sagitta(double r, int n) {
  return r * (1.0 - std::cos(kPi / n));
}

TEST(Primitives, SegmentsForRadiusMeetTheChordTolerance) {
  // pi / acos(1 - 2e-4 / 1) = 157.08, so a 1 m circle needs 158 segments.
  EXPECT_EQ(primitives::segments_for_radius(1.0), 158);
  for (double r : {0.05, 0.1, 0.3, 1.0, 2.5}) {
    const int n = primitives::segments_for_radius(r);
    EXPECT_LE(sagitta(r, n), primitives::kChordTolerance) << r;
    if (n > 12) {
      EXPECT_GT(sagitta(r, n - 1), primitives::kChordTolerance) << r;  // minimal
    }
  }
  EXPECT_EQ(primitives::segments_for_radius(1e-4), 12);
  EXPECT_EQ(primitives::segments_for_radius(0.0), 12);
  EXPECT_EQ(primitives::segments_for_radius(100.0), 512);
}

TEST(Primitives, PlaneIsARectangleFacingUp) {
  const TriangleMesh m = primitives::plane(2.0, 0.5);
  expect_well_formed(m);
  EXPECT_EQ(m.triangles.size(), 2u);
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n = face_normal(m, t).normalized();
    EXPECT_NEAR(n.z(), 1.0, 1e-12);
  }
  for (const auto& v : m.vertices) {
    EXPECT_FLOAT_EQ(std::abs(v.x()), 1.0f);
    EXPECT_FLOAT_EQ(std::abs(v.y()), 0.25f);
    EXPECT_EQ(v.z(), 0.0f);
  }
  EXPECT_NEAR(area(m), 1.0, 1e-9);
}

TEST(Primitives, BoxExtentsAndVolume) {
  const TriangleMesh m = primitives::box(Eigen::Vector3d(1.0, 2.0, 3.0));
  expect_well_formed(m);
  EXPECT_EQ(m.triangles.size(), 12u);
  Eigen::Vector3f lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3f(-0.5f, -1.0f, -1.5f)));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(0.5f, 1.0f, 1.5f)));
  EXPECT_NEAR(signed_volume(m), 6.0, 1e-6);
  EXPECT_NEAR(area(m), 2.0 * (2.0 + 3.0 + 6.0), 1e-6);
  expect_outward_convex(m);
}

TEST(Primitives, SphereVerticesOnTheSurfaceAndVolume) {
  const double r = 0.5;
  const TriangleMesh m = primitives::sphere(r);
  expect_well_formed(m);
  for (const auto& v : m.vertices) ASSERT_NEAR(v.cast<double>().norm(), r, 1e-6);
  const double analytic = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_GT(signed_volume(m), 0.0);
  EXPECT_NEAR(signed_volume(m), analytic, 0.01 * analytic);
  EXPECT_NEAR(area(m), 4.0 * kPi * r * r, 0.01 * 4.0 * kPi * r * r);
  expect_outward_convex(m);
}

TEST(Primitives, SphereRingAndMeridianEdgesStayWithinTheChordTolerance) {
  const double r = 0.3;
  const TriangleMesh m = primitives::sphere(r);
  int checked = 0;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = vertex(m, t[k]);
      const Eigen::Vector3d b = vertex(m, t[(k + 1) % 3]);
      // Edges along a circle of latitude (same z) or a meridian (same azimuth); quad
      // diagonals cross both and are not what the tolerance bounds.
      const bool ring = std::abs(a.z() - b.z()) < 1e-7;
      const bool meridian =
          std::abs(a.x() * b.y() - a.y() * b.x()) < 1e-7 && a.head<2>().dot(b.head<2>()) >= 0;
      if (!ring && !meridian) continue;
      ++checked;
      ASSERT_LE(r - (0.5 * (a + b)).norm(), primitives::kChordTolerance * 1.001);
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Primitives, CylinderShapeAndVolume) {
  const double r = 0.2, h = 0.6;
  const TriangleMesh m = primitives::cylinder(r, h);
  expect_well_formed(m);
  for (const auto& v : m.vertices) {
    ASSERT_LE(v.head<2>().cast<double>().norm(), r + 1e-6);
    ASSERT_NEAR(std::abs(v.z()), h / 2, 1e-6);
  }
  const double analytic = kPi * r * r * h;
  EXPECT_NEAR(signed_volume(m), analytic, 0.01 * analytic);
  EXPECT_NEAR(area(m), 2 * kPi * r * h + 2 * kPi * r * r, 0.01 * (2 * kPi * r * (h + r)));
  expect_outward_convex(m);
}

TEST(Primitives, ConeShapeAndVolume) {
  const double r = 0.25, h = 0.5;
  const TriangleMesh m = primitives::cone(r, h);
  expect_well_formed(m);
  float zmax = -1.0f;
  for (const auto& v : m.vertices) {
    zmax = std::max(zmax, v.z());
    ASSERT_GE(v.z(), -h / 2 - 1e-6);
    // Inside the analytic cone: radius shrinks linearly from r at the base to 0 at the apex.
    ASSERT_LE(v.head<2>().cast<double>().norm(), r * (h / 2 - v.z()) / h + 1e-6);
  }
  EXPECT_NEAR(zmax, h / 2, 1e-6);
  const double analytic = kPi * r * r * h / 3.0;
  EXPECT_NEAR(signed_volume(m), analytic, 0.01 * analytic);
  expect_outward_convex(m);
}

TEST(Primitives, TorusVolumeAreaAndWinding) {
  const double big = 0.4, small = 0.1;
  const TriangleMesh m = primitives::torus(big, small);
  expect_well_formed(m);
  for (const auto& v : m.vertices) {
    const double ring = v.head<2>().cast<double>().norm() - big;
    ASSERT_NEAR(std::hypot(ring, v.z()), small, 1e-6);
  }
  const double volume = 2.0 * kPi * kPi * big * small * small;
  const double surface = 4.0 * kPi * kPi * big * small;
  EXPECT_NEAR(signed_volume(m), volume, 0.01 * volume);
  EXPECT_NEAR(area(m), surface, 0.01 * surface);
  // Not convex: outward means away from the tube's centre circle.
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d c = centroid(m, t);
    const Eigen::Vector3d axis_point = big * Eigen::Vector3d(c.x(), c.y(), 0.0).normalized();
    ASSERT_GT(face_normal(m, t).dot(c - axis_point), 0.0);
  }
}

TEST(Primitives, UvsStayInTheUnitSquare) {
  for (const TriangleMesh& m :
       {primitives::plane(1, 1), primitives::box(Eigen::Vector3d::Ones()), primitives::sphere(0.2),
        primitives::cylinder(0.1, 0.3), primitives::cone(0.1, 0.3), primitives::torus(0.3, 0.1)}) {
    for (const auto& uv : m.uvs) {
      ASSERT_GE(uv.minCoeff(), 0.0f);
      ASSERT_LE(uv.maxCoeff(), 1.0f);
    }
  }
}

}  // namespace
}  // namespace kinsim
