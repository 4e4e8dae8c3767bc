#include "procedural/furniture_table.hpp"

#include <cmath>
#include <vector>

#include "common/numbers.hpp"
#include "procedural/furniture_palette.hpp"
#include "procedural/mesh_assembly.hpp"
#include "procedural/parameter_draw.hpp"

namespace kinsim::procedural {

TableParams draw_table(std::uint64_t seed) {
  ParameterDraw d("table", seed);
  TableParams p;
  p.top = d.chance(0.35) ? TableParams::Top::kRound : TableParams::Top::kRectangular;
  p.length = d.uniform(0.8, 1.8);
  p.width = std::min(p.length, d.uniform(0.6, 1.0));
  p.radius = d.uniform(0.35, 0.6);
  p.height = d.uniform(0.70, 0.78);
  p.top_thickness = d.uniform(0.02, 0.05);
  const double base = d.uniform(0.0, 1.0);
  if (p.top == TableParams::Top::kRound)
    p.base = base < 0.5 ? TableParams::Base::kPedestal : TableParams::Base::kLegs;
  else
    p.base = base < 0.8 ? TableParams::Base::kLegs : TableParams::Base::kTrestle;
  p.leg_shape = d.chance(0.5) ? TableParams::LegShape::kRound : TableParams::LegShape::kSquare;
  if (p.top == TableParams::Top::kRound)
    p.legs = d.integer(3, 4);
  else
    p.legs = p.length > 1.5 && d.chance(0.5) ? 6 : 4;
  p.leg_size = d.uniform(0.035, 0.08);
  p.leg_inset = d.uniform(0.02, 0.10);
  p.apron = p.base == TableParams::Base::kLegs && d.chance(0.6);
  p.apron_height = d.uniform(0.05, 0.12);
  p.lower_shelf = p.base == TableParams::Base::kLegs && p.top == TableParams::Top::kRectangular &&
                  d.chance(0.2);
  p.top_color = d.chance(0.7) ? d.pick(wood_colors()) : d.pick(paint_colors());
  p.base_color = d.chance(0.5) ? p.top_color : d.pick(paint_colors());
  return p;
}

namespace {

void add_leg(MeshAssembly& a, const TableParams& p, const Eigen::Vector2d& at, double top) {
  if (p.leg_shape == TableParams::LegShape::kRound)
    a.cylinder({at.x(), at.y(), 0.0}, {at.x(), at.y(), top}, 0.5 * p.leg_size, p.base_color);
  else
    a.box(Eigen::Vector3d(at.x(), at.y(), 0.5 * top), Eigen::Vector3d(p.leg_size, p.leg_size, top),
          p.base_color);
}

/// A rail of square section `size` from a to b (in the horizontal plane at height z).
void add_rail(MeshAssembly& a, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double z,
              double thickness, double height, const Rgb8& color) {
  const Eigen::Vector2d d = to - from;
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector2d mid = 0.5 * (from + to);
  pose.translation() = Eigen::Vector3d(mid.x(), mid.y(), z);
  a.box(pose, Eigen::Vector3d(d.norm(), thickness, height), color);
}

std::vector<Eigen::Vector2d> leg_positions(const TableParams& p) {
  std::vector<Eigen::Vector2d> at;
  if (p.top == TableParams::Top::kRound) {
    const double r = p.radius - p.leg_inset - 0.5 * p.leg_size;
    for (int k = 0; k < p.legs; ++k) {
      const double angle = 2.0 * kPi * k / p.legs + kPi / p.legs;
      at.emplace_back(r * std::cos(angle), r * std::sin(angle));
    }
    return at;
  }
  const double hx = 0.5 * p.length - p.leg_inset - 0.5 * p.leg_size;
  const double hy = 0.5 * p.width - p.leg_inset - 0.5 * p.leg_size;
  // Counter-clockwise around the top, so consecutive legs share a side.
  at = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
  if (p.legs == 6) at = {{hx, hy}, {0, hy}, {-hx, hy}, {-hx, -hy}, {0, -hy}, {hx, -hy}};
  return at;
}

}  // namespace

TriangleMesh build_table(const TableParams& p) {
  MeshAssembly a;
  const double under = p.height - p.top_thickness;  // underside of the top
  const bool round = p.top == TableParams::Top::kRound;
  if (round)
    a.cylinder({0, 0, under}, {0, 0, p.height}, p.radius, p.top_color);
  else
    a.box(Eigen::Vector3d(0, 0, under + 0.5 * p.top_thickness),
          Eigen::Vector3d(p.length, p.width, p.top_thickness), p.top_color);

  switch (p.base) {
    case TableParams::Base::kPedestal: {
      const double column = std::max(0.04, p.leg_size);
      a.cylinder({0, 0, 0.02}, {0, 0, under}, column, p.base_color);
      const double foot = std::min(0.3, 0.75 * (round ? p.radius : 0.5 * p.width));
      a.cylinder({0, 0, 0}, {0, 0, 0.03}, foot, p.base_color);
      break;
    }
    case TableParams::Base::kTrestle: {
      // Two end panels with feet, joined by a stretcher.
      const double hx = 0.5 * p.length - p.leg_inset - 0.5 * p.leg_size;
      const double panel_w = 0.6 * p.width;
      for (double side : {-1.0, 1.0}) {
        a.box(Eigen::Vector3d(side * hx, 0, 0.5 * under), Eigen::Vector3d(p.leg_size, 0.12, under),
              p.base_color);
        a.box(Eigen::Vector3d(side * hx, 0, 0.03), Eigen::Vector3d(0.08, panel_w, 0.06),
              p.base_color);
        a.box(Eigen::Vector3d(side * hx, 0, under - 0.03), Eigen::Vector3d(0.08, panel_w, 0.06),
              p.base_color);
      }
      a.box(Eigen::Vector3d(0, 0, 0.35 * under), Eigen::Vector3d(2 * hx, 0.04, 0.08), p.base_color);
      break;
    }
    case TableParams::Base::kLegs: {
      const auto legs = leg_positions(p);
      for (const auto& at : legs) add_leg(a, p, at, under);
      if (p.apron) {
        const double t = 0.6 * p.leg_size;
        for (std::size_t k = 0; k < legs.size(); ++k) {
          const auto& next = legs[(k + 1) % legs.size()];
          add_rail(a, legs[k], next, under - 0.5 * p.apron_height, t, p.apron_height, p.base_color);
        }
      }
      if (p.lower_shelf) {
        const double hx = 0.5 * p.length - p.leg_inset;
        const double hy = 0.5 * p.width - p.leg_inset;
        a.box(Eigen::Vector3d(0, 0, 0.18), Eigen::Vector3d(2 * hx, 2 * hy, 0.02), p.top_color);
      }
      break;
    }
  }
  TriangleMesh m = a.take();
  stand_on_origin(m);
  return m;
}

}  // namespace kinsim::procedural
