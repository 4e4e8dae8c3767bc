#include "recognition/global/novelty_gate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinsim::recognition {

NoveltyGate NoveltyGate::measure(const VfhViewDatabase& database, const ChiSquareIndex& index,
                                 double quantile, std::size_t max_views) {
  if (!(quantile > 0 && quantile <= 1))
    throw std::invalid_argument("novelty quantile must lie in (0, 1]");
  const std::vector<ViewRecord>& records = database.records();
  std::map<std::string, std::size_t> views_of;
  for (const ViewRecord& r : records) ++views_of[r.instance];
  if (views_of.size() < 2)
    throw std::invalid_argument("a novelty limit needs views of two instances or more");
  std::size_t most = 0;
  for (const auto& [instance, count] : views_of) most = std::max(most, count);

  // The nearest view of another instance is among the `most + 1` nearest views, whatever the
  // instance's own views are.
  const std::size_t n = records.size(), measured = std::min(n, std::max<std::size_t>(1, max_views));
  std::vector<float> distances;
  distances.reserve(measured);
  for (std::size_t k = 0; k < measured; ++k) {
    const std::size_t i = k * n / measured;
    for (const Neighbour& nb : index.nearest(database.features().row(i), most + 1)) {
      if (records[nb.index].instance == records[i].instance) continue;
      distances.push_back(nb.distance);
      break;
    }
  }
  std::sort(distances.begin(), distances.end());
  NoveltyGate gate;
  gate.quantile = quantile;
  gate.held_out = distances.size();
  const auto at = std::size_t(std::ceil(quantile * double(distances.size()))) - 1;
  gate.limit = distances[std::min(at, distances.size() - 1)];
  return gate;
}

}  // namespace kinsim::recognition
