/// The per-point ground truth of the shape classes (harness/experiments/shapes/shape_truth.cpp,
/// in kinsim::harness) on hand-placed points: the crease bands, and the floor band that the shapes
/// standing on the floor leave unscored.

#include <gtest/gtest.h>

#include "harness/experiments/shapes/shape_truth.hpp"

namespace {

using kinsim::Frame;
using kinsim::SensorModel;
using kinsim::harness::shape_truth;
using kinsim::procedural::ShapeClass;

constexpr std::uint16_t kObject = 1;
constexpr float kRadius = 0.04f;

/// A frame whose first pixels hold `points` with `normal` (world = model frame, camera pose
/// the identity), all on the object.
Frame frame_of(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& normal) {
  Frame f;
  f.reset(SensorModel::kinect_qvga());
  for (std::size_t i = 0; i < points.size(); ++i) {
    f.points[i] = points[i];
    f.normals[i] = normal;
    f.instance_id[i] = kObject;
  }
  return f;
}

std::vector<int> truth_of(const Frame& f, ShapeClass shape, const Eigen::AlignedBox3d& b,
                          std::size_t n) {
  const std::vector<int> t = shape_truth(f, shape, b, kRadius, kObject);
  return {t.begin(), t.begin() + std::ptrdiff_t(n)};
}

TEST(ShapeTruth, PlatePointsNearTheFloorAreNotScored) {
  // A 30 cm plate facing +x, standing on the floor (z = 0).
  const Eigen::AlignedBox3d plate(Eigen::Vector3d(-0.005, -0.15, 0),
                                  Eigen::Vector3d(0.005, 0.15, 0.3));
  const Frame f =
      frame_of({{0.005f, 0, 0.02f}, {0.005f, 0, 0.05f}, {0.005f, 0, 0.06f}, {0.005f, 0, 0.2f}},
               Eigen::Vector3f::UnitX());
  // 2 cm and 5 cm up: the 4 cm neighbourhood reaches the floor (or lies within 1.3 r of it).
  EXPECT_EQ(truth_of(f, ShapeClass::kPlane, plate, 4), (std::vector<int>{-1, -1, 0, 0}));
}

TEST(ShapeTruth, EdgeCreaseNearTheFloorIsNotScored) {
  // Two faces meeting at the vertical crease x = 0.2, y = 0, facing +x at 45 degrees.
  const Eigen::AlignedBox3d b(Eigen::Vector3d(-0.01, -0.2, 0), Eigen::Vector3d(0.2, 0.2, 0.4));
  const Eigen::Vector3f n = Eigen::Vector3f(1, 1, 0).normalized();
  const Frame f = frame_of({{0.2f, 0, 0.03f},
                            {0.2f, 0, 0.2f},
                            {0.19f, 0.01f, 0.2f},
                            {0.17f, 0.03f, 0.2f},
                            {0.1f, 0.1f, 0.2f}},
                           n);
  // On the crease at 3 cm: not scored; at 20 cm: edge; 1.4 cm off it: edge; 4.2 cm off it:
  // in the 0.7-1.3 r band; 14 cm off it: plane.
  EXPECT_EQ(truth_of(f, ShapeClass::kEdge, b, 5), (std::vector<int>{-1, 2, 2, -1, 0}));
}

TEST(ShapeTruth, CornerFloorPlateStaysScored) {
  // The corner's floor plate is one of its faces: its vertex (1 cm up, at the inner corner)
  // and the plate's middle are scored although they lie on the floor.
  const Eigen::AlignedBox3d b(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, 0.3, 0.3));
  const Frame f = frame_of({{0.02f, 0.02f, 0.01f}, {0.2f, 0.2f, 0.01f}}, Eigen::Vector3f::UnitZ());
  EXPECT_EQ(truth_of(f, ShapeClass::kCorner, b, 2), (std::vector<int>{1, 0}));
}

TEST(ShapeTruth, CylinderFootIsNotScored) {
  const Eigen::AlignedBox3d b(Eigen::Vector3d(-0.1, -0.1, 0), Eigen::Vector3d(0.1, 0.1, 0.4));
  const Frame f = frame_of({{0.1f, 0, 0.03f}, {0.1f, 0, 0.2f}}, Eigen::Vector3f::UnitX());
  EXPECT_EQ(truth_of(f, ShapeClass::kCylinder, b, 2), (std::vector<int>{-1, 3}));
}

}  // namespace
