/// The seeded generators: deterministic, plausible real dimensions, every part style reachable,
/// and closed outward-wound surfaces.

#include "procedural/procedural_model.hpp"

#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include <gtest/gtest.h>

#include "procedural/furniture_bookshelf.hpp"
#include "procedural/furniture_chair.hpp"
#include "procedural/furniture_table.hpp"
#include "render/mesh/primitives.hpp"

namespace kinsim::procedural {
namespace {

constexpr int kSeeds = 60;

struct Box {
  Eigen::Vector3f lo, hi;
  Eigen::Vector3f size() const { return hi - lo; }
};

Box bounds(const Model& m) {
  Box b{Eigen::Vector3f::Constant(1e9f), Eigen::Vector3f::Constant(-1e9f)};
  const auto transforms = m.part_transforms(0.0);
  for (std::size_t p = 0; p < m.parts.size(); ++p)
    for (const auto& v : m.parts[p].mesh.vertices) {
      const Eigen::Vector3f w = transforms[p].cast<float>() * v;
      b.lo = b.lo.cwiseMin(w);
      b.hi = b.hi.cwiseMax(w);
    }
  return b;
}

/// A union of closed, consistently wound shells: after welding coincident vertices, every
/// directed edge is matched by as many copies of its reverse (each shell pairs its own).
/// Returns the directed edges that are not.
int unpaired_edges(const TriangleMesh& m) {
  std::map<std::tuple<long, long, long>, std::uint32_t> ids;
  std::vector<std::uint32_t> weld(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    const auto key = std::make_tuple(std::lround(v.x() * 1e5), std::lround(v.y() * 1e5),
                                     std::lround(v.z() * 1e5));
    weld[i] = ids.emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = weld[t[k]], b = weld[t[(k + 1) % 3]];
      if (a != b) ++edges[{a, b}];
    }
  int open = 0;
  for (const auto& [e, n] : edges) {
    auto reverse = edges.find({e.second, e.first});
    if (reverse == edges.end() || reverse->second != n) ++open;
  }
  return open;
}

void expect_closed(const TriangleMesh& m, const std::string& what) {
  EXPECT_EQ(unpaired_edges(m), 0) << what << ": edges without their reverse";
  double volume = 0.0;
  for (const auto& t : m.triangles)
    volume += m.vertices[t[0]].cast<double>().dot(
                  m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) /
              6.0;
  EXPECT_GT(volume, 0.0) << what << ": wound inwards";
}

TEST(ProceduralModels, SameSeedSameMeshOtherSeedOtherMesh) {
  for (const std::string& name : generator_names()) {
    const Model a = generate_model(name, 7), b = generate_model(name, 7),
                c = generate_model(name, 8);
    ASSERT_EQ(a.parts.size(), 1u) << name;
    EXPECT_EQ(a.parts[0].mesh.vertices, b.parts[0].mesh.vertices) << name;
    EXPECT_EQ(a.parts[0].mesh.colors, b.parts[0].mesh.colors) << name;
    EXPECT_NE(bounds(a).size(), bounds(c).size()) << name;
    EXPECT_EQ(a.source, name + " --seed 7");
  }
}

TEST(ProceduralModels, EveryModelIsClosedAndStandsOnTheOrigin) {
  // The check itself: an open rectangle and a box with one face flipped fail it.
  EXPECT_EQ(unpaired_edges(primitives::plane(1.0, 1.0)), 4);
  TriangleMesh flipped = primitives::box(Eigen::Vector3d::Ones());
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  std::swap(flipped.triangles[1][1], flipped.triangles[1][2]);
  EXPECT_GT(unpaired_edges(flipped), 0);
  for (const std::string& name : generator_names())
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const Model m = generate_model(name, seed);
      const std::string what = name + " seed " + std::to_string(seed);
      expect_closed(m.parts[0].mesh, what);
      TriangleMesh copy = m.parts[0].mesh;
      EXPECT_EQ(copy.drop_degenerate(), 0u) << what;
      EXPECT_EQ(m.parts[0].mesh.colors.size(), m.parts[0].mesh.vertices.size()) << what;
      const Box b = bounds(m);
      EXPECT_NEAR(b.lo.z(), 0.0f, 1e-5f) << what;
      EXPECT_NEAR(b.lo.x() + b.hi.x(), 0.0f, 1e-5f) << what;
      EXPECT_NEAR(b.lo.y() + b.hi.y(), 0.0f, 1e-5f) << what;
    }
}

TEST(ProceduralModels, FurnitureHasRealDimensions) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const Eigen::Vector3f chair = bounds(generate_model("chair", seed)).size();
    EXPECT_GE(chair.z(), 0.70f) << seed;  // seat 40-48 cm + back 30-50 cm
    EXPECT_LE(chair.z(), 1.00f) << seed;
    EXPECT_GE(chair.y(), 0.40f) << seed;
    EXPECT_LE(chair.y(), 0.75f) << seed;
    const Eigen::Vector3f table = bounds(generate_model("table", seed)).size();
    EXPECT_GE(table.z(), 0.70f) << seed;
    EXPECT_LE(table.z(), 0.78f) << seed;
    EXPECT_GE(table.x(), 0.60f) << seed;
    EXPECT_LE(table.x(), 1.80f) << seed;
    const Eigen::Vector3f shelf = bounds(generate_model("bookshelf", seed)).size();
    EXPECT_GE(shelf.z(), 0.80f) << seed;
    EXPECT_LE(shelf.z(), 2.00f) << seed;
    EXPECT_GE(shelf.y(), 0.60f) << seed;
    EXPECT_LE(shelf.y(), 1.20f) << seed;
    EXPECT_GE(shelf.x(), 0.25f) << seed;
    EXPECT_LE(shelf.x(), 0.40f) << seed;
  }
}

TEST(ProceduralModels, EveryPartStyleIsDrawn) {
  std::set<int> legs, backs, arms, tops, bases, table_legs, shelves, sides, filled;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const ChairParams c = draw_chair(seed);
    legs.insert(int(c.legs));
    backs.insert(int(c.back));
    arms.insert(int(c.armrests));
    const TableParams t = draw_table(seed);
    tops.insert(int(t.top));
    bases.insert(int(t.base));
    table_legs.insert(t.legs);
    const BookshelfParams b = draw_bookshelf(seed);
    shelves.insert(b.shelves);
    sides.insert(int(b.sides));
    filled.insert(b.book_fill > 0);
  }
  EXPECT_EQ(legs.size(), 3u);
  EXPECT_EQ(backs.size(), 3u);
  EXPECT_EQ(arms.size(), 2u);
  EXPECT_EQ(tops.size(), 2u);
  EXPECT_EQ(bases.size(), 3u);
  EXPECT_EQ(table_legs, (std::set<int>{3, 4, 6}));
  EXPECT_GE(shelves.size(), 4u);
  EXPECT_EQ(sides.size(), 2u);
  EXPECT_EQ(filled.size(), 2u);
}

TEST(ProceduralModels, ShapeClassesComeInSeveralSizes) {
  for (const char* name : {"plane", "corner", "edge", "cylinder", "sphere", "cone", "torus"}) {
    std::set<int> size_classes;
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      const float extent = bounds(generate_model(name, seed)).size().maxCoeff();
      size_classes.insert(extent < 0.22f ? 0 : extent < 0.45f ? 1 : 2);
    }
    EXPECT_EQ(size_classes.size(), 3u) << name;
  }
}

TEST(ProceduralModels, SphereIsExactAndRestsOnTheFloor) {
  const Model m = generate_model("sphere", 3);
  const double r = m.parts[0].analytic_sphere_radius;
  ASSERT_GT(r, 0.0);
  const Eigen::Affine3d at = m.part_transforms(0.0)[0];
  EXPECT_NEAR(at.translation().z(), r, 1e-12);
  EXPECT_NEAR(bounds(m).lo.z(), 0.0f, 1e-6f);
}

TEST(ProceduralModels, UnknownGeneratorIsNamed) {
  EXPECT_FALSE(has_generator("sofa"));
  try {
    generate_model("sofa", 1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'sofa'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("bookshelf"), std::string::npos);
  }
}

TEST(ProceduralModels, HouseholdObjectsHaveRealDimensions) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const Eigen::Vector3f mug = bounds(generate_model("mug", seed)).size();
    EXPECT_GE(mug.z(), 0.08f - 1e-4f) << seed;  // 8-11 cm tall
    EXPECT_LE(mug.z(), 0.11f + 1e-4f) << seed;
    EXPECT_GT(mug.x(), mug.y()) << seed;  // the handle sticks out along +x
    const Eigen::Vector3f bowl = bounds(generate_model("bowl", seed)).size();
    EXPECT_GE(bowl.x(), 0.14f - 1e-3f) << seed;  // 14-18 cm across, 5-7 cm deep
    EXPECT_LE(bowl.x(), 0.18f + 1e-3f) << seed;
    EXPECT_LE(bowl.z(), 0.07f + 1e-4f) << seed;
    const Eigen::Vector3f bottle = bounds(generate_model("bottle", seed)).size();
    EXPECT_GE(bottle.z(), 0.21f) << seed;  // body 14-20 + shoulder 3-5 + neck 4-6 cm
    EXPECT_LE(bottle.z(), 0.31f) << seed;
    const Eigen::Vector3f can = bounds(generate_model("can", seed)).size();
    EXPECT_GE(can.z(), 0.10f - 1e-4f) << seed;
    EXPECT_LE(can.z(), 0.15f + 1e-4f) << seed;
  }
}

}  // namespace
}  // namespace kinsim::procedural
