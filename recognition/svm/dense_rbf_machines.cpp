#include "recognition/svm/dense_rbf_machines.hpp"

#include <cmath>
#include <stdexcept>

#include "common/simd.hpp"

namespace kinsim::recognition {

namespace {

/// d2[s] = sum over dimensions of (x[d] - support[d][s])^2, dimension by dimension: each
/// support vector's sum runs in the same order in every clone (no reassociation), so the
/// AVX-512, AVX2 and baseline builds give the same bits.
KINSIM_SIMD_CLONES
void squared_distances(const float* __restrict x, const float* __restrict by_dimension,
                       std::size_t dims, std::size_t stride, float* __restrict d2) {
  for (std::size_t s = 0; s < stride; ++s) d2[s] = 0.0f;
  for (std::size_t d = 0; d < dims; ++d) {
    const float xd = x[d];
    const float* column = by_dimension + d * stride;
    for (std::size_t s = 0; s < stride; ++s) {
      const float diff = xd - column[s];
      d2[s] += diff * diff;
    }
  }
}

}  // namespace

DenseRbfMachines::DenseRbfMachines(const RbfMachineData& data)
    : dims_(data.dims), gamma_(data.gamma), classes_(data.classes), rho_(data.rho) {
  if (data.classes < 2 || int(data.class_support.size()) != data.classes)
    throw std::invalid_argument("dense RBF machines need per-class support counts");
  for (int c = 0; c < classes_; ++c) {
    start_.push_back(int(support_));
    count_.push_back(data.class_support[std::size_t(c)]);
    support_ += std::size_t(data.class_support[std::size_t(c)]);
  }
  if (data.support.size() != support_ * dims_ ||
      data.coefficients.size() != std::size_t(classes_ - 1) * support_ ||
      data.rho.size() != std::size_t(classes_ * (classes_ - 1) / 2))
    throw std::invalid_argument("dense RBF machines: inconsistent model arrays");
  stride_ = (support_ + 15) / 16 * 16;
  by_dimension_.assign(dims_ * stride_, 0.0f);
  for (std::size_t s = 0; s < support_; ++s)
    for (std::size_t d = 0; d < dims_; ++d)
      by_dimension_[d * stride_ + s] = data.support[s * dims_ + d];
  coefficients_ = data.coefficients;
}

int DenseRbfMachines::vote(const float* x, std::vector<int>& votes, Scratch& scratch) const {
  scratch.distances.resize(stride_);
  squared_distances(x, by_dimension_.data(), dims_, stride_, scratch.distances.data());
  scratch.kernel.resize(support_);
  for (std::size_t s = 0; s < support_; ++s)
    scratch.kernel[s] = std::exp(-gamma_ * double(scratch.distances[s]));
  const double* kernel = scratch.kernel.data();
  votes.assign(std::size_t(classes_), 0);
  // libsvm's svm_predict_values: machine (i, j) sums class i's kernels weighted by
  // coefficient row j - 1 and class j's by row i, minus rho; positive votes for i.
  std::size_t p = 0;
  for (int i = 0; i < classes_; ++i)
    for (int j = i + 1; j < classes_; ++j) {
      double sum = 0;
      const double* coef1 = coefficients_.data() + std::size_t(j - 1) * support_;
      const double* coef2 = coefficients_.data() + std::size_t(i) * support_;
      for (int k = 0; k < count_[std::size_t(i)]; ++k) {
        const std::size_t s = std::size_t(start_[std::size_t(i)] + k);
        sum += coef1[s] * kernel[s];
      }
      for (int k = 0; k < count_[std::size_t(j)]; ++k) {
        const std::size_t s = std::size_t(start_[std::size_t(j)] + k);
        sum += coef2[s] * kernel[s];
      }
      sum -= rho_[p++];
      ++votes[std::size_t(sum > 0 ? i : j)];
    }
  int best = 0;
  for (int c = 1; c < classes_; ++c)
    if (votes[std::size_t(c)] > votes[std::size_t(best)]) best = c;
  return best;
}

}  // namespace kinsim::recognition
