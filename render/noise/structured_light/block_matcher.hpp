#pragma once
/// The Kinect's depth engine: each pixel's window of the IR image is correlated with windows
/// of the reference pattern image along the baseline; the best match's shift, refined to
/// sub-pixel, is the disparity (Khoshelham & Elberink 2012; Freedman et al. US 2010/0118123).
/// Neighbouring pixels share most of their window, so they share their error: the spatial
/// correlation of real Kinect depth comes from here.

#include <vector>

#include "render/noise/structured_light/disparity_distortion.hpp"
#include "render/noise/structured_light/speckle_pattern.hpp"
#include "render/sensor/noise_config.hpp"

namespace kinsim {

/// The pattern as the camera recorded it on a plane at the reference depth, with each window's
/// mean and inverse standard deviation (the matcher's per-shift statistics, made once).
struct ReferencePattern {
  int width = 0, height = 0;  ///< of the matching image
  int margin = 0;             ///< extra columns on each side, for shifted windows
  double fb = 0, reference_depth = 0;
  std::vector<float> image, window_mean, window_inv_sd;  ///< height x (width + 2 margin)

  int stride() const { return width + 2 * margin; }
  /// Records the reference for a width x height matching image: the pattern on a plane at
  /// reference_depth, shifted by the device's distortion (indexed by reference column, so
  /// width + 2 margin wide), blurred as the live image is.
  void record(const SpecklePattern& pattern, const DisparityDistortion& distortion, double fb,
              double reference_depth, int width, int height, int margin, int window,
              double blur_sigma_px, int threads);
};

class BlockMatcher {
 public:
  BlockMatcher(MatcherConfig config, double steps_per_px)
      : config_(config), steps_per_px_(steps_per_px) {}

  /// Disparity (px, relative to the reference, on the 1/steps_per_px lattice) of every pixel
  /// of the width x height `ir` image, NaN where the match fails a validity test or the window
  /// leaves the image. `true_disparity` (NaN where no surface) bounds the search: every shift
  /// present in a pixel's window, widened by search_margin_px. Only pixels whose row and column
  /// are multiples of `stride` are matched (a stream narrower than the IR image reads no
  /// others); the rest stay NaN.
  void match(const std::vector<float>& ir, const std::vector<float>& true_disparity,
             const ReferencePattern& reference, int stride, int threads,
             std::vector<float>& disparity) const;

  int half_window() const { return config_.window_px / 2; }

 private:
  struct SearchRange {
    /// per pixel the stream reads, inclusive; lo > hi where nothing is searched
    std::vector<short> lo, hi;
  };
  /// Both at the pixels `stride` reads only.
  void search_ranges(const std::vector<float>& true_disparity, int width, int height, int min_shift,
                     int max_shift, int stride, int threads, SearchRange& range) const;
  void window_statistics(const std::vector<float>& ir, int width, int height, int stride,
                         int threads) const;

  MatcherConfig config_;
  double steps_per_px_;
  mutable SearchRange range_;
  mutable std::vector<float> mean_, inv_sd_;  ///< the live image's windows
  mutable std::vector<float> extent_[2];      ///< search_ranges' per-pixel disparity bounds
};

}  // namespace kinsim
