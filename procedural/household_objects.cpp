#include "procedural/household_objects.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/numbers.hpp"
#include "procedural/furniture_palette.hpp"
#include "procedural/mesh_assembly.hpp"
#include "procedural/parameter_draw.hpp"
#include "render/mesh/primitives.hpp"

namespace kinsim::procedural {

namespace {

using Profile = std::vector<Eigen::Vector2d>;

/// A quarter turn from (r0, z0) to (r1, z1), bulging outwards: a bowl's or a shoulder's curve.
void arc(Profile& p, double r0, double z0, double r1, double z1, int steps) {
  for (int k = 1; k <= steps; ++k) {
    const double t = 0.5 * kPi * k / steps;
    p.emplace_back(r0 + (r1 - r0) * std::sin(t), z0 + (z1 - z0) * (1.0 - std::cos(t)));
  }
}

TriangleMesh mug(ParameterDraw& d) {
  // Mugs: 7-9 cm across, 8-11 cm tall, 4-6 mm walls (Nguyen-style ceramic mugs).
  const double r = d.uniform(0.035, 0.045), h = d.uniform(0.08, 0.11), w = d.uniform(0.004, 0.006);
  const Rgb8 color = d.pick(paint_colors());
  MeshAssembly a;
  a.add(lathe({{0, 0}, {r, 0}, {r, h}, {r - w, h}, {r - w, 0.008}, {0, 0.008}}),
        Eigen::Affine3d::Identity(), color);
  // The handle: a ring standing in the x-z plane, half of it inside the wall.
  const double major = d.uniform(0.022, 0.03), minor = d.uniform(0.005, 0.007);
  a.add(
      primitives::torus(major, minor),
      Eigen::Translation3d(r, 0, 0.5 * h) * Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitX()),
      color);
  return a.take();
}

TriangleMesh bowl(ParameterDraw& d) {
  // Bowls: 14-18 cm across, 5-7 cm deep, on a foot of half the width or less.
  const double r = d.uniform(0.07, 0.09), h = d.uniform(0.05, 0.07), w = 0.005;
  const double foot = d.uniform(0.35, 0.5) * r;
  Profile p = {{0, 0}, {foot, 0}, {foot, 0.006}};
  arc(p, foot, 0.006, r, h, 10);
  p.emplace_back(r - w, h);
  Profile inner;
  arc(inner, foot - w, 0.006 + w, r - w, h, 10);
  for (auto it = inner.rbegin() + 1; it != inner.rend(); ++it) p.push_back(*it);
  p.emplace_back(foot - w, 0.006 + w);
  p.emplace_back(0, 0.006 + w);
  MeshAssembly a;
  a.add(lathe(p), Eigen::Affine3d::Identity(), d.pick(paint_colors()));
  return a.take();
}

TriangleMesh box(ParameterDraw& d) {
  // Food boxes: 5-8 cm deep, 14-20 cm wide, 19-30 cm tall.
  MeshAssembly a;
  a.box(Eigen::Vector3d(0, 0, 0),
        Eigen::Vector3d(d.uniform(0.05, 0.08), d.uniform(0.14, 0.2), d.uniform(0.19, 0.3)),
        d.pick(paint_colors()));
  return a.take();
}

TriangleMesh can(ParameterDraw& d) {
  // Food and drink cans: 6.5-8.5 cm across, 10-15 cm tall, a rim recessed lid.
  const double r = d.uniform(0.033, 0.042), h = d.uniform(0.10, 0.15);
  MeshAssembly a;
  a.add(lathe({{0, 0},
               {r - 0.003, 0},
               {r, 0.004},
               {r, h - 0.004},
               {r - 0.002, h},
               {r - 0.004, h},
               {r - 0.005, h - 0.004},
               {0, h - 0.004}}),
        Eigen::Affine3d::Identity(), d.pick(paint_colors()));
  return a.take();
}

TriangleMesh bottle(ParameterDraw& d) {
  // Bottles: a 6-9 cm body 14-20 cm tall, a shoulder, a 2.4-3 cm neck 4-6 cm long.
  const double r = d.uniform(0.03, 0.045), body = d.uniform(0.14, 0.2);
  const double neck_r = d.uniform(0.012, 0.015), shoulder = d.uniform(0.03, 0.05);
  const double neck = d.uniform(0.04, 0.06);
  Profile p = {{0, 0}, {r, 0}, {r, body}};
  for (int k = 1; k <= 8; ++k) {  // the shoulder narrows like a quarter cosine
    const double t = double(k) / 8;
    p.emplace_back(neck_r + (r - neck_r) * 0.5 * (1 + std::cos(kPi * t)), body + shoulder * t);
  }
  p.emplace_back(neck_r, body + shoulder + neck);
  p.emplace_back(0, body + shoulder + neck);
  MeshAssembly a;
  a.add(lathe(p), Eigen::Affine3d::Identity(), d.pick(paint_colors()));
  return a.take();
}

TriangleMesh ball(ParameterDraw& d) {
  MeshAssembly a;
  a.add(primitives::sphere(d.uniform(0.03, 0.05)), Eigen::Affine3d::Identity(),
        d.pick(paint_colors()));
  return a.take();
}

TriangleMesh funnel(ParameterDraw& d) {
  MeshAssembly a;
  a.add(primitives::cone(d.uniform(0.04, 0.06), d.uniform(0.08, 0.12)), Eigen::Affine3d::Identity(),
        d.pick(paint_colors()));
  return a.take();
}

TriangleMesh ring(ParameterDraw& d) {
  MeshAssembly a;  // lying flat, like a roll of tape
  a.add(primitives::torus(d.uniform(0.035, 0.05), d.uniform(0.012, 0.02)),
        Eigen::Affine3d::Identity(), d.pick(paint_colors()));
  return a.take();
}

struct Generator {
  std::string_view name;
  TriangleMesh (*build)(ParameterDraw&);
};
constexpr Generator kGenerators[] = {{"mug", mug},       {"bowl", bowl},     {"box", box},
                                     {"can", can},       {"bottle", bottle}, {"ball", ball},
                                     {"funnel", funnel}, {"ring", ring}};

}  // namespace

TriangleMesh lathe(const std::vector<Eigen::Vector2d>& profile) {
  double r_max = 0;
  for (const Eigen::Vector2d& q : profile) r_max = std::max(r_max, q.x());
  const int n = primitives::segments_for_radius(r_max);
  TriangleMesh m;
  // One vertex for a profile point on the axis, a ring of n for any other: the surface is
  // then closed edge by edge.
  std::vector<std::uint32_t> first(profile.size());
  std::vector<bool> on_axis(profile.size());
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Eigen::Vector2d& q = profile[i];
    first[i] = std::uint32_t(m.vertices.size());
    on_axis[i] = q.x() <= 0.0;
    const int ring = on_axis[i] ? 1 : n;
    for (int j = 0; j < ring; ++j) {
      const double phi = 2.0 * kPi * j / n;
      m.vertices.emplace_back(float(q.x() * std::cos(phi)), float(q.x() * std::sin(phi)),
                              float(q.y()));
    }
  }
  const auto at = [&](std::size_t i, int j) {
    return on_axis[i] ? first[i] : first[i] + std::uint32_t(j % n);
  };
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    for (int j = 0; j < n; ++j) {
      // Corners counter-clockwise seen from outside; a corner on the axis makes a triangle.
      const std::uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), e = at(i + 1, j);
      if (!on_axis[i]) m.triangles.push_back({a, b, c});
      if (!on_axis[i + 1]) m.triangles.push_back({a, c, e});
    }
  return m;
}

const std::vector<std::string_view>& household_object_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> v;
    for (const Generator& g : kGenerators) v.push_back(g.name);
    return v;
  }();
  return names;
}

bool is_household_object(std::string_view name) {
  for (const Generator& g : kGenerators)
    if (g.name == name) return true;
  return false;
}

Model build_household_object(std::string_view name, std::uint64_t seed) {
  for (const Generator& g : kGenerators)
    if (g.name == name) {
      ParameterDraw d(name, seed);
      ModelPart part;
      part.mesh = g.build(d);
      stand_on_origin(part.mesh);
      Model m;
      m.source = std::string(name) + " --seed " + std::to_string(seed);
      m.parts.push_back(std::move(part));
      return m;
    }
  throw std::invalid_argument("unknown household object '" + std::string(name) + "'");
}

}  // namespace kinsim::procedural
