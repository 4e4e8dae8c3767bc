#include "harness/experiments/caran/caran_rows.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

#include "common/numbers.hpp"
#include "recognition/global/height_profile.hpp"
#include "recognition/global/view_extent.hpp"

namespace kinsim::harness {

const std::vector<std::string>& caran_classes() {
  static const std::vector<std::string> classes = {"chair", "bookshelf", "table"};
  return classes;
}

int class_of(const DatasetView& v) {
  const std::vector<std::string>& classes = caran_classes();
  return static_cast<int>(std::find(classes.begin(), classes.end(), v.record.class_name) -
                          classes.begin());
}

std::string Candidate::row_name() const {
  std::string n = vfh ? "VFH" : "";
  const auto add = [&](const char* f) { n += (n.empty() ? "" : " + ") + std::string(f); };
  if (extent) add("extent");
  if (profile) add("height profile");
  if (range) add("range");
  if (weight != 1 && (extent || profile || range)) n += " (figures weigh " + general(weight) + ")";
  return n;
}

std::optional<std::vector<float>> row_of(const DatasetView& v, const Candidate& c) {
  if (!v.signature || (c.extent && !v.extent) || (c.profile && !v.profile)) return std::nullopt;
  std::vector<float> row;
  if (c.vfh) row.assign(v.signature->begin(), v.signature->end());
  if (c.extent)
    for (float x : v.extent->figures()) row.push_back(x);
  if (c.profile)
    for (float x : v.profile->figures()) row.push_back(x);
  if (c.range) row.push_back(v.range);
  return row;
}

CandidateModel train_svm(const std::vector<DatasetView>& train, const Candidate& c,
                         recognition::SvmTrainingOptions options) {
  const std::size_t vfh_columns = c.vfh ? std::tuple_size_v<core::VfhSignature> : 0;
  const std::size_t columns = vfh_columns + (c.extent ? recognition::kViewExtentFigures : 0) +
                              (c.profile ? recognition::kHeightProfileFigures : 0) +
                              (c.range ? 1 : 0);
  recognition::FeatureRows rows(columns);
  std::vector<int> labels;
  for (const DatasetView& v : train)
    if (const auto row = row_of(v, c)) {
      rows.push_back(row->begin(), row->end());
      labels.push_back(class_of(v));
    }
  options.column_weights.assign(columns, c.weight);
  std::fill_n(options.column_weights.begin(), vfh_columns, 1.0f);
  return {c, recognition::SvmClassifier::train(rows, labels, options)};
}

std::vector<int> predict(const CandidateModel& model, const std::vector<DatasetView>& views) {
  std::vector<int> out;
  for (const DatasetView& v : views) {
    const auto row = row_of(v, model.candidate);
    out.push_back(row ? model.svm.predict(row->data()).label : -1);
  }
  return out;
}

recognition::ConfusionMatrix confusion(const std::vector<DatasetView>& views,
                                       const std::vector<int>& predicted) {
  recognition::ConfusionMatrix m(caran_classes());
  for (std::size_t i = 0; i < views.size(); ++i) m.add(class_of(views[i]), predicted[i]);
  return m;
}

nlohmann::json accuracy_by_distance(const std::vector<DatasetView>& views,
                                    const std::vector<int>& predicted) {
  std::map<double, std::pair<std::size_t, std::size_t>> hits;  // hits, views
  for (std::size_t i = 0; i < views.size(); ++i) {
    hits[views[i].record.distance].first += predicted[i] == class_of(views[i]);
    ++hits[views[i].record.distance].second;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [d, hv] : hits) out[fixed(d, 1)] = double(hv.first) / double(hv.second);
  return out;
}

double worst_class(const recognition::ConfusionMatrix& m) {
  double worst = 1;
  for (std::size_t c = 0; c < caran_classes().size(); ++c)
    worst = std::min(worst, m.class_accuracy(static_cast<int>(c)));
  return worst;
}

}  // namespace kinsim::harness
