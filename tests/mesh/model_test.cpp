#include "render/mesh/model.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace kinsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond about_z(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kPi / 180.0, Eigen::Vector3d::UnitZ()));
}

TriangleMesh tiny_mesh() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  return m;
}

/// Node 0 (root): translation keys (0,0,0) at t=0 -> (2,0,0) at t=2, linear; rotation keys
/// identity at t=0 -> 90 deg about z at t=1, linear (slerp). Node 1 (child): rest
/// translation (0,1,0), scale keys 1 at t=0 and 2 at t=1, step.
/// Part 0 sits at node 1, part 1 at node 0, part 2 in the model frame.
Model two_node_model() {
  Model m;
  ModelNode root;
  root.translation = {5, 5, 5};  // overridden by the channel
  root.animation.translation_times = {0.0, 2.0};
  root.animation.translations = {{0, 0, 0}, {2, 0, 0}};
  root.animation.rotation_times = {0.0, 1.0};
  root.animation.rotations = {Eigen::Quaterniond::Identity(), about_z(90)};
  ModelNode child;
  child.parent = 0;
  child.translation = {0, 1, 0};
  child.animation.scale_times = {0.0, 1.0};
  child.animation.scales = {{1, 1, 1}, {2, 2, 2}};
  child.animation.scale_interp = NodeAnimation::Interpolation::kStep;
  m.nodes = {root, child};
  for (int node : {1, 0, -1}) {
    ModelPart p;
    p.mesh = tiny_mesh();
    p.node = node;
    m.parts.push_back(p);
  }
  return m;
}

void expect_point(const Eigen::Affine3d& t, const Eigen::Vector3d& in,
                  const Eigen::Vector3d& expected) {
  const Eigen::Vector3d got = t * in;
  EXPECT_NEAR((got - expected).norm(), 0.0, 1e-9)
      << "got " << got.transpose() << " expected " << expected.transpose();
}

TEST(Model, PartTransformsHalfWay) {
  const Model m = two_node_model();
  const auto t = m.part_transforms(0.5);
  ASSERT_EQ(t.size(), 3u);
  // t = 0.5: root at (0.5, 0, 0) turned 45 deg; child scale still 1 (step).
  const double c = std::sqrt(0.5);
  expect_point(t[0], {0, 0, 0}, {0.5 - c, c, 0});
  expect_point(t[0], {1, 0, 0}, {0.5 - c + c, c + c, 0});
  expect_point(t[1], {1, 0, 0}, {0.5 + c, c, 0});
  expect_point(t[2], {1, 2, 3}, {1, 2, 3});
}

TEST(Model, SlerpAtAQuarter) {
  const auto t = two_node_model().part_transforms(0.25);
  // 22.5 deg about z; root translation 0.25 along x.
  const double a = 22.5 * kPi / 180.0;
  expect_point(t[1], {1, 0, 0}, {0.25 + std::cos(a), std::sin(a), 0});
}

TEST(Model, StepHoldsAndKeysClampOutsideTheirRange) {
  const Model m = two_node_model();
  // t = 1.5: translation (1.5,0,0); rotation clamped at 90 deg; scale stepped to 2.
  // (1,0,0) -> scale (2,0,0) -> child (2,1,0) -> rotate (-1,2,0) -> translate (0.5,2,0).
  expect_point(m.part_transforms(1.5)[0], {1, 0, 0}, {0.5, 2, 0});
  // Exactly at the second scale key the step takes the new value.
  expect_point(m.part_transforms(1.0)[0], {1, 0, 0}, {1 - 1, 2, 0});
  // Before the first key: first values everywhere.
  expect_point(m.part_transforms(-1.0)[0], {1, 0, 0}, {1, 1, 0});
  // After the last key: last values.
  expect_point(m.part_transforms(5.0)[0], {1, 0, 0}, {1, 2, 0});
}

TEST(Model, RestTransformIsTranslateRotateScale) {
  Model m;
  ModelNode n;
  n.translation = {1, 2, 3};
  n.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
  n.scale = {2, 3, 4};
  m.nodes = {n};
  ModelPart p;
  p.node = 0;
  m.parts = {p};
  // (1,1,1) -> scale (2,3,4) -> +90 deg about x (x,-z,y) = (2,-4,3) -> + (1,2,3).
  expect_point(m.part_transforms(0.0)[0], {1, 1, 1}, {3, -2, 6});
  EXPECT_FALSE(m.animated());
}

TEST(Model, RootIsAppliedLast) {
  Model m = two_node_model();
  m.root = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX());  // y up -> z up
  const auto t = m.part_transforms(1.5);
  expect_point(t[2], {0, 1, 0}, {0, 0, 1});
  // Node result (0.5, 2, 0) from above, then (x, y, z) -> (x, -z, y).
  expect_point(t[0], {1, 0, 0}, {0.5, 0, 2});
}

TEST(Model, AnimatedAndTriangleCount) {
  Model m = two_node_model();
  EXPECT_TRUE(m.animated());
  EXPECT_EQ(m.triangle_count(), 3u);
  for (ModelNode& n : m.nodes) n.animation = NodeAnimation{};
  EXPECT_FALSE(m.animated());
  EXPECT_EQ(Model{}.triangle_count(), 0u);
}

}  // namespace
}  // namespace kinsim
