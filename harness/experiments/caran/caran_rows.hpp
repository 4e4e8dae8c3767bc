#pragma once
/// `kinsim experiment caran`'s classifiers: the SVM rows a view may be described by (the VFH,
/// its metric figures), an SVM trained on one kind of row, and how its predictions score.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/dataset_views.hpp"
#include "recognition/evaluation/confusion_matrix.hpp"
#include "recognition/svm/svm_classifier.hpp"

namespace kinsim::harness {

/// The classes, in the order of the labels and of the tables.
const std::vector<std::string>& caran_classes();

/// The index of the view's class in caran_classes().
int class_of(const DatasetView& v);

/// One way of describing a view: the object VFH's settings (an index into the experiment's
/// descriptors) and which metric figures follow the VFH in the SVM's row. The SVM scales every
/// column to [0, 1] on the training rows; the figures' columns are stretched to [0, weight]
/// (SvmTrainingOptions::column_weights): 35 figures beside the VFH's 308 bins weigh little in
/// the RBF kernel's distance otherwise.
struct Candidate {
  std::size_t descriptor = 0;
  bool vfh = true;
  bool extent = false;   ///< view_extent: top, height, width
  bool profile = false;  ///< height_profile: share and width per height band
  bool range = false;    ///< the object's median range from the sensor
  float weight = 1;
  std::string row_name() const;
};

/// The view's SVM row, or none when the view has no VFH (or lacks a figure the row wants).
std::optional<std::vector<float>> row_of(const DatasetView& v, const Candidate& c);

/// An SVM over one candidate's rows.
struct CandidateModel {
  Candidate candidate;
  recognition::SvmClassifier svm;
};

CandidateModel train_svm(const std::vector<DatasetView>& train, const Candidate& c,
                         recognition::SvmTrainingOptions options);

/// Each view's predicted class (-1: no row, counted as rejected).
std::vector<int> predict(const CandidateModel& model, const std::vector<DatasetView>& views);

recognition::ConfusionMatrix confusion(const std::vector<DatasetView>& views,
                                       const std::vector<int>& predicted);

/// Accuracy per view distance, keyed "1.0", "2.0", "3.5".
nlohmann::json accuracy_by_distance(const std::vector<DatasetView>& views,
                                    const std::vector<int>& predicted);

/// The lowest per-class accuracy.
double worst_class(const recognition::ConfusionMatrix& m);

}  // namespace kinsim::harness
