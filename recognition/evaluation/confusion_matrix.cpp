#include "recognition/evaluation/confusion_matrix.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace kinsim::recognition {

ConfusionMatrix::ConfusionMatrix(std::vector<std::string> classes)
    : classes_(std::move(classes)), counts_(classes_.size() * (classes_.size() + 1), 0) {}

void ConfusionMatrix::add(int truth, int predicted) {
  const int n = static_cast<int>(classes_.size());
  if (truth < 0 || truth >= n || predicted < -1 || predicted >= n)
    throw std::out_of_range("confusion matrix: class index out of range");
  const int column = predicted < 0 ? n : predicted;
  ++counts_[static_cast<std::size_t>(truth * (n + 1) + column)];
}

std::size_t ConfusionMatrix::count(int truth, int predicted) const {
  const std::size_t n = classes_.size();
  return counts_[static_cast<std::size_t>(truth) * (n + 1) + static_cast<std::size_t>(predicted)];
}

std::size_t ConfusionMatrix::rejected(int truth) const {
  const std::size_t n = classes_.size();
  return counts_[static_cast<std::size_t>(truth) * (n + 1) + n];
}

std::size_t ConfusionMatrix::total(int truth) const {
  const std::size_t n = classes_.size();
  std::size_t sum = 0;
  for (std::size_t c = 0; c <= n; ++c) sum += counts_[static_cast<std::size_t>(truth) * (n + 1) + c];
  return sum;
}

std::size_t ConfusionMatrix::total() const {
  std::size_t sum = 0;
  for (std::size_t v : counts_) sum += v;
  return sum;
}

double ConfusionMatrix::accuracy() const {
  std::size_t hits = 0;
  for (int c = 0; c < static_cast<int>(classes_.size()); ++c) hits += count(c, c);
  const std::size_t all = total();
  return all ? static_cast<double>(hits) / static_cast<double>(all)
             : std::numeric_limits<double>::quiet_NaN();
}

double ConfusionMatrix::class_accuracy(int truth) const {
  const std::size_t all = total(truth);
  return all ? static_cast<double>(count(truth, truth)) / static_cast<double>(all)
             : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json ConfusionMatrix::to_json() const {
  nlohmann::json matrix = nlohmann::json::array(), rejected_counts = nlohmann::json::array();
  for (int t = 0; t < static_cast<int>(classes_.size()); ++t) {
    nlohmann::json row = nlohmann::json::array();
    for (int p = 0; p < static_cast<int>(classes_.size()); ++p) row.push_back(count(t, p));
    matrix.push_back(row);
    rejected_counts.push_back(rejected(t));
  }
  return {{"classes", classes_}, {"matrix", matrix}, {"rejected", rejected_counts}};
}

nlohmann::json ConfusionMatrix::per_class_accuracy_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (int c = 0; c < static_cast<int>(classes_.size()); ++c) {
    const double a = class_accuracy(c);
    out[classes_[static_cast<std::size_t>(c)]] = std::isfinite(a) ? nlohmann::json(a) : nullptr;
  }
  return out;
}

std::string ConfusionMatrix::to_markdown() const {
  bool any_rejected = false;
  for (int t = 0; t < static_cast<int>(classes_.size()); ++t) any_rejected |= rejected(t) > 0;
  std::string out = "| true \\ predicted |";
  for (const auto& c : classes_) out += " " + c + " |";
  if (any_rejected) out += " rejected |";
  out += " accuracy |\n|---|";
  for (std::size_t c = 0; c < classes_.size() + (any_rejected ? 1 : 0); ++c) out += "---:|";
  out += "---:|\n";
  char buffer[32];
  for (int t = 0; t < static_cast<int>(classes_.size()); ++t) {
    out += "| " + classes_[static_cast<std::size_t>(t)] + " |";
    for (int p = 0; p < static_cast<int>(classes_.size()); ++p)
      out += " " + std::to_string(count(t, p)) + " |";
    if (any_rejected) out += " " + std::to_string(rejected(t)) + " |";
    const double a = class_accuracy(t);
    std::snprintf(buffer, sizeof buffer, " %.1f%% |\n", 100.0 * a);
    out += std::isfinite(a) ? buffer : " - |\n";
  }
  return out;
}

}  // namespace kinsim::recognition
