#pragma once
/// Text and boxes drawn into preview pictures: a 5x7 pixel font (capital letters, digits and a
/// few signs; other characters are left blank), enough to name a class and a frame rate.

#include <array>
#include <cstdint>
#include <string>

#include "render/io/preview.hpp"

namespace kinsim::harness {

using Colour = std::array<std::uint8_t, 3>;

/// Draws `text` (lower case drawn as capitals) with its top-left at (x, y), each font pixel
/// `scale` x `scale` picture pixels, on a dark backing so it reads over any image. Clipped.
void draw_text(Picture& picture, int x, int y, const std::string& text, Colour colour,
               int scale = 2);

/// The outline of the box [u0, u1] x [v0, v1] (inclusive), `thickness` pixels wide. Clipped.
void draw_box(Picture& picture, int u0, int v0, int u1, int v1, Colour colour, int thickness = 2);

}  // namespace kinsim::harness
