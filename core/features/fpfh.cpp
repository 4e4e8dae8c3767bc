/// FPFHEstimation's computeFeature: an SPFH (pairs of a point with each of its neighbours, 11
/// bins per angle feature, 100 / (k − 1) per pair) once for every point in the union of the
/// query neighbourhoods, then per query the SPFHs of its neighbours weighted by 1 / squared
/// distance, summed in search order, each block rescaled to sum to 100.

#include <algorithm>
#include <atomic>
#include <limits>
#include <memory>

#include "common/parallel.hpp"
#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"

namespace kinsim::core {

namespace {

constexpr int kBins = 11;

void point_spfh(const DescriptorInput& in, int p, const std::vector<int>& nb, float* h) {
  std::fill(h, h + 3 * kBins, 0.0f);
  const float incr = 100.0f / static_cast<float>(nb.size() - 1);
  for (const int q : nb) {
    if (q == p) continue;
    float f1, f2, f3, f4;
    if (!pair_features(in.points[p], in.normals[p], in.points[q], in.normals[q], f1, f2, f3, f4))
      continue;
    h[detail::angle_bin(f1, kBins)] += incr;
    h[kBins + detail::cosine_bin(f2, kBins)] += incr;
    h[2 * kBins + detail::cosine_bin(f3, kBins)] += incr;
  }
}

/// PCL's weightPointSPFHSignature: float products, float bins, double block sums.
void weight_spfh(const std::vector<float>& spfh, const std::vector<int>& row,
                 const std::vector<int>& nb, const std::vector<float>& d2, FpfhSignature& h) {
  h.fill(0.0f);
  double sum[3] = {0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < nb.size(); ++k) {
    if (d2[k] == 0) continue;
    const float weight = 1.0f / d2[k];
    const float* s = &spfh[std::size_t(row[nb[k]]) * 3 * kBins];
    for (int b = 0; b < 3 * kBins; ++b) {
      const float v = s[b] * weight;
      sum[b / kBins] += v;
      h[b] += v;
    }
  }
  for (int f = 0; f < 3; ++f) {
    const double scale = sum[f] != 0 ? 100.0 / sum[f] : 0.0;
    for (int b = f * kBins; b < (f + 1) * kBins; ++b) h[b] = static_cast<float>(h[b] * scale);
  }
}

}  // namespace

std::vector<FpfhSignature> compute_fpfh(const DescriptorInput& in, const std::vector<int>& indices,
                                        float radius, int threads) {
  detail::check_query_indices(indices, in.points.size());
  const std::size_t n = in.points.size();

  /// The union of the neighbourhoods; a flag per point set by any task (the same value, so the
  /// result is independent of the order tasks run in).
  std::unique_ptr<std::atomic<bool>[]> needed(new std::atomic<bool>[n]());
  parallel_for_chunks(indices.size(), threads, 1, [&](std::size_t b, std::size_t e) {
    std::vector<int> nb;
    std::vector<float> d2;
    for (std::size_t k = b; k < e; ++k) {
      if (!in.points[indices[k]].allFinite()) continue;
      in.search.radius_search(std::size_t(indices[k]), radius, nb, d2);
      for (const int q : nb) needed[q].store(true, std::memory_order_relaxed);
    }
  });
  std::vector<int> row(n, -1), rows;
  for (std::size_t i = 0; i < n; ++i)
    if (needed[i].load(std::memory_order_relaxed)) {
      row[i] = int(rows.size());
      rows.push_back(int(i));
    }

  std::vector<float> spfh(rows.size() * 3 * kBins);
  parallel_for_chunks(rows.size(), threads, 16, [&](std::size_t b, std::size_t e) {
    std::vector<int> nb;
    std::vector<float> d2;
    for (std::size_t r = b; r < e; ++r) {
      in.search.radius_search(std::size_t(rows[r]), radius, nb, d2);
      point_spfh(in, rows[r], nb, &spfh[r * 3 * kBins]);
    }
  });

  std::vector<FpfhSignature> out(indices.size());
  parallel_for_chunks(indices.size(), threads, 1, [&](std::size_t b, std::size_t e) {
    std::vector<int> nb;
    std::vector<float> d2;
    for (std::size_t k = b; k < e; ++k) {
      const int q = indices[k];
      if (in.points[q].allFinite()) in.search.radius_search(std::size_t(q), radius, nb, d2);
      if (!in.points[q].allFinite() || nb.empty()) {
        out[k].fill(std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      weight_spfh(spfh, row, nb, d2, out[k]);
    }
  });
  return out;
}

}  // namespace kinsim::core
