#pragma once
/// Counts of (true class, predicted class) over a test set, and the figures read from them:
/// overall accuracy and per-class accuracy (the share of a class's samples labelled correctly,
/// as Caran's Table 1 reports it).

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace kinsim::recognition {

class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(std::vector<std::string> classes);

  /// `predicted` may be -1: rejected (no answer), counted in its own column.
  void add(int truth, int predicted);

  const std::vector<std::string>& classes() const { return classes_; }
  std::size_t count(int truth, int predicted) const;
  std::size_t rejected(int truth) const;
  std::size_t total() const;
  std::size_t total(int truth) const;

  double accuracy() const;
  double class_accuracy(int truth) const;  ///< NaN for a class with no samples

  /// {"classes": [...], "matrix": [[...]], "rejected": [...]} and {class: accuracy}.
  nlohmann::json to_json() const;
  nlohmann::json per_class_accuracy_json() const;
  /// A Markdown table: one row per true class, one column per predicted class, then accuracy.
  std::string to_markdown() const;

 private:
  std::vector<std::string> classes_;
  std::vector<std::size_t> counts_;  ///< (classes + 1) columns per row; the last is rejected
};

}  // namespace kinsim::recognition
