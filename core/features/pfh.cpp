/// PFHEstimation's computeFeature: for each query point, every pair (i, j), j < i, of its
/// radius neighbourhood in search order goes through pair_features and adds 100 / (n(n−1)/2)
/// to bin b1 + 5·b2 + 25·b3. Pairs that yield no feature still count in that increment.
///
/// Every pair adds the same float, so a bin is a function of its pair count alone
/// (repeated_sum.hpp), counted here through the vectorized pair kernel, each point against all
/// before it. The neighbourhood is first put in PCL's order, which makes each point the first
/// of its pairs as PCL calls computePairFeatures: when PCL's two acos values tie, that point's
/// frame is PCL's.

#include <array>
#include <cstdint>
#include <limits>

#include "common/parallel.hpp"
#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"
#include "core/features/neighbourhood.hpp"
#include "core/features/pair_bins.hpp"
#include "core/features/repeated_sum.hpp"

namespace kinsim::core {

namespace {

constexpr auto kHistogram = detail::PairHistogram::kPfh;
constexpr int kBins = 125;

/// Pair counts per bin. Four tables, taken in turn, so runs of pairs in one bin (a plane) do
/// not wait on each other's increments; the last entry absorbs special codes.
struct PairCounts {
  std::array<std::array<std::uint32_t, kBins + 1>, 4> table{};
  std::uint64_t total(int b) const {
    return std::uint64_t(table[0][b]) + table[1][b] + table[2][b] + table[3][b];
  }
};

/// Counts the pairs (i, j), j < i, of point i.
void count_pairs_of(const detail::Neighbourhood& nb, std::size_t i,
                    std::vector<std::int32_t>& codes, std::vector<std::uint32_t>& special,
                    PairCounts& counts) {
  const detail::PairSource source = nb.source(i);
  const detail::PairTargets targets = nb.targets();
  detail::pair_bin_codes(kHistogram, source, targets, i, /*source_first_in_pcl=*/true,
                         codes.data());
  std::size_t m = 0;
  for (std::size_t j = 0; j < i; ++j) {
    const std::int32_t c = codes[j];
    const bool is_special = detail::is_special(c);
    special[m] = std::uint32_t(j);
    m += is_special;
    ++counts.table[j & 3][is_special ? kBins : c];
  }
  if (m == 0) return;
  detail::settle_special_codes(kHistogram, source, targets, i, special.data(), m, codes.data());
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = special[k];
    std::int32_t c = codes[j];
    if (c == detail::kNeedsExactPath) {
      int bins[3];
      c = detail::exact_pair_bins({nb.x[i], nb.y[i], nb.z[i]}, {nb.nx[i], nb.ny[i], nb.nz[i]},
                                  {nb.x[j], nb.y[j], nb.z[j]}, {nb.nx[j], nb.ny[j], nb.nz[j]},
                                  detail::subdivisions(kHistogram), bins)
              ? detail::plain_code(kHistogram, bins)
              : detail::kNoFeature;
    }
    if (c >= 0) ++counts.table[0][c];
  }
}

void point_pfh(const detail::Neighbourhood& nb, std::vector<std::int32_t>& codes,
               std::vector<std::uint32_t>& special, PfhSignature& h) {
  h.fill(0.0f);
  const std::size_t n = nb.size();
  if (n < 2) return;
  codes.resize(n);
  special.resize(n);
  PairCounts counts;
  for (std::size_t i = 1; i < n; ++i) count_pairs_of(nb, i, codes, special, counts);
  /// PCL divides in size_t before converting, as here.
  detail::RepeatedSums sums(100.0f / static_cast<float>(n * (n - 1) / 2));
  for (int b = 0; b < kBins; ++b) h[b] = sums(counts.total(b));
}

}  // namespace

std::vector<PfhSignature> compute_pfh(const DescriptorInput& in, const std::vector<int>& indices,
                                      float radius, int threads) {
  detail::check_query_indices(indices, in.points.size());
  const detail::NeighbourhoodFinder finder(in);
  std::vector<PfhSignature> out(indices.size());
  parallel_for_chunks(indices.size(), threads, 1, [&](std::size_t b, std::size_t e) {
    detail::Neighbourhood nb;
    std::vector<std::int32_t> codes;
    std::vector<std::uint32_t> special;
    for (std::size_t k = b; k < e; ++k) {
      const int q = indices[k];
      if (in.points[q].allFinite()) finder.find(std::size_t(q), radius, nb);
      if (!in.points[q].allFinite() || nb.size() == 0) {
        out[k].fill(std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      detail::NeighbourhoodFinder::sort_pcl_order(nb);
      finder.gather_geometry(nb);
      point_pfh(nb, codes, special, out[k]);
    }
  });
  return out;
}

}  // namespace kinsim::core
