#pragma once
/// `kinsim experiment retrieval`'s measurements and the result they make: metrics, details,
/// the tables of result.md and the top-k plot.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/experiments/experiment.hpp"
#include "harness/experiments/retrieval/retrieval_counts.hpp"
#include "recognition/global/view_retrieval.hpp"

namespace kinsim::harness {

/// Which instances and azimuths each view set holds.
struct RetrievalProtocol {
  int per_class = 0;
  std::vector<double> database_az, validation_az, query_az;
};

/// Where the validation views' misses come from: a noisy view against its own noise-free twin
/// (same instance, azimuth, distance), against the same instance's other azimuths, and against
/// the nearest view of another instance (same distance).
struct MissDiagnosis {
  std::size_t compared = 0, twin_wins = 0, neighbour_wins = 0;
  std::vector<double> twin_ratio, neighbour_ratio;  ///< chi-square over the other instance's
};

/// Each stored view, described again from its file, searched in the database.
struct SelfRetrieval {
  std::size_t first = 0;  ///< found itself first
  std::size_t exact = 0;  ///< first match at chi-square distance 0 (itself or a mirrored twin)
  nlohmann::json failures = nlohmann::json::array();  ///< the first 20 that found another view
};

/// Everything the result reports.
struct RetrievalOutcome {
  RetrievalProtocol protocol;
  std::string descriptor;  ///< the chosen descriptor's name
  recognition::RetrievalOptions chosen;
  double validation_top3 = 0;  ///< the chosen pair's score on the validation views
  nlohmann::json candidates = nlohmann::json::array();
  std::size_t database_views = 0, validation_views = 0, query_views = 0;
  SelfRetrieval self;
  RetrievalCounts counts;  ///< the queries with the chosen settings
  RetrievalCounts plain;   ///< the queries with chi-square alone over every view
  MissDiagnosis diagnosis;
};

ExperimentResult retrieval_result(const RetrievalOutcome& o);

}  // namespace kinsim::harness
