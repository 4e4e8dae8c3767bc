#pragma once
/// Parametric bookshelves: boxed cases with side panels or open frames on four posts, with or
/// without a back panel and a plinth, 1-6 shelves, optionally filled with books. Sizes follow
/// flat-pack and joinery ranges: 0.6-1.2 m wide, 0.8-2.0 m tall, 25-40 cm deep, 16-25 mm boards.
/// Model frame: standing on z = 0, centred on the z axis, the open front towards +x.

#include <cstdint>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim::procedural {

struct BookshelfParams {
  enum class Sides { kPanels, kPosts };

  double width = 0.8, height = 1.8, depth = 0.3;  ///< y, z, x
  double board = 0.018;                           ///< board thickness
  int shelves = 4;                                ///< boards between the bottom and the top
  Sides sides = Sides::kPanels;
  bool back_panel = true;
  double plinth = 0.06;         ///< kick board height under the bottom shelf (0: none)
  double book_fill = 0.0;       ///< 0: empty; else the share of each shelf's width taken by books
  std::uint64_t book_seed = 0;  ///< draws the books' sizes and colours
  Rgb8 color{222, 184, 135};
};

BookshelfParams draw_bookshelf(std::uint64_t seed);
TriangleMesh build_bookshelf(const BookshelfParams& p);

}  // namespace kinsim::procedural
