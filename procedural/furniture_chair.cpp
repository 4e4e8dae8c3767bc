#include "procedural/furniture_chair.hpp"

#include <cmath>

#include "common/numbers.hpp"
#include "procedural/furniture_palette.hpp"
#include "procedural/mesh_assembly.hpp"
#include "procedural/parameter_draw.hpp"

namespace kinsim::procedural {

ChairParams draw_chair(std::uint64_t seed) {
  ParameterDraw d("chair", seed);
  ChairParams p;
  p.seat_width = d.uniform(0.40, 0.52);
  p.seat_depth = d.uniform(0.38, 0.50);
  p.seat_height = d.uniform(0.40, 0.48);
  p.seat_thickness = d.uniform(0.025, 0.07);
  const double legs = d.uniform(0.0, 1.0);
  p.legs = legs < 0.4    ? ChairParams::Legs::kSquare
           : legs < 0.75 ? ChairParams::Legs::kRound
                         : ChairParams::Legs::kPedestal;
  p.leg_size = d.uniform(0.025, 0.05);
  p.leg_inset = d.uniform(0.0, 0.025);
  p.leg_splay = p.legs == ChairParams::Legs::kRound ? d.uniform(0.0, 0.04) : 0.0;
  p.stretchers = p.legs != ChairParams::Legs::kPedestal && d.chance(0.5);
  p.pedestal_feet = d.integer(4, 5);
  const double back = d.uniform(0.0, 1.0);
  p.back = back < 0.45   ? ChairParams::Back::kPanel
           : back < 0.75 ? ChairParams::Back::kSlats
                         : ChairParams::Back::kRails;
  p.back_height = d.uniform(0.30, 0.50);
  p.back_tilt_deg = d.uniform(0.0, 14.0);
  p.back_thickness = d.uniform(0.02, 0.05);
  p.back_bars = p.back == ChairParams::Back::kSlats ? d.integer(2, 5) : d.integer(2, 4);
  p.armrests = d.chance(p.legs == ChairParams::Legs::kPedestal ? 0.6 : 0.25);
  p.arm_height = d.uniform(0.18, 0.26);
  p.frame_color =
      p.legs == ChairParams::Legs::kPedestal ? d.pick(paint_colors()) : d.pick(wood_colors());
  p.seat_color = d.chance(0.5) ? d.pick(fabric_colors()) : p.frame_color;
  return p;
}

namespace {

void add_pedestal(MeshAssembly& a, const ChairParams& p, double seat_bottom) {
  const double foot_z = 0.06;
  const double column_r = 0.025;
  a.cylinder({0, 0, foot_z}, {0, 0, seat_bottom}, column_r, p.frame_color);
  a.box(Eigen::Vector3d(0, 0, seat_bottom - 0.03), Eigen::Vector3d(0.16, 0.16, 0.06),
        p.frame_color);
  const double reach = 0.5 * std::min(p.seat_width, p.seat_depth) + 0.06;
  for (int k = 0; k < p.pedestal_feet; ++k) {
    const double angle = 2.0 * kPi * k / p.pedestal_feet;
    const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0.0);
    Eigen::Affine3d foot = Eigen::Affine3d::Identity();
    foot.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    foot.translation() = 0.5 * reach * dir + Eigen::Vector3d(0, 0, foot_z);
    a.box(foot, Eigen::Vector3d(reach, 0.045, 0.03), p.frame_color);
    // A caster: a wheel on a horizontal axle, resting on the floor.
    const Eigen::Vector3d wheel = (reach - 0.02) * dir + Eigen::Vector3d(0, 0, 0.025);
    const Eigen::Vector3d axle(-dir.y(), dir.x(), 0.0);
    a.cylinder(wheel - 0.012 * axle, wheel + 0.012 * axle, 0.025, {30, 30, 30});
  }
}

void add_legs(MeshAssembly& a, const ChairParams& p, double seat_bottom) {
  const double hx = 0.5 * p.seat_depth - p.leg_inset - 0.5 * p.leg_size;
  const double hy = 0.5 * p.seat_width - p.leg_inset - 0.5 * p.leg_size;
  const double corners[4][2] = {{1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  Eigen::Vector3d top[4], bottom[4];
  for (int i = 0; i < 4; ++i) {
    top[i] = {corners[i][0] * hx, corners[i][1] * hy, seat_bottom};
    const Eigen::Vector2d out = Eigen::Vector2d(corners[i][0], corners[i][1]).normalized();
    bottom[i] = {top[i].x() + p.leg_splay * out.x(), top[i].y() + p.leg_splay * out.y(), 0.0};
    if (p.legs == ChairParams::Legs::kRound) {
      a.cylinder(bottom[i], top[i], 0.5 * p.leg_size, p.frame_color);
    } else {
      a.box(Eigen::Vector3d(top[i].x(), top[i].y(), 0.5 * seat_bottom),
            Eigen::Vector3d(p.leg_size, p.leg_size, seat_bottom), p.frame_color);
    }
  }
  if (!p.stretchers) return;
  const double z = 0.35 * seat_bottom;
  const double s = z / seat_bottom;  // where along each leg the rail meets it
  auto at = [&](int i) { return bottom[i] + s * (top[i] - bottom[i]); };
  const double r = 0.3 * p.leg_size;
  a.cylinder(at(0), at(3), r, p.frame_color);  // left side, front to back
  a.cylinder(at(1), at(2), r, p.frame_color);  // right side
  a.cylinder(at(0), at(1), r, p.frame_color);  // front
}

void add_back(MeshAssembly& a, const ChairParams& p, double seat_top) {
  // The back's own frame: origin at the rear of the seat top, z up the back, tilted back.
  Eigen::Affine3d frame = Eigen::Affine3d::Identity();
  frame.translation() = Eigen::Vector3d(-0.5 * p.seat_depth + 0.5 * p.back_thickness, 0, seat_top);
  frame.linear() = Eigen::AngleAxisd(-p.back_tilt_deg * kPi / 180.0, Eigen::Vector3d::UnitY())
                       .toRotationMatrix();
  auto place = [&](const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
    Eigen::Affine3d pose = frame * Eigen::Translation3d(centre);
    a.box(pose, size, p.frame_color);
  };
  const double h = p.back_height, t = p.back_thickness, w = p.seat_width;
  if (p.back == ChairParams::Back::kPanel) {
    Eigen::Affine3d pose = frame * Eigen::Translation3d(0, 0, 0.5 * h);
    a.box(pose, Eigen::Vector3d(t, w, h), p.seat_color);
    return;
  }
  const double post = std::max(p.leg_size, t);
  // Posts start below the seat top so they join the seat even when the back tilts.
  for (double side : {-1.0, 1.0})
    place({0, side * 0.5 * (w - post), 0.5 * h - 0.02}, {t, post, h + 0.04});
  const double inner = w - 2.0 * post;
  const double rail = 0.06;
  place({0, 0, h - 0.5 * rail}, {0.8 * t, inner + 0.002, rail});  // top rail
  if (p.back == ChairParams::Back::kSlats) {
    const double slat_w = std::min(0.06, inner / (2.0 * p.back_bars));
    const double z0 = 0.06, z1 = h - rail;
    for (int k = 0; k < p.back_bars; ++k) {
      const double y = -0.5 * inner + inner * (k + 0.5) / p.back_bars;
      place({0, y, 0.5 * (z0 + z1)}, {0.6 * t, slat_w, z1 - z0 + 0.002});
    }
    place({0, 0, 0.5 * z0}, {0.8 * t, inner + 0.002, z0});  // bottom rail
  } else {
    for (int k = 0; k < p.back_bars - 1; ++k) {
      const double z = 0.08 + (h - rail - 0.08) * k / std::max(1, p.back_bars - 1);
      place({0, 0, z}, {0.7 * t, inner + 0.002, 0.04});
    }
  }
}

void add_armrests(MeshAssembly& a, const ChairParams& p, double seat_top) {
  const double arm_w = 0.05, arm_t = 0.03;
  const double z = seat_top + p.arm_height;
  const double x0 = -0.5 * p.seat_depth, x1 = 0.5 * p.seat_depth - 0.04;
  for (double side : {-1.0, 1.0}) {
    const double y = side * (0.5 * p.seat_width - 0.5 * arm_w);
    a.box(Eigen::Vector3d(0.5 * (x0 + x1), y, z - 0.5 * arm_t),
          Eigen::Vector3d(x1 - x0, arm_w, arm_t), p.frame_color);
    // The support, from inside the seat up into the pad.
    a.box(Eigen::Vector3d(x1 - 0.05, y, seat_top + 0.5 * p.arm_height - 0.02),
          Eigen::Vector3d(0.035, 0.035, p.arm_height + 0.02), p.frame_color);
  }
}

}  // namespace

TriangleMesh build_chair(const ChairParams& p) {
  MeshAssembly a;
  const double seat_top = p.seat_height;
  const double seat_bottom = seat_top - p.seat_thickness;
  a.box(Eigen::Vector3d(0, 0, seat_top - 0.5 * p.seat_thickness),
        Eigen::Vector3d(p.seat_depth, p.seat_width, p.seat_thickness), p.seat_color);
  if (p.legs == ChairParams::Legs::kPedestal)
    add_pedestal(a, p, seat_bottom);
  else
    add_legs(a, p, seat_bottom);
  add_back(a, p, seat_top);
  if (p.armrests) add_armrests(a, p, seat_top);
  TriangleMesh m = a.take();
  stand_on_origin(m);
  return m;
}

}  // namespace kinsim::procedural
