#pragma once
/// `kinsim experiment caran`'s test and the result it makes: the chosen SVM, the pure VFH SVM
/// and the nearest view scored on the test views, by class, distance and visible share.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/experiments/caran/caran_rows.hpp"
#include "harness/experiments/experiment.hpp"

namespace kinsim::harness {

/// Instances per class and the azimuths every view set shares.
struct CaranProtocol {
  int train_per_class, test_per_class;
  std::vector<double> azimuths;
};

/// Where the validation instances' seeds start: past every training seed, below the test's.
constexpr int kValidationFirstSeed = 50000;

/// The test views' scores.
struct CaranTest {
  recognition::ConfusionMatrix svm{caran_classes()};  ///< the chosen SVM
  recognition::ConfusionMatrix vfh{caran_classes()};  ///< the VFH alone, its own C and gamma
  recognition::ConfusionMatrix nn{caran_classes()};   ///< VFH + chi-square nearest view
  nlohmann::json by_distance;                         ///< the chosen SVM's
  /// The chosen SVM's accuracy against the share of the object the room leaves in view.
  std::vector<double> bands = {0.0, 0.5, 0.75, 0.9, 1.0001};
  std::vector<std::size_t> band_total = std::vector<std::size_t>(4),
                           band_hits = std::vector<std::size_t>(4);
  std::size_t views = 0, occluded = 0, skipped = 0;
  double visible_sum = 0;
};

/// Everything the result reports beside the test's scores.
struct CaranOutcome {
  CaranProtocol protocol;
  CaranTest test;
  nlohmann::json candidates;  ///< each row's best grid point on the validation views
  nlohmann::json chosen_validation_per_class;
  std::string chosen;  ///< descriptor and row
  double c = 0, gamma = 0;
  std::size_t train_views = 0, validation_views = 0;
};

ExperimentResult caran_result(const CaranOutcome& o);

}  // namespace kinsim::harness
