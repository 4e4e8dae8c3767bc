#pragma once
/// Surface colours for generated furniture: woods, paints and fabrics, so instances differ in
/// colour as they do in shape (the colour reaches the PCD's rgba and the preview pictures).

#include <vector>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim::procedural {

inline const std::vector<Rgb8>& wood_colors() {
  static const std::vector<Rgb8> c = {{164, 116, 73}, {120, 81, 45},   {193, 154, 107},
                                      {94, 60, 38},   {222, 184, 135}, {60, 40, 30}};
  return c;
}

inline const std::vector<Rgb8>& paint_colors() {
  static const std::vector<Rgb8> c = {{235, 235, 230}, {40, 40, 45},  {170, 30, 35},
                                      {40, 70, 120},   {90, 120, 80}, {200, 200, 205}};
  return c;
}

inline const std::vector<Rgb8>& fabric_colors() {
  static const std::vector<Rgb8> c = {
      {70, 80, 110}, {120, 40, 40}, {60, 60, 60}, {150, 130, 100}, {40, 90, 70}};
  return c;
}

}  // namespace kinsim::procedural
