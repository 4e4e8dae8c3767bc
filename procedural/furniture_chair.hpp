#pragma once
/// Parametric chairs: dining chairs, ladder-backs, slat-backs and office chairs. Dimensions
/// are drawn from the ranges of real chairs (seat height 40-48 cm, seat 38-52 cm square,
/// back 30-50 cm above the seat; ANSI/BIFMA X5.1 and common dining-chair catalogues).
/// Model frame: standing on z = 0, centred on the z axis, the seat's front towards +x.

#include <cstdint>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim::procedural {

struct ChairParams {
  enum class Legs { kSquare, kRound, kPedestal };
  enum class Back { kPanel, kSlats, kRails };

  double seat_width = 0.45, seat_depth = 0.44, seat_height = 0.45, seat_thickness = 0.04;
  Legs legs = Legs::kSquare;
  double leg_size = 0.035;  ///< side of a square leg, diameter of a round one
  double leg_inset = 0.01;  ///< from the seat's edge
  double leg_splay = 0.0;   ///< round legs: outward offset at the floor
  bool stretchers = false;  ///< rails between the legs
  int pedestal_feet = 5;    ///< office base: star feet with casters
  Back back = Back::kPanel;
  double back_height = 0.40;  ///< above the seat
  double back_tilt_deg = 8.0;
  double back_thickness = 0.03;
  int back_bars = 3;  ///< slats or rails
  bool armrests = false;
  double arm_height = 0.22;  ///< above the seat
  Rgb8 frame_color{164, 116, 73};
  Rgb8 seat_color{70, 80, 110};
};

ChairParams draw_chair(std::uint64_t seed);
TriangleMesh build_chair(const ChairParams& p);

}  // namespace kinsim::procedural
