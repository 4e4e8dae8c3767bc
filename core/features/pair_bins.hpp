#pragma once
/// The histogram bins of PCL's pair features for one source point against many targets at
/// once: the hot loop of PFH and FPFH. Structure-of-arrays input, branch-free lanes, so the
/// compiler vectorizes it (common/simd.hpp), and every lane computes pair_features' float
/// expressions in PCL's order, so f2, f3 and the atan2 arguments are PCL's bits. Only the
/// library calls and PCL's double bin arithmetic are replaced: acos (used to compare two
/// angles) by comparing the cosines, atan2 (used only through its bin) by a polynomial, the
/// bins by float arithmetic. Where any of these could decide differently from PCL (a near tie,
/// a value near a bin edge, a NaN) the pair gets a special code, and settle_special_codes or the
/// exact scalar path decides it.

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace kinsim::core::detail {

/// A point with its normal, the source of a pair.
struct PairSource {
  float x, y, z, nx, ny, nz;
};

/// Targets as parallel arrays.
struct PairTargets {
  const float *x, *y, *z, *nx, *ny, *nz;
};

/// Which histogram the codes index:
/// - PFH: 5 bins per feature, code b1 + 5·b2 + 25·b3 (one of 125 bins);
/// - FPFH: 11 bins per feature, code b1 | (11 + b2) << 8 | (22 + b3) << 16 (three of 33 bins).
enum class PairHistogram { kPfh, kFpfh };

inline constexpr int subdivisions(PairHistogram h) {
  return h == PairHistogram::kPfh ? 5 : 11;
}

/// The code of PCL's bins b[0..2].
inline std::int32_t plain_code(PairHistogram h, const int b[3]) {
  return h == PairHistogram::kPfh ? b[0] + 5 * b[1] + 25 * b[2]
                                  : b[0] | (11 + b[1]) << 8 | (22 + b[2]) << 16;
}

inline constexpr std::int32_t kNoFeature = -1;       ///< pair_features returns false
inline constexpr std::int32_t kNeedsExactPath = -2;  ///< run exact_pair_bins on this pair

/// Plain codes are below 2^24; kNoFeature, kNeedsExactPath and the codes settle_special_codes
/// resolves are not.
inline bool is_special(std::int32_t code) {
  return std::uint32_t(code) >= (1u << 24);
}

/// codes[j] for the pair (source, target j), j < count, with PCL's bins (b1 = ⌊nr·(f1 + π)/(2π)⌋,
/// b2,3 = ⌊nr·(f + 1)/2⌋, clamped), or a special code.
/// `source_first_in_pcl`: PCL calls computePairFeatures with the source first (SPFH), so a tie
/// of its acos values keeps the source's frame; otherwise (PFH) a tie is special, and the caller
/// knows PCL's order for the exact path.
void pair_bin_codes(PairHistogram histogram, const PairSource& source, const PairTargets& targets,
                    std::size_t count, bool source_first_in_pcl, std::int32_t* codes);

/// Turns the special codes codes[which[k]], k < count, from pair_bin_codes over the
/// `target_count` targets into plain codes, kNoFeature or kNeedsExactPath. A pair whose frame
/// PCL might choose either way has PCL's bins when both frames give the same: the common case
/// of a near-planar pair, whose features are near 0 either way.
void settle_special_codes(PairHistogram histogram, const PairSource& source,
                          const PairTargets& targets, std::size_t target_count,
                          const std::uint32_t* which, std::size_t count, std::int32_t* codes);

/// The scalar path: pair_features and PCL's bin formulas; false when the pair has no feature.
bool exact_pair_bins(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1,
                     const Eigen::Vector3f& p2, const Eigen::Vector3f& n2, int subdivisions,
                     int bins[3]);

/// What PFH and SPFH do with one source's codes[0..count) from pair_bin_codes: every pair is
/// counted by `add(table, code)` into table j & 3 (four count tables taken in turn, so runs of
/// pairs in one bin do not wait on each other's increments), a special pair as `special_slot`
/// and listed in `special`; then the special pairs are settled (settle_special_codes, then the
/// exact path) and each that has a feature is counted again, into table 0, by its code.
template <class Add>
void count_pair_codes(PairHistogram histogram, const PairSource& source, const PairTargets& targets,
                      std::size_t count, std::int32_t* codes, std::uint32_t* special,
                      std::int32_t special_slot, Add add) {
  std::size_t m = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const std::int32_t c = codes[j];
    const bool is_special_code = is_special(c);
    special[m] = std::uint32_t(j);
    m += is_special_code;
    add(j & 3, is_special_code ? special_slot : c);
  }
  if (m == 0) return;
  settle_special_codes(histogram, source, targets, count, special, m, codes);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = special[k];
    std::int32_t c = codes[j];
    if (c == kNeedsExactPath) {
      int bins[3];
      c = exact_pair_bins({source.x, source.y, source.z}, {source.nx, source.ny, source.nz},
                          {targets.x[j], targets.y[j], targets.z[j]},
                          {targets.nx[j], targets.ny[j], targets.nz[j]}, subdivisions(histogram),
                          bins)
              ? plain_code(histogram, bins)
              : kNoFeature;
    }
    if (c >= 0) add(0, c);
  }
}

}  // namespace kinsim::core::detail
