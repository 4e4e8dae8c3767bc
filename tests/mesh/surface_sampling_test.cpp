#include "render/mesh/surface_sampling.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "render/mesh/primitives.hpp"

namespace kinsim {
namespace {

Model single_part(TriangleMesh mesh) {
  Model m;
  ModelPart p;
  p.mesh = std::move(mesh);
  m.parts.push_back(std::move(p));
  return m;
}

TEST(ModelVertices, BoxVerticesCarryFaceNormalsAndBaseColour) {
  TriangleMesh box = primitives::box(Eigen::Vector3d(1, 2, 3));
  box.base_color = {1, 2, 3};
  box.uvs.clear();
  const PointSet ps = model_vertices(single_part(box));
  ASSERT_EQ(ps.size(), 24u);  // four corners per face
  ASSERT_EQ(ps.normals.size(), 24u);
  ASSERT_EQ(ps.colors.size(), 24u);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    // Each box vertex belongs to one face: the normal is that face's axis, pointing to the
    // side of the box the vertex is on.
    const Eigen::Vector3f n = ps.normals[i];
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(std::abs(n[axis]), 1.0f, 1e-6f);
    EXPECT_GT(n[axis] * ps.points[i][axis], 0.0f);
    EXPECT_EQ(ps.colors[i], (Rgb8{1, 2, 3}));
  }
}

TEST(ModelVertices, TextureColoursAndTransform) {
  TriangleMesh plane = primitives::plane(2, 2);
  auto tex = std::make_shared<Texture>();
  tex->width = 2;
  tex->height = 2;
  tex->rgb = {0, 0, 0, 200, 0, 0, 0, 100, 0, 200, 100, 40};
  plane.texture = tex;
  Model m = single_part(plane);
  ModelNode n;
  n.translation = {0, 0, 5};
  m.nodes = {n};
  m.parts[0].node = 0;
  const PointSet ps = model_vertices(m);
  ASSERT_EQ(ps.size(), 4u);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_FLOAT_EQ(ps.points[i].z(), 5.0f);
    EXPECT_NEAR(ps.normals[i].z(), 1.0f, 1e-6f);
    // Plane corners have uvs on the texture border, where wrapping blends all four texels.
    EXPECT_EQ(ps.colors[i], (Rgb8{100, 50, 10}));
  }
}

TEST(SampleSurface, PointsLieOnThePlaneWithItsNormalAndColour) {
  TriangleMesh plane = primitives::plane(2.0, 1.0);
  plane.colors.assign(plane.vertices.size(), Rgb8{10, 20, 30});
  const PointSet ps = sample_surface(single_part(plane), 5000, 7);
  ASSERT_EQ(ps.size(), 5000u);
  int left = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ASSERT_EQ(ps.points[i].z(), 0.0f);
    ASSERT_LE(std::abs(ps.points[i].x()), 1.0f);
    ASSERT_LE(std::abs(ps.points[i].y()), 0.5f);
    ASSERT_NEAR(ps.normals[i].z(), 1.0f, 1e-6f);
    ASSERT_EQ(ps.colors[i], (Rgb8{10, 20, 30}));
    left += ps.points[i].x() < 0.0f;
  }
  // Half of the area lies at x < 0: binomial sd is sqrt(5000 * 0.25) = 35.
  EXPECT_NEAR(left, 2500, 175);
}

TEST(SampleSurface, FacesAreHitInProportionToTheirArea) {
  // Faces: two of 2 x 3 = 6 (normal x), two of 1 x 3 = 3 (normal y), two of 1 x 2 = 2
  // (normal z); total 22.
  const Model m = single_part(primitives::box(Eigen::Vector3d(1, 2, 3)));
  const std::size_t n = 22000;
  const PointSet ps = sample_surface(m, n, 42);
  int per_axis[3] = {0, 0, 0};
  for (const Eigen::Vector3f& nrm : ps.normals) {
    int axis = 0;
    nrm.cwiseAbs().maxCoeff(&axis);
    ++per_axis[axis];
  }
  // Expected 12000, 6000, 4000; sd below 75.
  EXPECT_NEAR(per_axis[0], 12000, 400);
  EXPECT_NEAR(per_axis[1], 6000, 400);
  EXPECT_NEAR(per_axis[2], 4000, 400);
}

TEST(SampleSurface, OutwardNormalsOnASphere) {
  const double r = 0.3;
  const PointSet ps = sample_surface(single_part(primitives::sphere(r)), 2000, 1);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ASSERT_NEAR(ps.points[i].norm(), r, 6e-4);  // facets sit inside the sphere
    ASSERT_GT(ps.normals[i].dot(ps.points[i].normalized()), 0.99f);
  }
}

TEST(SampleSurface, MirroredTransformKeepsNormalsOutward) {
  Model m = single_part(primitives::sphere(0.2));
  m.root = Eigen::Affine3d(Eigen::Scaling(-1.0, 1.0, 1.0));
  const PointSet ps = sample_surface(m, 500, 3);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ASSERT_GT(ps.normals[i].dot(ps.points[i].normalized()), 0.99f);
  }
}

TEST(SampleSurface, DeterministicPerSeed) {
  const Model m = single_part(primitives::torus(0.3, 0.1));
  const PointSet a = sample_surface(m, 300, 99);
  const PointSet b = sample_surface(m, 300, 99);
  const PointSet c = sample_surface(m, 300, 100);
  ASSERT_EQ(a.size(), 300u);
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, c.points);
  // A longer run starts with the same points: each sample depends only on (seed, index).
  const PointSet longer = sample_surface(m, 600, 99);
  EXPECT_TRUE(std::equal(a.points.begin(), a.points.end(), longer.points.begin()));
}

TEST(SampleSurface, EmptyInputsGiveNoPoints) {
  EXPECT_EQ(sample_surface(Model{}, 10, 1).size(), 0u);
  EXPECT_EQ(sample_surface(single_part(primitives::plane(1, 1)), 0, 1).size(), 0u);
}

}  // namespace
}  // namespace kinsim
