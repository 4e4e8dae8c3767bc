#pragma once
/// `kinsim experiment retrieval`'s tally: how often a view's own instance (and its class) is
/// among its first k matches.

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/dataset_views.hpp"
#include "recognition/global/view_retrieval.hpp"

namespace kinsim::harness {

/// The deepest rank the experiment looks at.
constexpr std::size_t kMaxRank = 10;

/// Same instance / same class among the first k matches, k = 1..kMaxRank, and the top 3 by
/// class and by distance.
struct RetrievalCounts {
  std::vector<std::size_t> instance_at = std::vector<std::size_t>(kMaxRank + 1),
                           class_at = std::vector<std::size_t>(kMaxRank + 1);
  std::size_t queries = 0, described = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_class;  // top-3 hits, queries
  std::map<double, std::pair<std::size_t, std::size_t>> by_distance;

  /// Counts query `q` with its matches `m` (indices into `db`; empty when undescribed).
  void add(const DatasetView& q, const std::vector<recognition::RetrievedView>& m,
           const recognition::VfhViewDatabase& db);
  double instance_top(std::size_t k) const;
  double class_top(std::size_t k) const;
  nlohmann::json top3_by_class() const;
  /// Keyed "1.0", "2.0", "3.5".
  nlohmann::json top3_by_distance() const;
};

}  // namespace kinsim::harness
