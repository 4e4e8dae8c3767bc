#include "harness/pictures/label_font.hpp"

#include <algorithm>
#include <cctype>

namespace kinsim::harness {

namespace {

struct Glyph {
  char c;
  std::uint8_t rows[7];  ///< 5 bits per row, bit 4 the leftmost column
};

constexpr Glyph kGlyphs[] = {
    {'A', {14, 17, 17, 31, 17, 17, 17}}, {'B', {30, 17, 17, 30, 17, 17, 30}},
    {'C', {14, 17, 16, 16, 16, 17, 14}}, {'D', {30, 17, 17, 17, 17, 17, 30}},
    {'E', {31, 16, 16, 30, 16, 16, 31}}, {'F', {31, 16, 16, 30, 16, 16, 16}},
    {'G', {14, 17, 16, 23, 17, 17, 15}}, {'H', {17, 17, 17, 31, 17, 17, 17}},
    {'I', {14, 4, 4, 4, 4, 4, 14}},      {'K', {17, 18, 20, 24, 20, 18, 17}},
    {'L', {16, 16, 16, 16, 16, 16, 31}}, {'M', {17, 27, 21, 21, 17, 17, 17}},
    {'N', {17, 25, 21, 19, 17, 17, 17}}, {'O', {14, 17, 17, 17, 17, 17, 14}},
    {'P', {30, 17, 17, 30, 16, 16, 16}}, {'R', {30, 17, 17, 30, 20, 18, 17}},
    {'S', {15, 16, 16, 14, 1, 1, 30}},   {'T', {31, 4, 4, 4, 4, 4, 4}},
    {'U', {17, 17, 17, 17, 17, 17, 14}}, {'V', {17, 17, 17, 17, 17, 10, 4}},
    {'W', {17, 17, 17, 21, 21, 21, 10}}, {'X', {17, 17, 10, 4, 10, 17, 17}},
    {'Y', {17, 17, 10, 4, 4, 4, 4}},     {'Q', {14, 17, 17, 17, 21, 18, 13}},
    {'J', {7, 2, 2, 2, 2, 18, 12}},      {'Z', {31, 1, 2, 4, 8, 16, 31}},
    {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},
    {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {31, 2, 4, 2, 1, 17, 14}},
    {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},
    {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},
    {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
    {'.', {0, 0, 0, 0, 0, 12, 12}},      {':', {0, 12, 12, 0, 12, 12, 0}},
    {'%', {24, 25, 2, 4, 8, 19, 3}},     {'-', {0, 0, 0, 31, 0, 0, 0}},
    {'(', {2, 4, 8, 8, 8, 4, 2}},        {')', {8, 4, 2, 2, 2, 4, 8}},
    {'/', {1, 1, 2, 4, 8, 16, 16}},
};

const Glyph* glyph(char c) {
  const char upper = char(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kGlyphs)
    if (g.c == upper) return &g;
  return nullptr;
}

void put(Picture& p, int u, int v, Colour c) {
  if (u < 0 || v < 0 || u >= p.width || v >= p.height) return;
  std::uint8_t* px = p.rgb.data() + (std::size_t(v) * std::size_t(p.width) + std::size_t(u)) * 3;
  px[0] = c[0], px[1] = c[1], px[2] = c[2];
}

}  // namespace

void draw_text(Picture& picture, int x, int y, const std::string& text, Colour colour, int scale) {
  const int advance = 6 * scale;
  const Colour backing{0, 0, 0};
  for (int v = y - scale; v < y + 8 * scale; ++v)
    for (int u = x - scale; u < x + advance * int(text.size()); ++u) put(picture, u, v, backing);
  for (std::size_t k = 0; k < text.size(); ++k) {
    const Glyph* g = glyph(text[k]);
    if (!g) continue;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col) {
        if (!(g->rows[row] & (16 >> col))) continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx)
            put(picture, x + int(k) * advance + col * scale + dx, y + row * scale + dy, colour);
      }
  }
}

void draw_box(Picture& picture, int u0, int v0, int u1, int v1, Colour colour, int thickness) {
  for (int t = 0; t < thickness; ++t) {
    for (int u = u0 - t; u <= u1 + t; ++u)
      put(picture, u, v0 - t, colour), put(picture, u, v1 + t, colour);
    for (int v = v0 - t; v <= v1 + t; ++v)
      put(picture, u0 - t, v, colour), put(picture, u1 + t, v, colour);
  }
}

}  // namespace kinsim::harness
