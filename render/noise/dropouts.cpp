#include "render/noise/dropouts.hpp"

#include <algorithm>
#include <cmath>

#include "common/numbers.hpp"
#include "common/parallel.hpp"
#include "render/noise/window_links.hpp"

namespace kinsim {

namespace {

constexpr double kDeg = kPi / 180;

}  // namespace

Dropouts::Dropouts(DropoutConfig config)
    : config_(config),
      grazing_from_(config.grazing_deg >= 90
                        ? -1.0f
                        : float(std::cos((config.grazing_deg - config.grazing_ramp_deg) * kDeg))) {}

int Dropouts::window_radius(double factor) const {
  if (!(config_.min_consistent > 0)) return 0;
  return int(std::lround((config_.window_px - 1) / 2.0 / factor));
}

double Dropouts::grazing_probability(double theta) const {
  if (config_.grazing_deg >= 90) return 0.0;
  const double limit = config_.grazing_deg * kDeg, ramp = config_.grazing_ramp_deg * kDeg;
  if (ramp <= 0) return theta >= limit ? 1.0 : 0.0;
  return std::clamp((theta - (limit - ramp)) / (2 * ramp), 0.0, 1.0);
}

namespace {

/// Bits [first, first + count) of a row of 64-bit words, count <= 63.
inline std::uint64_t bits_at(const std::uint64_t* row, int first, int count) {
  const int k = first >> 6, shift = first & 63;
  std::uint64_t b = row[k] >> shift;
  if (shift + count > 64) b |= row[k + 1] << (64 - shift);
  return b & ((std::uint64_t(1) << count) - 1);
}

/// Set bits of x. The x86-64 baseline has no popcnt instruction, and __builtin_popcountll is
/// then a library call.
inline int bit_count(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return int((x * 0x0101010101010101ull) >> 56);
}

/// Bit u of the result is bit u - 1 of `row` (one column to the right).
inline std::uint64_t shifted_right(const std::uint64_t* row, int k) {
  return (row[k] << 1) | (k > 0 ? row[k - 1] >> 63 : 0);
}

}  // namespace

/// The matcher's window fails where too little of it lies on the centre pixel's surface. "On
/// the surface" is connectivity: adjacent pixels belong together when each lies on the other's
/// tangent plane within jump_px of disparity — true along slopes and creases, false across a
/// depth jump or into a hole — and a window pixel counts when a 4-connected path inside the
/// window joins it to the centre. A window without a rough pixel (invalid, or cut from a
/// neighbour) is whole, so only windows near rough pixels are searched. Links, rough pixels and
/// their neighbourhoods are kept as bit rows, 64 pixels a word.
void Dropouts::prepare_window_test(const Frame& frame, const MatchingScale& matching,
                                   int threads) const {
  const int W = frame.width(), H = frame.height();
  width_ = W, height_ = H;
  radius_ = config_.enabled ? window_radius(matching.factor) : 0;
  if (radius_ <= 0) return;
  const int radius = radius_;
  const float tolerance = float(config_.jump_px / matching.fb);
  const auto& P = frame.points;
  const auto& N = frame.normals;
  const int words = words_ = (W + 63) / 64 + 1;  // a spare word: bits_at may read past the last
  const std::size_t bit_rows = std::size_t(H) * std::size_t(words);
  valid_.assign(bit_rows, 0);
  right_.assign(bit_rows, 0);
  down_.assign(bit_rows, 0);
  near_rough_.assign(bit_rows, 0);
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    thread_local std::vector<std::uint8_t> valid, right, down;
    valid.resize(std::size_t(W)), right.resize(std::size_t(W)), down.resize(std::size_t(W));
    const std::size_t row = v * std::size_t(W);
    const bool below = int(v) + 1 < H;
    window_links_row(W, tolerance, P[row].data(), N[row].data(),
                     below ? P[row + std::size_t(W)].data() : nullptr,
                     below ? N[row + std::size_t(W)].data() : nullptr, valid.data(), right.data(),
                     down.data());
    std::uint64_t* va = &valid_[v * std::size_t(words)];
    std::uint64_t* ri = &right_[v * std::size_t(words)];
    std::uint64_t* dn = &down_[v * std::size_t(words)];
    for (int u = 0; u < W; ++u) {
      const int k = u >> 6, b = u & 63;
      va[k] |= std::uint64_t(valid[std::size_t(u)]) << b;
      ri[k] |= std::uint64_t(right[std::size_t(u)]) << b;
      dn[k] |= std::uint64_t(down[std::size_t(u)]) << b;
    }
  });
  // Rough pixels, widened by the radius along the row (window_failures_in_row widens them
  // across rows).
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    thread_local std::vector<std::uint64_t> rough;
    rough.assign(std::size_t(words), 0);
    const std::uint64_t* va = &valid_[v * std::size_t(words)];
    const std::uint64_t* ri = &right_[v * std::size_t(words)];
    const std::uint64_t* dn = &down_[v * std::size_t(words)];
    const std::uint64_t* up = v > 0 ? &down_[(v - 1) * std::size_t(words)] : nullptr;
    for (int k = 0; k < words; ++k) {
      const int lo = 64 * k;
      std::uint64_t inside = 0;  // columns 0..W-1 of this word
      if (lo < W) inside = W - lo >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << (W - lo)) - 1;
      std::uint64_t not_right_edge = inside, not_left_edge = inside;
      if (lo <= W - 1 && W - 1 < lo + 64) not_right_edge &= ~(std::uint64_t(1) << (W - 1 - lo));
      if (k == 0) not_left_edge &= ~std::uint64_t(1);
      std::uint64_t r = ~va[k] & inside;
      r |= ~ri[k] & not_right_edge;                // cut from the right neighbour
      r |= ~shifted_right(ri, k) & not_left_edge;  // cut from the left neighbour
      if (int(v) + 1 < H) r |= ~dn[k] & inside;    // from the one below
      if (up) r |= ~up[k] & inside;                // from the one above
      rough[std::size_t(k)] = r;
    }
    std::uint64_t* out = &near_rough_[v * std::size_t(words)];
    for (int k = 0; k < words; ++k) {
      std::uint64_t d = rough[std::size_t(k)];
      const std::uint64_t prev = k > 0 ? rough[std::size_t(k - 1)] : 0;
      const std::uint64_t next = k + 1 < words ? rough[std::size_t(k + 1)] : 0;
      for (int s = 1; s <= radius; ++s)
        d |= (rough[std::size_t(k)] << s) | (prev >> (64 - s)) | (rough[std::size_t(k)] >> s) |
             (next << (64 - s));
      out[k] = d;
    }
  });
}

void Dropouts::window_failures_in_row(int v, std::uint8_t* failed) const {
  std::fill(failed, failed + width_, std::uint8_t(0));
  if (radius_ <= 0) return;
  const int y0 = std::max(0, v - radius_), y1 = std::min(height_ - 1, v + radius_);
  for (int k = 0; k < words_; ++k) {
    std::uint64_t candidates = 0;
    for (int y = y0; y <= y1; ++y)
      candidates |= near_rough_[std::size_t(y) * std::size_t(words_) + std::size_t(k)];
    candidates &= valid_[std::size_t(v) * std::size_t(words_) + std::size_t(k)];
    while (candidates) {
      const int u = 64 * k + __builtin_ctzll(candidates);
      candidates &= candidates - 1;
      failed[u] = !window_matches(u, v);
    }
  }
}

/// Flood fill of the window from its centre over the links, on one 64-bit mask per row.
bool Dropouts::window_matches(int u, int v) const {
  const int W = width_, H = height_, words = words_, radius = radius_;
  const int x0 = std::max(0, u - radius), x1 = std::min(W - 1, u + radius);
  const int y0 = std::max(0, v - radius), y1 = std::min(H - 1, v + radius);
  const int rows = y1 - y0 + 1, cols = x1 - x0 + 1;
  std::uint64_t valid[64], right[64], down[64], reached[64];
  for (int r = 0; r < rows; ++r) {
    const std::size_t row = std::size_t(y0 + r) * std::size_t(words);
    valid[r] = bits_at(&valid_[row], x0, cols);
    right[r] = bits_at(&right_[row], x0, cols) & ~(std::uint64_t(1) << (cols - 1));  // stay inside
    down[r] = r + 1 < rows ? bits_at(&down_[row], x0, cols) : 0;
    reached[r] = 0;
  }
  // Only valid pixels can be joined: a window with too few of them fails without a search.
  const double needed = config_.min_consistent * rows * cols;
  int valid_count = 0;
  for (int r = 0; r < rows; ++r) valid_count += bit_count(valid[r]);
  if (valid_count < needed) return false;
  reached[v - y0] = std::uint64_t(1) << (u - x0);
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {  // sweep down, then up
      for (int step = 0; step < rows; ++step) {
        const int r = pass == 0 ? step : rows - 1 - step;
        std::uint64_t m = reached[r];
        if (r > 0) m |= reached[r - 1] & down[r - 1];
        if (r + 1 < rows) m |= reached[r + 1] & down[r];
        for (std::uint64_t before = 0; m != before;) {  // along the row
          before = m;
          m |= ((m & right[r]) << 1) | ((m >> 1) & right[r]);
        }
        m &= valid[r];
        if (m != reached[r]) reached[r] = m, changed = true;
      }
    }
  }
  int joined = 0;
  for (int r = 0; r < rows; ++r) joined += bit_count(reached[r]);
  return joined >= needed;
}

}  // namespace kinsim
