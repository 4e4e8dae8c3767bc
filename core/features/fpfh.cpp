/// FPFHEstimation's computeFeature: an SPFH (pairs of a point with each of its neighbours, 11
/// bins per angle feature, 100 / (k − 1) per pair) once for every point in the union of the
/// query neighbourhoods, then per query the SPFHs of its neighbours weighted by 1 / squared
/// distance, summed in PCL's search order, each block rescaled to sum to 100.
///
/// An SPFH bin is a function of its pair count (repeated_sum.hpp), so SPFHs take their
/// neighbours in window order through the vectorized pair kernel. The weighted sum is not: its
/// float additions round differently in another order, so each query's neighbours are sorted
/// as PCL's radius search returns them first.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>

#include "common/huge_pages.hpp"
#include "common/parallel.hpp"
#include "common/simd.hpp"
#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"
#include "core/features/neighbourhood.hpp"
#include "core/features/pair_bins.hpp"
#include "core/features/repeated_sum.hpp"

namespace kinsim::core {

namespace {

constexpr auto kHistogram = detail::PairHistogram::kFpfh;
constexpr int kBins = 11;
constexpr int kSignature = 3 * kBins;

/// SPFH of point p with normal np over its neighbourhood (PCL's computePointSPFHSignature):
/// pairs (p, q) with p as the source, as PCL calls computePairFeatures. The pair of p with
/// itself (and with any point at its position) has f4 = 0 and no feature, as PCL's skip gives.
void point_spfh(const Eigen::Vector3f& p, const Eigen::Vector3f& np,
                const detail::Neighbourhood& nb, std::vector<std::int32_t>& codes,
                std::vector<std::uint32_t>& special, detail::RepeatedSums& sums, float* h) {
  const std::size_t k = nb.geometry_size;
  codes.resize(k);
  special.resize(k);
  const detail::PairSource source{p.x(), p.y(), p.z(), np.x(), np.y(), np.z()};
  const detail::PairTargets targets = nb.targets();
  detail::pair_bin_codes(kHistogram, source, targets, k, /*source_first_in_pcl=*/true,
                         codes.data());
  /// A code's three bytes index the 33 bins; special codes count into entry 33, in four count
  /// tables (count_pair_codes).
  constexpr std::int32_t kSpecialBins = kSignature | kSignature << 8 | kSignature << 16;
  std::array<std::array<std::uint32_t, kSignature + 1>, 4> counts{};
  detail::count_pair_codes(kHistogram, source, targets, k, codes.data(), special.data(),
                           kSpecialBins, [&counts](std::size_t table, std::int32_t c) {
                             std::uint32_t* t = counts[table].data();
                             ++t[c & 255], ++t[(c >> 8) & 255], ++t[c >> 16];
                           });
  sums.reset(100.0f / static_cast<float>(k - 1));
  for (int b = 0; b < kSignature; ++b)
    h[b] = sums(std::uint64_t(counts[0][b]) + counts[1][b] + counts[2][b] + counts[3][b]);
}

/// PCL's weightPointSPFHSignature over neighbours in PCL's order: float products and float
/// bins in that order; the block sums in double (PCL adds them bin after bin, here per bin and
/// then the bins: the same to double rounding, far below the float result's).
KINSIM_SIMD_CLONES
void weight_spfh(const float* __restrict spfh, const int* __restrict rows,
                 const float* __restrict d2, std::size_t count, float* __restrict out) {
  float h[kSignature] = {};
  double sum[kSignature] = {};
  for (std::size_t k = 0; k < count; ++k) {
    if (d2[k] == 0) continue;
    const float weight = 1.0f / d2[k];
    const float* s = spfh + std::size_t(rows[k]) * kSignature;
    for (int b = 0; b < kSignature; ++b) {
      const float v = s[b] * weight;
      h[b] += v;
      sum[b] += v;
    }
  }
  for (int f = 0; f < 3; ++f) {
    double block = 0.0;
    for (int b = f * kBins; b < (f + 1) * kBins; ++b) block += sum[b];
    const double scale = block != 0 ? 100.0 / block : 0.0;
    for (int b = f * kBins; b < (f + 1) * kBins; ++b) out[b] = static_cast<float>(h[b] * scale);
  }
}

bool is_every_point(const std::vector<int>& indices, std::size_t n) {
  if (indices.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (indices[i] != int(i)) return false;
  return true;
}

}  // namespace

std::vector<FpfhSignature> compute_fpfh(const DescriptorInput& in, const std::vector<int>& indices,
                                        float radius, int threads,
                                        const DescriptorProgress& progress) {
  detail::check_query_indices(indices, in.points.size());
  const std::size_t n = in.points.size();
  const detail::NeighbourhoodFinder finder(in);

  /// The points that need an SPFH: the union of the neighbourhoods (every valid point when
  /// every point is a query), a flag per point set by any task (the same value, so the result
  /// does not depend on the order tasks run in).
  std::vector<int> row(n, -1), rows;
  /// Every point a query: the SPFHs are stored by point index, so a neighbour's index is its
  /// row (no lookup per neighbour); otherwise in the order of `rows`.
  const bool by_point = is_every_point(indices, n);
  if (by_point) {
    for (std::size_t i = 0; i < n; ++i)
      if (in.points[i].allFinite()) row[i] = int(rows.size()), rows.push_back(int(i));
  } else {
    std::unique_ptr<std::atomic<bool>[]> needed(new std::atomic<bool>[n]());
    parallel_for_chunks(indices.size(), threads, 1, [&](std::size_t b, std::size_t e) {
      detail::Neighbourhood nb;
      for (std::size_t k = b; k < e; ++k) {
        if (!in.points[indices[k]].allFinite()) continue;
        finder.find(std::size_t(indices[k]), radius, nb);
        for (const int q : nb.index) needed[q].store(true, std::memory_order_relaxed);
      }
    });
    for (std::size_t i = 0; i < n; ++i)
      if (needed[i].load(std::memory_order_relaxed))
        row[i] = int(rows.size()), rows.push_back(int(i));
  }

  std::vector<float> spfh = huge_page_vector<float>((by_point ? n : rows.size()) * kSignature);
  detail::ProgressCounter done(progress, rows.size() + indices.size());
  parallel_for_chunks(rows.size(), threads, 64, [&](std::size_t b, std::size_t e) {
    detail::Neighbourhood nb;
    std::vector<std::int32_t> codes;
    std::vector<std::uint32_t> special;
    detail::RepeatedSums sums;
    for (std::size_t r = b; r < e; ++r) {
      const std::size_t p = std::size_t(rows[r]);
      finder.find_geometry(p, radius, nb);
      point_spfh(in.points[p], in.normals[p], nb, codes, special, sums,
                 &spfh[(by_point ? p : r) * kSignature]);
    }
    done.add(e - b);
  });

  std::vector<FpfhSignature> out = huge_page_vector<FpfhSignature>(indices.size());
  detail::describe_queries<std::vector<int>>(
      in, finder, indices, radius, threads, 64, out, done,
      [&](std::size_t k, const detail::Neighbourhood& nb, std::vector<int>& scratch) {
        const std::size_t m = nb.size();
        const int* nb_rows = nb.index.data();
        if (!by_point) {
          if (scratch.size() < m) scratch.resize(m);
          for (std::size_t j = 0; j < m; ++j) scratch[j] = row[nb.index[j]];
          nb_rows = scratch.data();
        }
        weight_spfh(spfh.data(), nb_rows, nb.sqr_distance.data(), m, out[k].data());
      });
  done.finish();
  return out;
}

}  // namespace kinsim::core
