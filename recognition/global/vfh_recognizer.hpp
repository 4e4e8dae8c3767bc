#pragma once
/// The two global recognizers over one view database: VFH + RBF SVM (Caran et al.: the class)
/// and VFH + chi-square nearest views on a kd-tree (Kebüde; PCL's VFH tutorial: the class, the
/// instance and the pose of the closest training views). Saved as one file.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recognition/global/chi_square_index.hpp"
#include "recognition/global/novelty_gate.hpp"
#include "recognition/global/object_vfh.hpp"
#include "recognition/global/vfh_view_database.hpp"
#include "recognition/svm/svm_classifier.hpp"

namespace kinsim::recognition {

struct ClassPrediction {
  std::string class_name;  ///< the SVM's class
  double confidence = 0;   ///< share of the SVM's one-vs-one votes for it
  /// With a novelty gate: the nearest training view's distance over the gate's limit, and
  /// whether that makes the query no trained class (unknown) whatever the SVM says.
  std::optional<double> novelty;
  bool unknown = false;
};

struct ViewMatch {
  const ViewRecord* view = nullptr;  ///< into the recognizer's database
  std::size_t index = 0;
  float distance = 0;  ///< chi-square
};

class VfhRecognizer {
 public:
  /// Trains the SVM (C and gamma by cross-validation on `database` alone) and indexes every
  /// view for the nearest-view search. Needs two classes or more. `descriptor` is how the
  /// views' VFHs were made: queries must be made the same way (object_vfh with it).
  static VfhRecognizer train(VfhViewDatabase database, const ObjectVfhOptions& descriptor,
                             const SvmTrainingOptions& svm = {});

  ClassPrediction classify(const core::VfhSignature& signature) const;
  /// Measures the novelty gate on the training views (novelty_gate.hpp); classify() applies
  /// it from then on, and the model file keeps it.
  void measure_novelty_gate(double quantile = 0.99);
  const std::optional<NoveltyGate>& novelty_gate() const { return gate_; }
  /// The gate's verdict on a query (its nearest training view over all of them); none without
  /// a gate.
  std::optional<Novelty> novelty(const core::VfhSignature& signature) const;
  std::vector<ViewMatch> nearest(const core::VfhSignature& signature, std::size_t k) const;

  const VfhViewDatabase& database() const { return database_; }
  const SvmClassifier& svm() const { return svm_; }
  const ObjectVfhOptions& descriptor() const { return descriptor_; }

  /// One file: a header line ("kinsim-vfh-model 1"), a JSON line (descriptor settings, classes,
  /// section sizes and an FNV-1a checksum of the rest), then the SVM model text, the view
  /// records (JSON lines) and the features (float32 rows). `deserialize` throws
  /// std::runtime_error with one line saying what is wrong.
  std::string serialize() const;
  static VfhRecognizer deserialize(const std::string& bytes);
  /// The checksum the header's "fnv1a" holds: FNV-1a 64 of everything after the header line.
  static std::uint64_t payload_checksum(const std::string& payload);

 private:
  VfhRecognizer(VfhViewDatabase database, const ObjectVfhOptions& descriptor, SvmClassifier svm);

  VfhViewDatabase database_;
  ObjectVfhOptions descriptor_;
  SvmClassifier svm_;
  ChiSquareIndex index_;
  std::optional<NoveltyGate> gate_;
};

}  // namespace kinsim::recognition
