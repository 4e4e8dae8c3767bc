#include "render/mesh/triangle_mesh.hpp"

#include <limits>

#include <gtest/gtest.h>

namespace kinsim {
namespace {

/// 2 x 2 texture, row 0 on top:
///   (0, 0, 0)    (200, 0, 0)
///   (0, 100, 0)  (200, 100, 40)
Texture two_by_two() {
  Texture t;
  t.width = 2;
  t.height = 2;
  t.rgb = {0, 0, 0, 200, 0, 0, 0, 100, 0, 200, 100, 40};
  return t;
}

TEST(Texture, TexelCentresReturnTheTexel) {
  const Texture t = two_by_two();
  EXPECT_EQ(t.sample_bilinear(0.25f, 0.25f), (Rgb8{0, 0, 0}));
  EXPECT_EQ(t.sample_bilinear(0.75f, 0.25f), (Rgb8{200, 0, 0}));
  EXPECT_EQ(t.sample_bilinear(0.25f, 0.75f), (Rgb8{0, 100, 0}));  // v grows downwards
  EXPECT_EQ(t.sample_bilinear(0.75f, 0.75f), (Rgb8{200, 100, 40}));
}

TEST(Texture, BilinearWeights) {
  const Texture t = two_by_two();
  // Centre of the image: the mean of all four texels.
  EXPECT_EQ(t.sample_bilinear(0.5f, 0.5f), (Rgb8{100, 50, 10}));
  // Half way between the two top texels.
  EXPECT_EQ(t.sample_bilinear(0.5f, 0.25f), (Rgb8{100, 0, 0}));
  // A quarter of the way from the top-right texel down to the bottom-right one.
  EXPECT_EQ(t.sample_bilinear(0.75f, 0.375f), (Rgb8{200, 25, 10}));

  // 3 x 1 ramp: u = 0.6 sits at x = 1.3 texels, 0.7 * 90 + 0.3 * 180 = 117.
  Texture ramp;
  ramp.width = 3;
  ramp.height = 1;
  ramp.rgb = {0, 0, 0, 90, 9, 1, 180, 18, 2};
  EXPECT_EQ(ramp.sample_bilinear(0.5f, 0.5f), (Rgb8{90, 9, 1}));
  EXPECT_EQ(ramp.sample_bilinear(0.6f, 0.5f), (Rgb8{117, 12, 1}));
}

TEST(Texture, CoordinatesWrap) {
  const Texture t = two_by_two();
  EXPECT_EQ(t.sample_bilinear(1.25f, 0.25f), (Rgb8{0, 0, 0}));
  EXPECT_EQ(t.sample_bilinear(-0.75f, 2.75f), (Rgb8{0, 100, 0}));
  // u = 0 lies between the last and the first column: their mean.
  EXPECT_EQ(t.sample_bilinear(0.0f, 0.25f), (Rgb8{100, 0, 0}));
}

TEST(Texture, EmptyTextureIsBlack) {
  EXPECT_EQ(Texture{}.sample_bilinear(0.5f, 0.5f), (Rgb8{0, 0, 0}));
}

TriangleMesh one_triangle() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  return m;
}

TEST(TriangleMesh, ColorFallsBackFromTextureToVertexColoursToBase) {
  TriangleMesh m = one_triangle();
  m.base_color = {7, 8, 9};
  EXPECT_EQ(m.color_at(0, 0.2f, 0.3f), (Rgb8{7, 8, 9}));

  m.colors = {{200, 0, 0}, {0, 100, 0}, {0, 0, 40}};
  // Weights 1 - b1 - b2 = 0.25, b1 = 0.25, b2 = 0.5.
  EXPECT_EQ(m.color_at(0, 0.25f, 0.5f), (Rgb8{50, 25, 20}));
  EXPECT_EQ(m.color_at(0, 0.0f, 0.0f), (Rgb8{200, 0, 0}));

  // A texture without uvs cannot be sampled: vertex colours still apply.
  m.texture = std::make_shared<Texture>(two_by_two());
  EXPECT_EQ(m.color_at(0, 0.25f, 0.5f), (Rgb8{50, 25, 20}));

  // uv = 0.5 * (0.75, 0.25) + 0.5 * (0.75, 0.75) = (0.75, 0.5): mean of the right column.
  m.uvs = {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.75f, 0.75f}};
  EXPECT_EQ(m.color_at(0, 0.5f, 0.5f), (Rgb8{200, 50, 20}));
  EXPECT_EQ(m.color_at(0, 0.0f, 0.0f), (Rgb8{0, 0, 0}));

  EXPECT_EQ(m.color_at(5, 0.0f, 0.0f), m.base_color);  // no such triangle
}

TEST(TriangleMesh, DropDegenerateKeepsOnlyRealTriangles) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  TriangleMesh m;
  m.vertices = {{0, 0, 0},   {1, 0, 0}, {0, 1, 0},   {2, 0, 0},
                {nan, 0, 0}, {1, 0, 0}, {0, inf, 0}, {1, 1, 1}};
  m.triangles = {
      {0, 1, 2},   // good
      {0, 1, 3},   // collinear
      {0, 0, 2},   // repeated index
      {1, 5, 2},   // two distinct vertices at the same place
      {0, 1, 4},   // NaN
      {0, 6, 1},   // infinity
      {0, 1, 99},  // index out of range
      {1, 7, 2},   // good
  };
  EXPECT_EQ(m.drop_degenerate(), 6u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{1, 7, 2}));
  EXPECT_EQ(m.drop_degenerate(), 0u);
}

TEST(TriangleMesh, DropDegenerateKeepsThinButRealTriangles) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1e-3f, 0}};  // 1 mm high over 1 m
  m.triangles = {{0, 1, 2}};
  EXPECT_EQ(m.drop_degenerate(), 0u);
}

TEST(TriangleMesh, AreaSumsTriangles) {
  TriangleMesh m;
  // Right triangle with legs 3 and 4 (area 6) and a unit square as two triangles.
  m.vertices = {{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}, {3, 5, 6}};
  EXPECT_DOUBLE_EQ(m.area(), 7.0);
  m.triangles.push_back({0, 1, 42});  // ignored
  EXPECT_DOUBLE_EQ(m.area(), 7.0);
}

}  // namespace
}  // namespace kinsim
