#include "recognition/svm/svm_classifier.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <libsvm/svm.h>

#include "common/parallel.hpp"
#include "recognition/svm/dense_rbf_machines.hpp"
#include "recognition/svm/libsvm_text_check.hpp"

namespace kinsim::recognition {

namespace {

void quiet(const char*) {}

void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function(&quiet); });
}

/// Per-dimension affine map of the training range onto [0, 1] (constant dimensions map to 0).
struct FeatureScaling {
  std::vector<float> offset;  ///< training minimum
  std::vector<float> scale;   ///< 1 / range, or 0

  static FeatureScaling fit(const FeatureRows& rows) {
    FeatureScaling s;
    s.offset.assign(rows.dims, std::numeric_limits<float>::infinity());
    std::vector<float> high(rows.dims, -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < rows.rows(); ++i) {
      const float* r = rows.row(i);
      for (std::size_t d = 0; d < rows.dims; ++d) {
        s.offset[d] = std::min(s.offset[d], r[d]);
        high[d] = std::max(high[d], r[d]);
      }
    }
    s.scale.resize(rows.dims);
    for (std::size_t d = 0; d < rows.dims; ++d) {
      const float range = high[d] - s.offset[d];
      s.scale[d] = range > 0 ? 1.0f / range : 0.0f;
    }
    return s;
  }

  /// The scaled feature as libsvm sees it (double, then rounded to float).
  void scale_into(const float* feature, float* out) const {
    for (std::size_t d = 0; d < scale.size(); ++d)
      out[d] = static_cast<float>(static_cast<double>(feature[d] - offset[d]) * scale[d]);
  }

  /// Appends the scaled non-zero entries of `feature` as libsvm nodes, then the terminator.
  void append_nodes(const float* feature, std::vector<svm_node>& nodes) const {
    for (std::size_t d = 0; d < scale.size(); ++d) {
      const double v = static_cast<double>(feature[d] - offset[d]) * scale[d];
      if (v != 0.0) nodes.push_back({static_cast<int>(d) + 1, v});
    }
    nodes.push_back({-1, 0.0});
  }
};

/// The scaled training set in libsvm's layout; models trained on it point into `nodes`.
struct SvmProblemData {
  std::vector<svm_node> nodes;
  std::vector<std::size_t> starts;
  std::vector<double> y;

  SvmProblemData(const FeatureRows& features, const std::vector<int>& labels,
                 const FeatureScaling& scaling) {
    for (std::size_t i = 0; i < features.rows(); ++i) {
      starts.push_back(nodes.size());
      scaling.append_nodes(features.row(i), nodes);
      y.push_back(labels[i]);
    }
  }

  /// A libsvm problem over the samples `subset` (pointers into this object).
  struct View {
    std::vector<svm_node*> x;
    std::vector<double> y;
    svm_problem problem{};
  };

  std::unique_ptr<View> view(const std::vector<std::size_t>& subset) {
    auto v = std::make_unique<View>();
    for (std::size_t i : subset) {
      v->x.push_back(nodes.data() + starts[i]);
      v->y.push_back(y[i]);
    }
    v->problem.l = static_cast<int>(subset.size());
    v->problem.x = v->x.data();
    v->problem.y = v->y.data();
    return v;
  }
};

svm_parameter make_parameter(const SvmParameters& p, const SvmTrainingOptions& o) {
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = p.gamma;
  param.C = p.c;
  param.eps = o.epsilon;
  param.cache_size = o.cache_mb;
  param.shrinking = 1;
  param.probability = 0;
  return param;
}

struct ModelDeleter {
  void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};
using ModelPtr = std::unique_ptr<svm_model, ModelDeleter>;

/// Stratified fold of every sample: each class's samples, shuffled by `seed`, dealt round-robin.
std::vector<int> assign_folds(const std::vector<int>& labels, int folds, std::uint64_t seed) {
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < labels.size(); ++i) by_class[labels[i]].push_back(i);
  std::mt19937_64 rng(seed);
  std::vector<int> fold(labels.size(), 0);
  int next = 0;
  for (auto& [label, members] : by_class) {
    // Fisher-Yates with our own index draw: std::shuffle's sequence is not specified.
    for (std::size_t i = members.size(); i > 1; --i) std::swap(members[i - 1], members[rng() % i]);
    for (std::size_t i : members) fold[i] = next++ % folds;
  }
  return fold;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A file in the temporary directory, removed when this goes out of scope (libsvm reads and
/// writes models only through file names).
class TemporaryFile {
 public:
  TemporaryFile() {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/kinsim-svm-XXXXXX";
    const int fd = mkstemp(path_.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + path_);
    close(fd);
  }
  ~TemporaryFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

struct SvmClassifier::Model {
  std::size_t dims = 0;
  FeatureScaling scaling;
  std::unique_ptr<SvmProblemData> data;  ///< a trained model's support vectors live here
  ModelPtr svm;
  std::vector<int> svm_labels;  ///< libsvm's label order (for the vote table)
  std::vector<int> sorted_labels;
  SvmParameters parameters;
  SvmCrossValidation cross_validation;
  DenseRbfMachines dense;
};

SvmClassifier::SvmClassifier() = default;
SvmClassifier::~SvmClassifier() = default;
SvmClassifier::SvmClassifier(SvmClassifier&&) noexcept = default;
SvmClassifier& SvmClassifier::operator=(SvmClassifier&&) noexcept = default;

namespace {

void read_labels(svm_model* svm, std::vector<int>& svm_labels, std::vector<int>& sorted) {
  svm_labels.resize(static_cast<std::size_t>(svm_get_nr_class(svm)));
  svm_get_labels(svm, svm_labels.data());
  sorted = svm_labels;
  std::sort(sorted.begin(), sorted.end());
}

/// libsvm's support vectors (sparse nodes, 1-based indices) and coefficients as dense arrays.
DenseRbfMachines dense_machines(const svm_model& m, std::size_t dims) {
  RbfMachineData d;
  d.dims = dims;
  d.gamma = m.param.gamma;
  d.classes = m.nr_class;
  d.class_support.assign(m.nSV, m.nSV + m.nr_class);
  const std::size_t support = static_cast<std::size_t>(m.l);
  d.support.assign(support * dims, 0.0f);
  for (std::size_t s = 0; s < support; ++s)
    for (const svm_node* n = m.SV[s]; n->index != -1; ++n)
      if (n->index >= 1 && static_cast<std::size_t>(n->index) <= dims)
        d.support[s * dims + static_cast<std::size_t>(n->index - 1)] = static_cast<float>(n->value);
  for (int k = 0; k + 1 < m.nr_class; ++k)
    d.coefficients.insert(d.coefficients.end(), m.sv_coef[k], m.sv_coef[k] + m.l);
  d.rho.assign(m.rho, m.rho + m.nr_class * (m.nr_class - 1) / 2);
  return DenseRbfMachines(d);
}

}  // namespace

SvmClassifier SvmClassifier::train(const FeatureRows& features, const std::vector<int>& labels,
                                   const SvmTrainingOptions& options) {
  if (features.rows() != labels.size() || features.rows() == 0)
    throw std::invalid_argument("SVM training needs one label per feature row, and some rows");
  if (std::adjacent_find(labels.begin(), labels.end(), std::not_equal_to<>()) == labels.end())
    throw std::invalid_argument("SVM training needs at least two classes");
  if (options.log2_c.empty() || options.log2_gamma.empty() || options.folds < 2)
    throw std::invalid_argument("SVM grid needs C and gamma values and at least 2 folds");
  if (!options.column_weights.empty() && options.column_weights.size() != features.dims)
    throw std::invalid_argument(
        "SVM column weights: " + std::to_string(options.column_weights.size()) + " for " +
        std::to_string(features.dims) + " feature dimensions");
  silence_libsvm();

  auto model = std::make_unique<Model>();
  model->dims = features.dims;
  model->scaling = FeatureScaling::fit(features);
  for (std::size_t d = 0; d < options.column_weights.size(); ++d)
    model->scaling.scale[d] *= options.column_weights[d];
  model->data = std::make_unique<SvmProblemData>(features, labels, model->scaling);

  SvmCrossValidation& cv = model->cross_validation;
  for (double lc : options.log2_c)
    for (double lg : options.log2_gamma) cv.grid.push_back({{std::exp2(lc), std::exp2(lg)}, 0.0});

  if (cv.grid.size() == 1) {
    cv.best = cv.grid.front().parameters;
    cv.best_accuracy = std::numeric_limits<double>::quiet_NaN();
  } else {
    const std::vector<int> fold = assign_folds(labels, options.folds, options.seed);
    const std::size_t folds = static_cast<std::size_t>(options.folds);
    // correct[g * folds + f]: hits of grid point g on held-out fold f; summed in a fixed order.
    std::vector<std::size_t> correct(cv.grid.size() * folds, 0);
    kinsim::parallel_for(correct.size(), options.threads, [&](std::size_t task) {
      const std::size_t g = task / folds;
      const int f = static_cast<int>(task % folds);
      std::vector<std::size_t> train_set, test_set;
      for (std::size_t i = 0; i < labels.size(); ++i)
        (fold[i] == f ? test_set : train_set).push_back(i);
      if (test_set.empty()) return;
      auto view = model->data->view(train_set);
      const svm_parameter param = make_parameter(cv.grid[g].parameters, options);
      ModelPtr m(svm_train(&view->problem, &param));
      std::size_t hits = 0;
      for (std::size_t i : test_set) {
        const double predicted =
            svm_predict(m.get(), model->data->nodes.data() + model->data->starts[i]);
        hits += static_cast<int>(predicted) == labels[i];
      }
      correct[task] = hits;
    });
    for (std::size_t g = 0; g < cv.grid.size(); ++g) {
      std::size_t hits = 0;
      for (std::size_t f = 0; f < folds; ++f) hits += correct[g * folds + f];
      cv.grid[g].accuracy = static_cast<double>(hits) / static_cast<double>(labels.size());
    }
    // Ties go to the smallest C, then the smallest gamma: the smoothest boundary that fits.
    const auto best = std::max_element(
        cv.grid.begin(), cv.grid.end(),
        [](const SvmGridPoint& a, const SvmGridPoint& b) { return a.accuracy < b.accuracy; });
    cv.best = best->parameters;
    cv.best_accuracy = best->accuracy;
  }

  std::vector<std::size_t> all(labels.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  auto view = model->data->view(all);
  const svm_parameter param = make_parameter(cv.best, options);
  if (const char* error = svm_check_parameter(&view->problem, &param))
    throw std::invalid_argument(std::string("SVM parameters: ") + error);
  model->svm.reset(svm_train(&view->problem, &param));
  model->parameters = cv.best;
  read_labels(model->svm.get(), model->svm_labels, model->sorted_labels);
  model->dense = dense_machines(*model->svm, model->dims);

  SvmClassifier classifier;
  classifier.model_ = std::move(model);
  return classifier;
}

SvmPrediction SvmClassifier::predict(const float* feature) const {
  thread_local std::vector<float> scaled;
  thread_local std::vector<int> votes;
  thread_local DenseRbfMachines::Scratch scratch;
  scaled.resize(model_->dims);
  model_->scaling.scale_into(feature, scaled.data());
  const int won = model_->dense.vote(scaled.data(), votes, scratch);
  const std::size_t k = model_->svm_labels.size();
  return {
      model_->svm_labels[static_cast<std::size_t>(won)],
      k > 1 ? static_cast<double>(votes[static_cast<std::size_t>(won)]) / static_cast<double>(k - 1)
            : 1.0};
}

int SvmClassifier::predict_libsvm(const float* feature) const {
  std::vector<svm_node> nodes;
  model_->scaling.append_nodes(feature, nodes);
  return static_cast<int>(svm_predict(model_->svm.get(), nodes.data()));
}

std::vector<SvmPrediction> SvmClassifier::predict(const FeatureRows& features, int threads) const {
  std::vector<SvmPrediction> out(features.rows());
  // Chunks of 8 rows: one task per sample costs more to schedule than 64 samples to classify.
  kinsim::parallel_for_chunks(features.rows(), threads, 8, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) out[i] = predict(features.row(i));
  });
  return out;
}

std::size_t SvmClassifier::dims() const {
  return model_->dims;
}
const std::vector<int>& SvmClassifier::labels() const {
  return model_->sorted_labels;
}
SvmParameters SvmClassifier::parameters() const {
  return model_->parameters;
}
const SvmCrossValidation& SvmClassifier::cross_validation() const {
  return model_->cross_validation;
}
std::size_t SvmClassifier::support_vectors() const {
  return static_cast<std::size_t>(svm_get_nr_sv(model_->svm.get()));
}

namespace {
constexpr const char* kMagic = "kinsim-svm 1";
}

std::string SvmClassifier::serialize() const {
  std::ostringstream out;
  out.precision(9);  // enough for every float to read back identically
  out << kMagic << "\ndims " << model_->dims << "\noffset";
  for (float v : model_->scaling.offset) out << ' ' << v;
  out << "\nscale";
  for (float v : model_->scaling.scale) out << ' ' << v;
  out.precision(17);
  out << "\nc " << model_->parameters.c << "\ngamma " << model_->parameters.gamma
      << "\ncv_accuracy " << model_->cross_validation.best_accuracy << "\nlibsvm\n";
  TemporaryFile file;
  if (svm_save_model(file.path().c_str(), model_->svm.get()) != 0)
    throw std::runtime_error("cannot write the SVM model to " + file.path());
  out << read_all(file.path());
  return out.str();
}

SvmClassifier SvmClassifier::deserialize(const std::string& text) {
  std::istringstream in(text);
  std::string line, word;
  auto fail = [](const std::string& what) { throw std::runtime_error("SVM model: " + what); };
  if (!std::getline(in, line) || line != kMagic) fail("not a kinsim SVM model (first line)");
  auto model = std::make_unique<Model>();
  if (!(in >> word >> model->dims) || word != "dims") fail("expected 'dims N'");
  if (model->dims < 1 || model->dims > 65536) fail("dims must be in 1..65536");
  for (const char* key : {"offset", "scale"}) {
    if (!(in >> word) || word != key) fail(std::string("expected '") + key + "'");
    auto& v = word == "offset" ? model->scaling.offset : model->scaling.scale;
    v.resize(model->dims);
    for (float& x : v)
      if (!(in >> x)) fail(std::string("short '") + key + "' line");
  }
  double cv_accuracy = 0;
  if (!(in >> word >> model->parameters.c) || word != "c") fail("expected 'c'");
  if (!(in >> word >> model->parameters.gamma) || word != "gamma") fail("expected 'gamma'");
  if (!(in >> word) || word != "cv_accuracy") fail("expected 'cv_accuracy'");
  if (!(in >> word)) fail("expected a cv_accuracy value");
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), cv_accuracy);
  if (ec != std::errc() || end != word.data() + word.size()) fail("bad cv_accuracy '" + word + "'");
  std::getline(in, line);
  if (!std::getline(in, line) || line != "libsvm") fail("expected the libsvm section");
  std::ostringstream rest;
  rest << in.rdbuf();
  try {
    check_libsvm_text(rest.str(), model->dims);
  } catch (const std::runtime_error& e) {
    fail(e.what());
  }
  TemporaryFile file;
  {
    std::ofstream out(file.path(), std::ios::binary);
    out << rest.str();
  }
  silence_libsvm();
  model->svm.reset(svm_load_model(file.path().c_str()));
  if (!model->svm) fail("the libsvm section does not parse");
  read_labels(model->svm.get(), model->svm_labels, model->sorted_labels);
  model->dense = dense_machines(*model->svm, model->dims);
  model->cross_validation.best = model->parameters;
  model->cross_validation.best_accuracy = cv_accuracy;
  SvmClassifier classifier;
  classifier.model_ = std::move(model);
  return classifier;
}

}  // namespace kinsim::recognition
