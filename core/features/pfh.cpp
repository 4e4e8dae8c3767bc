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

#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"
#include "core/features/neighbourhood.hpp"
#include "core/features/pair_bins.hpp"
#include "core/features/repeated_sum.hpp"

namespace kinsim::core {

namespace {

constexpr auto kHistogram = detail::PairHistogram::kPfh;
constexpr int kBins = 125;

/// Pair counts per bin in four tables (count_pair_codes); the last entry absorbs special codes.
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
  detail::count_pair_codes(kHistogram, source, targets, i, codes.data(), special.data(), kBins,
                           [&counts](std::size_t t, std::int32_t c) { ++counts.table[t][c]; });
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
                                      float radius, int threads,
                                      const DescriptorProgress& progress) {
  detail::check_query_indices(indices, in.points.size());
  const detail::NeighbourhoodFinder finder(in);
  std::vector<PfhSignature> out(indices.size());
  struct Scratch {
    std::vector<std::int32_t> codes;
    std::vector<std::uint32_t> special;
  };
  detail::ProgressCounter done(progress, indices.size());
  detail::describe_queries<Scratch>(in, finder, indices, radius, threads, 1, out, done,
                                    [&](std::size_t k, detail::Neighbourhood& nb, Scratch& s) {
                                      finder.gather_geometry(nb);
                                      point_pfh(nb, s.codes, s.special, out[k]);
                                    });
  done.finish();
  return out;
}

}  // namespace kinsim::core
