#include "harness/experiments/retrieval/retrieval_counts.hpp"

#include "common/numbers.hpp"

namespace kinsim::harness {

void RetrievalCounts::add(const DatasetView& q, const std::vector<recognition::RetrievedView>& m,
                          const recognition::VfhViewDatabase& db) {
  ++queries;
  auto& [hits, total] = by_class[q.record.class_name];
  ++total;
  auto& [d_hits, d_total] = by_distance[q.record.distance];
  ++d_total;
  if (!q.signature) return;
  ++described;
  bool same_instance = false, same_class = false;
  for (std::size_t k = 1; k <= kMaxRank; ++k) {
    if (k <= m.size()) {
      const recognition::ViewRecord& v = db.records()[m[k - 1].index];
      same_instance = same_instance || v.instance == q.record.instance;
      same_class = same_class || v.class_name == q.record.class_name;
    }
    instance_at[k] += same_instance;
    class_at[k] += same_class;
    if (k == 3) {
      hits += same_instance;
      d_hits += same_instance;
    }
  }
}

double RetrievalCounts::instance_top(std::size_t k) const {
  return queries ? double(instance_at[k]) / double(queries) : 0.0;
}

double RetrievalCounts::class_top(std::size_t k) const {
  return queries ? double(class_at[k]) / double(queries) : 0.0;
}

nlohmann::json RetrievalCounts::top3_by_class() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [c, ht] : by_class)
    j[c] = ht.second ? double(ht.first) / double(ht.second) : 0.0;
  return j;
}

nlohmann::json RetrievalCounts::top3_by_distance() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [d, ht] : by_distance)
    j[fixed(d, 1)] = ht.second ? double(ht.first) / double(ht.second) : 0.0;
  return j;
}

}  // namespace kinsim::harness
