/// PFHEstimation's computeFeature: for each query point, every pair (i, j), j < i, of its
/// radius neighbourhood in search order goes through pair_features and adds 100 / (n(n−1)/2)
/// to bin b1 + 5·b2 + 25·b3. Pairs that yield no feature still count in that increment.

#include <limits>

#include "common/parallel.hpp"
#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"

namespace kinsim::core {

namespace {

constexpr int kSubdivisions = 5;

void point_pfh(const DescriptorInput& in, const std::vector<int>& nb, PfhSignature& h) {
  h.fill(0.0f);
  const std::size_t n = nb.size();
  if (n < 2) return;
  /// PCL divides in size_t before converting, as here.
  const float incr = 100.0f / static_cast<float>(n * (n - 1) / 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& pi = in.points[nb[i]];
    const Eigen::Vector3f& ni = in.normals[nb[i]];
    for (std::size_t j = 0; j < i; ++j) {
      float f1, f2, f3, f4;
      if (!pair_features(pi, ni, in.points[nb[j]], in.normals[nb[j]], f1, f2, f3, f4)) continue;
      const int b = detail::angle_bin(f1, kSubdivisions) +
                    kSubdivisions * detail::cosine_bin(f2, kSubdivisions) +
                    kSubdivisions * kSubdivisions * detail::cosine_bin(f3, kSubdivisions);
      h[b] += incr;
    }
  }
}

}  // namespace

std::vector<PfhSignature> compute_pfh(const DescriptorInput& in, const std::vector<int>& indices,
                                      float radius, int threads) {
  detail::check_query_indices(indices, in.points.size());
  std::vector<PfhSignature> out(indices.size());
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
      point_pfh(in, nb, out[k]);
    }
  });
  return out;
}

}  // namespace kinsim::core
