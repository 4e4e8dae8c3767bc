#pragma once
/// Parametric tables: rectangular dining and desk tables on four or six legs, round and square
/// tables on legs or a pedestal, trestle tables. Top heights 70-78 cm, tops 0.6-1.8 m (dining
/// and desk standards, e.g. EN 1730 / BIFMA desk heights); leg, apron and shelf styles vary.
/// Model frame: standing on z = 0, centred on the z axis, the long side along x.

#include <cstdint>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim::procedural {

struct TableParams {
  enum class Top { kRectangular, kRound };
  enum class Base { kLegs, kPedestal, kTrestle };
  enum class LegShape { kSquare, kRound };

  Top top = Top::kRectangular;
  double length = 1.2, width = 0.8;  ///< rectangular top (x, y)
  double radius = 0.5;               ///< round top
  double height = 0.74;              ///< floor to top surface
  double top_thickness = 0.03;
  Base base = Base::kLegs;
  LegShape leg_shape = LegShape::kSquare;
  int legs = 4;  ///< 3 or 4 under a round top; 4 or 6 under a rectangular one
  double leg_size = 0.05;
  double leg_inset = 0.05;
  bool apron = true;  ///< rails under the top joining the legs
  double apron_height = 0.08;
  bool lower_shelf = false;
  Rgb8 top_color{164, 116, 73};
  Rgb8 base_color{120, 81, 45};
};

TableParams draw_table(std::uint64_t seed);
TriangleMesh build_table(const TableParams& p);

}  // namespace kinsim::procedural
