#include "render/noise/structured_light/block_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/parallel.hpp"
#include "common/simd.hpp"
#include "render/noise/structured_light/ir_image.hpp"

namespace kinsim {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kTileRows = 16, kTileColumns = 64;

/// sums[x] = in[x] + ... + in[x + length - 1] for x < count - length + 1, built from runs of
/// 1, 2, 4, ... entries (each from two of the last): a few vectorized adds per entry for any
/// length, each sum in a fixed order. `runs` and `sums` hold `count` entries each.
[[gnu::always_inline]] inline void window_sums(const float* __restrict in, int count, int length,
                                               float* __restrict runs, float* __restrict sums) {
  const auto n = std::size_t(count);
  for (std::size_t x = 0; x < n; ++x) sums[x] = 0.f, runs[x] = in[x];  // runs of 1
  int covered = 0;  // entries of the window already in sums
  for (int run = 1; run <= length; run *= 2) {
    if (length & run) {  // this power of two is in the length: add the run after `covered`
      for (std::size_t x = 0; x + std::size_t(covered + run) <= n; ++x)
        sums[x] += runs[x + std::size_t(covered)];
      covered += run;
    }
    if (run * 2 > length) break;
    for (std::size_t x = 0; x + std::size_t(run) < n; ++x) runs[x] += runs[x + std::size_t(run)];
  }
}

/// Mean and inverse standard deviation of the (2h+1)^2 windows of a width x height image that
/// lie inside it, at the pixels whose row and column are multiples of `stride` (the others are
/// not written); 0 inverse deviation where the window's deviation is below min_sd (no texture
/// to match).
void window_moments(const std::vector<float>& image, int width, int height, int h, double min_sd,
                    int stride, int threads, std::vector<float>& mean, std::vector<float>& inv_sd) {
  const auto W = std::size_t(width);
  mean.resize(image.size());
  inv_sd.resize(image.size());
  const float inv_n = 1.f / float((2 * h + 1) * (2 * h + 1));
  const float min_var = float(min_sd * min_sd);
  const int first = (h + stride - 1) / stride * stride;  // the first row and column read
  const int rows = height - h > first ? (height - h - 1 - first) / stride + 1 : 0;
  parallel_for(std::size_t(rows), threads, [&](std::size_t k) {
    const std::size_t v = std::size_t(first) + k * std::size_t(stride);
    thread_local std::vector<float> s1, s2, runs, a, b;
    s1.assign(W, 0.f), s2.assign(W, 0.f);
    for (int j = -h; j <= h; ++j) {
      const float* row = image.data() + (v + std::size_t(j)) * W;
      for (std::size_t u = 0; u < W; ++u) s1[u] += row[u], s2[u] += row[u] * row[u];
    }
    runs.resize(W), a.resize(W), b.resize(W);
    window_sums(s1.data(), width, 2 * h + 1, runs.data(), a.data());
    window_sums(s2.data(), width, 2 * h + 1, runs.data(), b.data());
    for (int u = first; u < width - h; u += stride) {
      const float m = a[std::size_t(u - h)] * inv_n;
      const float var = b[std::size_t(u - h)] * inv_n - m * m;
      mean[v * W + std::size_t(u)] = m;
      inv_sd[v * W + std::size_t(u)] = var > min_var ? 1.f / std::sqrt(var) : 0.f;
    }
  });
}

/// Sliding minimum of lo and maximum of hi over 2h+1 entries of a row (clamped at its ends):
/// the row padded with neutral values, then runs of 1, 2, 4, ... entries as in window_sums.
void row_min_max(const float* lo, const float* hi, int count, int h, float* lo_out, float* hi_out) {
  thread_local std::vector<float> a, b;
  const float inf = std::numeric_limits<float>::infinity();
  const auto n = std::size_t(count + 2 * h);
  a.assign(n, inf), b.assign(n, -inf);
  std::copy(lo, lo + count, a.begin() + h), std::copy(hi, hi + count, b.begin() + h);
  const int length = 2 * h + 1;
  std::fill(lo_out, lo_out + count, inf), std::fill(hi_out, hi_out + count, -inf);
  int covered = 0;
  for (int run = 1; run <= length; run *= 2) {
    if (length & run) {
      for (int x = 0; x < count; ++x) {
        lo_out[x] = std::min(lo_out[x], a[std::size_t(x + covered)]);
        hi_out[x] = std::max(hi_out[x], b[std::size_t(x + covered)]);
      }
      covered += run;
    }
    if (run * 2 > length) break;
    for (std::size_t x = 0; x + std::size_t(run) < n; ++x) {
      a[x] = std::min(a[x], a[x + std::size_t(run)]);
      b[x] = std::max(b[x], b[x + std::size_t(run)]);
    }
  }
}

/// Sub-pixel position of a correlation peak from its scores one shift before and after. The
/// correlation of a pattern of Gaussian dots with itself is a Gaussian of the shift, so a
/// parabola through the scores' logarithms finds its peak without the pull towards whole
/// pixels a parabola through the scores themselves has; where a neighbour's score is not
/// positive, the plain parabola.
float peak_offset(float before, float peak, float after) {
  float offset = 0.f;
  if (before > 0.f && after > 0.f) {
    const float lb = std::log(before), lp = std::log(peak), la = std::log(after);
    const float curvature = lb - 2.f * lp + la;
    if (curvature < 0.f) offset = 0.5f * (lb - la) / curvature;
  } else {
    const float curvature = before - 2.f * peak + after;
    if (curvature < 0.f) offset = 0.5f * (before - after) / curvature;
  }
  return std::clamp(offset, -0.5f, 0.5f);
}

}  // namespace

void ReferencePattern::record(const SpecklePattern& pattern, const DisparityDistortion& distortion,
                              double fb_, double reference_depth_, int width_, int height_,
                              int margin_, int window, double blur_sigma_px, int threads) {
  width = width_, height = height_, margin = margin_;
  fb = fb_, reference_depth = reference_depth_;
  const int S = stride();
  image.assign(std::size_t(S) * std::size_t(height), 0.f);
  const float shift = float(fb / reference_depth);
  // Reference column c (image column c - margin) shows projector column c - margin - f b / z_ref,
  // moved by the device's distortion: a match against it reads the distortion as disparity.
  parallel_for(std::size_t(height), threads, [&](std::size_t v) {
    for (int c = 0; c < S; ++c) {
      const int u = c - margin;
      image[v * std::size_t(S) + std::size_t(c)] =
          pattern.at(float(u) - shift + distortion.at(c, int(v)), int(v));
    }
  });
  gaussian_blur(image, S, height, blur_sigma_px, threads);
  window_moments(image, S, height, window / 2, 1e-6, 1, threads, window_mean, window_inv_sd);
}

void BlockMatcher::window_statistics(const std::vector<float>& ir, int width, int height,
                                     int stride, int threads) const {
  window_moments(ir, width, height, half_window(), config_.min_contrast, stride, threads, mean_,
                 inv_sd_);
}

void BlockMatcher::search_ranges(const std::vector<float>& true_disparity, int width, int height,
                                 int min_shift, int max_shift, int stride, int threads,
                                 SearchRange& range) const {
  const auto W = std::size_t(width), N = W * std::size_t(height);
  const int h = half_window();
  constexpr float inf = std::numeric_limits<float>::infinity();
  // Frame-sized scratch, kept between frames.
  std::vector<float>&lo = extent_[0], &hi = extent_[1];
  for (std::vector<float>* e : {&lo, &hi}) e->resize(N);
  parallel_for(std::size_t(height), threads, [&](std::size_t v) {
    for (std::size_t i = v * W; i < (v + 1) * W; ++i) {
      const float d = true_disparity[i];
      lo[i] = std::isfinite(d) ? d : inf;
      hi[i] = std::isfinite(d) ? d : -inf;
    }
  });
  range.lo.resize(N);
  range.hi.resize(N);
  const int K = config_.search_margin_px;
  // Each read row's window extremes: down the columns (a row at a time, so the loops run
  // along memory), then along the row; minima and maxima are exact in any order.
  const int rows = (height + stride - 1) / stride;
  parallel_for(std::size_t(rows), threads, [&](std::size_t k) {
    const int v = int(k) * stride;
    thread_local std::vector<float> column_lo, column_hi, row_lo, row_hi;
    column_lo.assign(W, inf), column_hi.assign(W, -inf);
    row_lo.resize(W), row_hi.resize(W);
    for (int j = std::max(0, v - h); j <= std::min(height - 1, v + h); ++j) {
      const float* in_lo = &lo[std::size_t(j) * W];
      const float* in_hi = &hi[std::size_t(j) * W];
      for (std::size_t u = 0; u < W; ++u)
        column_lo[u] = std::min(column_lo[u], in_lo[u]),
        column_hi[u] = std::max(column_hi[u], in_hi[u]);
    }
    row_min_max(column_lo.data(), column_hi.data(), width, h, row_lo.data(), row_hi.data());
    const std::size_t row = std::size_t(v) * W;
    for (std::size_t u = 0; u < W; u += std::size_t(stride)) {
      const bool some = row_lo[u] <= row_hi[u];  // a surface in the window
      range.lo[row + u] = some ? short(std::max(min_shift, int(std::floor(row_lo[u])) - K)) : 1;
      range.hi[row + u] = some ? short(std::min(max_shift, int(std::ceil(row_hi[u])) + K)) : 0;
    }
  });
}

namespace {

/// One tile of the matcher's work: up to kTileRows x kTileColumns pixels whose windows lie in
/// the image, with what matching them reads. Its scores live in thread-local scratch.
struct MatchTile {
  const std::vector<float>& ir;
  const ReferencePattern& reference;
  const std::vector<short>& lo;      ///< per pixel, the first shift searched
  const std::vector<short>& hi;      ///< per pixel, the last (lo > hi: none)
  const std::vector<float>& mean;    ///< the live image's window means
  const std::vector<float>& inv_sd;  ///< the live image's window inverse deviations
  int W, h, stride;
  int u0, v0, tw, th, ew;  ///< first column and row, width, height; ew with the margins
  int tile_lo = 0, tile_hi = 0, shifts = 0, pixels = 0;

  std::size_t pixel(int r, int x) const {
    return std::size_t(v0 + r) * std::size_t(W) + std::size_t(u0 + x);
  }
  /// Calls f(r, x, p) for each pixel p = pixel(r, x) the stream reads (every stride-th row and
  /// column) that has a search range and texture to match.
  template <typename F>
  void for_each_searched(F&& f) const {
    const int r0 = (stride - v0 % stride) % stride, x0 = (stride - u0 % stride) % stride;
    for (int r = r0; r < th; r += stride)
      for (int x = x0; x < tw; x += stride) {
        const std::size_t p = pixel(r, x);
        if (!(lo[p] > hi[p] || inv_sd[p] == 0.f)) f(r, x, p);
      }
  }

  /// The shifts any pixel of the tile searches; false when none is.
  bool find_span() {
    tile_lo = reference.margin + 1, tile_hi = -reference.margin - 1;
    for_each_searched([&](int, int, std::size_t p) {
      tile_lo = std::min(tile_lo, int(lo[p]));
      tile_hi = std::max(tile_hi, int(hi[p]));
    });
    shifts = tile_hi - tile_lo + 1, pixels = tw * th;
    return tile_lo <= tile_hi;
  }

  /// Which shifts some pixel's range holds.
  void mark_wanted(std::vector<char>& wanted) const {
    wanted.assign(std::size_t(shifts), 0);
    for_each_searched([&](int, int, std::size_t p) {
      for (int d = lo[p]; d <= hi[p]; ++d) wanted[std::size_t(d - tile_lo)] = 1;
    });
  }

  /// Step 1: correlation of every pixel's window at shift `d`: products of the live and the
  /// shifted reference image, summed over the window's rows, then its columns; into row
  /// d - tile_lo of `score`. The matcher's hot loops, so compiled for AVX-512, AVX2 and the
  /// baseline (common/simd.hpp), every clone giving the same bits.
  KINSIM_SIMD_CLONES void correlate(int d, float inv_n, std::vector<float>& product,
                                    std::vector<float>& column, std::vector<float>& runs,
                                    std::vector<float>& sums, float* score) const {
    const std::size_t S = std::size_t(reference.stride());
    for (int r = 0; r < th + 2 * h; ++r) {
      const std::size_t v = std::size_t(v0 - h + r);
      const float* live = ir.data() + v * std::size_t(W) + std::size_t(u0 - h);
      const float* ref =
          reference.image.data() + v * S + std::size_t(u0 - h + d + reference.margin);
      float* out = product.data() + std::size_t(r) * std::size_t(ew);
      for (int c = 0; c < ew; ++c) out[c] = live[c] * ref[c];
    }
    float* sc = score + std::size_t(d - tile_lo) * std::size_t(pixels);
    for (int r = 0; r < th; ++r) {
      // The window's column sums slide down a row: add the row entering, drop the one left.
      if (r == 0) {
        std::fill(column.begin(), column.begin() + ew, 0.f);
        for (int k = 0; k <= 2 * h; ++k) {
          const float* in = product.data() + std::size_t(k) * std::size_t(ew);
          for (int c = 0; c < ew; ++c) column[std::size_t(c)] += in[c];
        }
      } else {
        const float* enter = product.data() + std::size_t(r + 2 * h) * std::size_t(ew);
        const float* leave = product.data() + std::size_t(r - 1) * std::size_t(ew);
        for (int c = 0; c < ew; ++c) column[std::size_t(c)] += enter[c] - leave[c];
      }
      if ((v0 + r) % stride != 0) continue;  // a row the stream does not read
      window_sums(column.data(), ew, 2 * h + 1, runs.data(), sums.data());
      const std::size_t v = std::size_t(v0 + r);
      const float* m = mean.data() + v * std::size_t(W) + std::size_t(u0);
      const float* sd = inv_sd.data() + v * std::size_t(W) + std::size_t(u0);
      const std::size_t q0 = v * S + std::size_t(u0 + d + reference.margin);
      const float* ref_mean = reference.window_mean.data() + q0;
      const float* ref_inv_sd = reference.window_inv_sd.data() + q0;
      auto score_at = [&](int x) {
        sc[r * tw + x] =
            (sums[std::size_t(x)] * inv_n - m[x] * ref_mean[x]) * sd[x] * ref_inv_sd[x];
      };
      if (stride == 1) {
        for (int x = 0; x < tw; ++x) score_at(x);
      } else {
        for (int x = (stride - u0 % stride) % stride; x < tw; x += stride) score_at(x);
      }
    }
  }

  /// Step 2: each pixel's best shift, its validity, its sub-pixel refinement, into
  /// `disparity` (on the 1/steps lattice).
  void pick(const std::vector<float>& score, const MatcherConfig& config, float steps,
            std::vector<float>& disparity) const {
    for_each_searched([&](int r, int x, std::size_t p) {
      const int first = lo[p], last = hi[p];
      auto at = [&](int d) {
        return score[std::size_t(d - tile_lo) * std::size_t(pixels) + std::size_t(r * tw + x)];
      };
      int best = first;
      for (int d = first + 1; d <= last; ++d)
        if (at(d) > at(best)) best = d;
      const float peak = at(best);
      // A peak at the end of the search is no peak: the true one may lie beyond.
      if (best == first || best == last || peak < float(config.min_score)) return;
      float second = -2.f;
      for (int d = first; d <= last; ++d)
        if (std::abs(d - best) > 1) second = std::max(second, at(d));
      if (second >= float(config.uniqueness) * peak) return;
      const float offset = peak_offset(at(best - 1), peak, at(best + 1));
      disparity[p] = std::nearbyint((float(best) + offset) * steps) / steps;
    });
  }
};

}  // namespace

void BlockMatcher::match(const std::vector<float>& ir, const std::vector<float>& true_disparity,
                         const ReferencePattern& reference, int stride, int threads,
                         std::vector<float>& disparity) const {
  const int W = reference.width, H = reference.height, h = half_window();
  disparity.assign(ir.size(), kNaN);
  if (W <= 2 * h || H <= 2 * h) return;
  window_statistics(ir, W, H, stride, threads);
  search_ranges(true_disparity, W, H, -reference.margin, reference.margin, stride, threads, range_);
  const int tiles_x = (W - 2 * h + kTileColumns - 1) / kTileColumns;
  const int tiles_y = (H - 2 * h + kTileRows - 1) / kTileRows;
  const float inv_n = 1.f / float((2 * h + 1) * (2 * h + 1));
  const float steps = float(steps_per_px_);
  parallel_for(std::size_t(tiles_x) * std::size_t(tiles_y), threads, [&](std::size_t t) {
    const int u0 = h + int(t % std::size_t(tiles_x)) * kTileColumns;
    const int v0 = h + int(t / std::size_t(tiles_x)) * kTileRows;
    const int tw = std::min(kTileColumns, W - h - u0), th = std::min(kTileRows, H - h - v0);
    MatchTile tile{ir, reference, range_.lo, range_.hi, mean_, inv_sd_, W,
                   h,  stride,    u0,        v0,        tw,    th,      tw + 2 * h};
    if (!tile.find_span()) return;
    thread_local std::vector<float> product, column, score, runs, sums;
    thread_local std::vector<char> wanted;
    // Scratch that only grows: a vector grown again after shrinking zero-fills the difference.
    auto at_least = [](std::vector<float>& v, std::size_t n) {
      if (v.size() < n) v.resize(n);
    };
    at_least(product, std::size_t(th + 2 * h) * std::size_t(tile.ew));
    at_least(column, std::size_t(tile.ew)), at_least(runs, column.size());
    at_least(sums, column.size());
    // Every score a pixel reads is written below (its whole search range is wanted).
    at_least(score, std::size_t(tile.shifts) * std::size_t(tile.pixels));
    tile.mark_wanted(wanted);
    for (int d = tile.tile_lo; d <= tile.tile_hi; ++d)
      if (wanted[std::size_t(d - tile.tile_lo)])
        tile.correlate(d, inv_n, product, column, runs, sums, score.data());
    tile.pick(score, config_, steps, disparity);
  });
}

}  // namespace kinsim
