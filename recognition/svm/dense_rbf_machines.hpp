#pragma once
/// The one-vs-one RBF decision functions of a trained C-SVC evaluated densely: the support
/// vectors as one float matrix (dimension-major, so the squared distances of a sample to every
/// support vector are one vectorized pass per dimension), the kernel values once per sample,
/// then libsvm's pairwise sums and votes in libsvm's order. libsvm's own predict walks sparse
/// nodes one support vector at a time; for 64 samples of 170 dimensions against ~900 support
/// vectors this is the online system's classification cost.

#include <cstddef>
#include <vector>

namespace kinsim::recognition {

/// A C-SVC model in plain arrays (what svm_classifier.cpp copies out of libsvm).
struct RbfMachineData {
  std::size_t dims = 0;
  double gamma = 1.0;
  int classes = 0;                   ///< in libsvm's label order
  std::vector<int> class_support;    ///< support vectors per class (consecutive in `support`)
  std::vector<float> support;        ///< row-major, one scaled support vector per row
  std::vector<double> coefficients;  ///< (classes - 1) rows of one value per support vector
  std::vector<double> rho;           ///< per pair (i, j), i < j, in libsvm's order
};

class DenseRbfMachines {
 public:
  DenseRbfMachines() = default;
  explicit DenseRbfMachines(const RbfMachineData& data);

  bool empty() const { return support_ == 0; }
  std::size_t dims() const { return dims_; }

  /// Per-call work arrays, reused between the calls of one thread.
  struct Scratch {
    std::vector<float> distances;
    std::vector<double> kernel;
  };

  /// Votes of the pairwise machines for the scaled sample `x` (dims() values): returns the
  /// winning class index in libsvm's order (ties to the lower index, as libsvm) and fills
  /// `votes` (one count per class).
  int vote(const float* x, std::vector<int>& votes, Scratch& scratch) const;

 private:
  std::size_t dims_ = 0, support_ = 0, stride_ = 0;
  double gamma_ = 1.0;
  int classes_ = 0;
  std::vector<int> start_, count_;
  std::vector<float> by_dimension_;  ///< dims_ rows of stride_ values (zero padded)
  std::vector<double> coefficients_;
  std::vector<double> rho_;
};

}  // namespace kinsim::recognition
