#include "procedural/furniture_bookshelf.hpp"

#include <algorithm>
#include <cmath>

#include "procedural/furniture_palette.hpp"
#include "procedural/mesh_assembly.hpp"
#include "procedural/parameter_draw.hpp"

namespace kinsim::procedural {

BookshelfParams draw_bookshelf(std::uint64_t seed) {
  ParameterDraw d("bookshelf", seed);
  BookshelfParams p;
  p.width = d.uniform(0.6, 1.2);
  p.height = d.uniform(0.8, 2.0);
  p.depth = d.uniform(0.25, 0.40);
  p.board = d.uniform(0.016, 0.025);
  // Compartments of 25-40 cm, as books need.
  const int max_shelves = std::max(1, static_cast<int>(p.height / 0.25) - 1);
  const int min_shelves = std::max(1, static_cast<int>(p.height / 0.40) - 1);
  p.shelves = std::min(6, d.integer(min_shelves, max_shelves));
  p.sides = d.chance(0.75) ? BookshelfParams::Sides::kPanels : BookshelfParams::Sides::kPosts;
  p.back_panel = d.chance(p.sides == BookshelfParams::Sides::kPanels ? 0.7 : 0.3);
  p.plinth = d.chance(0.5) ? d.uniform(0.04, 0.10) : 0.0;
  p.book_fill = d.chance(0.6) ? d.uniform(0.3, 0.9) : 0.0;
  p.book_seed = seed;
  p.color = d.chance(0.6) ? d.pick(wood_colors()) : d.pick(paint_colors());
  return p;
}

namespace {

/// Books standing on one shelf, from y0 to y1, up to `clear` high.
void add_books(MeshAssembly& a, ParameterDraw& d, const BookshelfParams& p, double y0, double y1,
               double z, double clear) {
  static const std::vector<Rgb8> covers = {{150, 30, 30}, {30, 60, 120}, {220, 200, 160},
                                           {40, 110, 60}, {30, 30, 30},  {200, 120, 40}};
  const double depth = p.depth - (p.back_panel ? p.board : 0.0);
  double y = y0 + d.uniform(0.0, 0.3) * (1.0 - p.book_fill) * (y1 - y0);
  const double end = y + p.book_fill * (y1 - y0);
  while (true) {
    const double w = d.uniform(0.015, 0.06);
    if (y + w > std::min(end, y1)) break;
    const double h = std::min(clear - 0.01, d.uniform(0.6, 0.95) * clear);
    const double bd = d.uniform(0.6, 0.95) * depth;
    const double front = 0.5 * p.depth - 0.01;
    a.box(Eigen::Vector3d(front - 0.5 * bd, y + 0.5 * w, z + 0.5 * h), Eigen::Vector3d(bd, w, h),
          d.pick(covers));
    y += w + (d.chance(0.15) ? d.uniform(0.005, 0.04) : 0.0005);
  }
}

}  // namespace

TriangleMesh build_bookshelf(const BookshelfParams& p) {
  MeshAssembly a;
  const double t = p.board;
  const double hw = 0.5 * p.width, hd = 0.5 * p.depth;
  const double post = 0.04;
  const double side = p.sides == BookshelfParams::Sides::kPanels ? t : post;
  const double inner_w = p.width - 2.0 * side;
  if (p.sides == BookshelfParams::Sides::kPanels) {
    for (double s : {-1.0, 1.0})
      a.box(Eigen::Vector3d(0, s * (hw - 0.5 * t), 0.5 * p.height),
            Eigen::Vector3d(p.depth, t, p.height), p.color);
  } else {
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        a.box(Eigen::Vector3d(sx * (hd - 0.5 * post), sy * (hw - 0.5 * post), 0.5 * p.height),
              Eigen::Vector3d(post, post, p.height), p.color);
  }
  if (p.back_panel)
    a.box(Eigen::Vector3d(-hd + 0.5 * t, 0, 0.5 * p.height),
          Eigen::Vector3d(t, inner_w + 0.002, p.height), p.color);
  if (p.plinth > 0)
    a.box(Eigen::Vector3d(hd - 0.03 - 0.5 * t, 0, 0.5 * p.plinth),
          Eigen::Vector3d(t, inner_w + 0.002, p.plinth), p.color);

  // Bottom, shelves and top, equally spaced between the plinth and the top.
  const double bottom = p.plinth;
  const int boards = p.shelves + 2;
  const double pitch = (p.height - bottom - t) / (boards - 1);
  ParameterDraw books("bookshelf-books", p.book_seed);
  for (int k = 0; k < boards; ++k) {
    const double z = bottom + k * pitch;
    a.box(Eigen::Vector3d(0, 0, z + 0.5 * t), Eigen::Vector3d(p.depth, inner_w + 0.002, t),
          p.color);
    if (p.book_fill > 0 && k + 1 < boards)
      add_books(a, books, p, -0.5 * inner_w, 0.5 * inner_w, z + t, pitch - t);
  }
  TriangleMesh m = a.take();
  stand_on_origin(m);
  return m;
}

}  // namespace kinsim::procedural
