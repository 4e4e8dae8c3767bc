#pragma once
/// A table of fixed-length feature vectors (descriptor histograms), one row per sample.

#include <cassert>
#include <cstddef>
#include <vector>

namespace kinsim::recognition {

struct FeatureRows {
  std::size_t dims = 0;
  std::vector<float> values;  ///< row-major, rows() * dims

  FeatureRows() = default;
  explicit FeatureRows(std::size_t dimensions) : dims(dimensions) {}

  std::size_t rows() const { return dims ? values.size() / dims : 0; }
  const float* row(std::size_t i) const { return values.data() + i * dims; }
  float* row(std::size_t i) { return values.data() + i * dims; }

  template <typename It>
  void push_back(It first, It last) {
    assert(static_cast<std::size_t>(last - first) == dims);
    values.insert(values.end(), first, last);
  }
};

}  // namespace kinsim::recognition
