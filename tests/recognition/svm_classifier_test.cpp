#include "recognition/svm/svm_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace kinsim::recognition {
namespace {

/// Three classes on concentric rings in the plane (plus two noise dimensions): no linear
/// boundary separates them, an RBF kernel does.
void rings(std::size_t per_class, std::uint64_t seed, FeatureRows& x, std::vector<int>& y) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), jitter(-0.15f, 0.15f);
  x = FeatureRows(4);
  y.clear();
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < per_class; ++i) {
      const float r = 1.0f + static_cast<float>(c) + jitter(rng), a = angle(rng);
      const float row[4] = {r * std::cos(a), r * std::sin(a), jitter(rng), jitter(rng)};
      x.push_back(row, row + 4);
      y.push_back(10 + 5 * c);  // labels need not be 0..k-1
    }
}

double accuracy(const SvmClassifier& svm, const FeatureRows& x, const std::vector<int>& y) {
  std::size_t hits = 0;
  for (std::size_t i = 0; i < x.rows(); ++i) hits += svm.predict(x.row(i)).label == y[i];
  return static_cast<double>(hits) / static_cast<double>(x.rows());
}

TEST(SvmClassifier, CrossValidatedRbfSeparatesRings) {
  FeatureRows train, test;
  std::vector<int> train_y, test_y;
  rings(60, 1, train, train_y);
  rings(60, 2, test, test_y);
  SvmTrainingOptions options;
  options.log2_c = {-3, 1, 5};
  options.log2_gamma = {-7, -3, 1};
  const SvmClassifier svm = SvmClassifier::train(train, train_y, options);
  EXPECT_EQ(svm.labels(), (std::vector<int>{10, 15, 20}));
  EXPECT_EQ(svm.cross_validation().grid.size(), 9u);
  EXPECT_GT(svm.cross_validation().best_accuracy, 0.9);
  // The smallest gamma with the smallest C underfits rings: the search must not pick it.
  EXPECT_LT(svm.cross_validation().grid.front().accuracy, svm.cross_validation().best_accuracy);
  EXPECT_GT(accuracy(svm, test, test_y), 0.95);
  const SvmPrediction p = svm.predict(test.row(0));
  EXPECT_GT(p.confidence, 0.0);
  EXPECT_LE(p.confidence, 1.0);
}

TEST(SvmClassifier, GridSearchDoesNotDependOnThreads) {
  FeatureRows x;
  std::vector<int> y;
  rings(40, 3, x, y);
  SvmTrainingOptions options;
  options.log2_c = {-1, 3, 7};
  options.log2_gamma = {-5, -1};
  options.threads = 1;
  const SvmClassifier one = SvmClassifier::train(x, y, options);
  options.threads = 2;
  const SvmClassifier two = SvmClassifier::train(x, y, options);
  ASSERT_EQ(one.cross_validation().grid.size(), two.cross_validation().grid.size());
  for (std::size_t g = 0; g < one.cross_validation().grid.size(); ++g)
    EXPECT_EQ(one.cross_validation().grid[g].accuracy, two.cross_validation().grid[g].accuracy);
  EXPECT_EQ(one.serialize(), two.serialize());
}

TEST(SvmClassifier, SerializedModelPredictsTheSame) {
  FeatureRows x, test;
  std::vector<int> y, test_y;
  rings(30, 4, x, y);
  rings(30, 5, test, test_y);
  SvmTrainingOptions options;
  options.log2_c = {3};
  options.log2_gamma = {-1};
  const SvmClassifier svm = SvmClassifier::train(x, y, options);
  EXPECT_TRUE(std::isnan(svm.cross_validation().best_accuracy));  // single point: no search
  const SvmClassifier back = SvmClassifier::deserialize(svm.serialize());
  EXPECT_EQ(back.dims(), 4u);
  EXPECT_EQ(back.labels(), svm.labels());
  EXPECT_EQ(back.parameters().c, 8.0);
  for (std::size_t i = 0; i < test.rows(); ++i) {
    EXPECT_EQ(back.predict(test.row(i)).label, svm.predict(test.row(i)).label);
    EXPECT_EQ(back.predict(test.row(i)).confidence, svm.predict(test.row(i)).confidence);
  }
  EXPECT_EQ(back.serialize(), svm.serialize());
}

TEST(SvmClassifier, ColumnWeightsStretchTheKernelsDistance) {
  FeatureRows x, test;
  std::vector<int> y, test_y;
  rings(30, 6, x, y);
  rings(30, 7, test, test_y);
  SvmTrainingOptions plain;
  plain.log2_c = {3};
  plain.log2_gamma = {1};
  // Every column stretched to [0, 2] with gamma / 4 is the same kernel: exp(-g |2 d|^2 / 4).
  SvmTrainingOptions doubled = plain;
  doubled.log2_gamma = {-1};
  doubled.column_weights.assign(4, 2.0f);
  const SvmClassifier a = SvmClassifier::train(x, y, plain);
  const SvmClassifier b = SvmClassifier::train(x, y, doubled);
  for (std::size_t i = 0; i < test.rows(); ++i)
    EXPECT_EQ(a.predict(test.row(i)).label, b.predict(test.row(i)).label) << i;
  // The rings live in columns 0 and 1; weighting the two noise columns up to 30 buries them.
  SvmTrainingOptions noisy = plain;
  noisy.log2_gamma = {-1};
  noisy.column_weights = {1, 1, 30, 30};
  const SvmClassifier c = SvmClassifier::train(x, y, noisy);
  EXPECT_GT(accuracy(a, test, test_y), 0.95);
  EXPECT_LT(accuracy(c, test, test_y), 0.8);
  // The weights live in the model's scaling: a saved model predicts the same.
  const SvmClassifier back = SvmClassifier::deserialize(c.serialize());
  for (std::size_t i = 0; i < test.rows(); ++i)
    EXPECT_EQ(back.predict(test.row(i)).label, c.predict(test.row(i)).label) << i;
  noisy.column_weights = {1, 1, 1};
  EXPECT_THROW(SvmClassifier::train(x, y, noisy), std::invalid_argument);
}

/// Seven overlapping Gaussian blobs in 40 dimensions: many support vectors, every pairwise
/// machine busy, so the dense decision functions are checked on all of libsvm's bookkeeping.
void blobs(std::size_t per_class, std::uint64_t seed, FeatureRows& x, std::vector<int>& y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> spread(0.0f, 1.0f);
  constexpr std::size_t kDims = 40;
  x = FeatureRows(kDims);
  y.clear();
  for (int c = 0; c < 7; ++c)
    for (std::size_t i = 0; i < per_class; ++i) {
      float row[kDims];
      for (std::size_t d = 0; d < kDims; ++d)
        row[d] = spread(rng) + (d % 7 == std::size_t(c) ? 1.5f : 0.0f);
      x.push_back(row, row + kDims);
      y.push_back(3 * (6 - c));  // libsvm's label order is not the sorted one
    }
}

TEST(SvmClassifier, DensePredictionGivesLibsvmLabelsOnRandomInputs) {
  FeatureRows x;
  std::vector<int> y;
  blobs(60, 6, x, y);
  SvmTrainingOptions options;
  options.log2_c = {2};
  options.log2_gamma = {-4};
  const SvmClassifier trained = SvmClassifier::train(x, y, options);
  ASSERT_GT(trained.support_vectors(), 200u);
  const SvmClassifier loaded = SvmClassifier::deserialize(trained.serialize());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> wide(-4.0f, 5.5f);  // beyond the training range too
  std::uniform_int_distribution<std::size_t> pick(0, x.rows() - 1);
  std::normal_distribution<float> jitter(0.0f, 0.3f);
  FeatureRows inputs(x.dims);
  for (int i = 0; i < 1500; ++i) {
    std::vector<float> row(x.dims);
    const float* near = x.row(pick(rng));
    for (std::size_t d = 0; d < x.dims; ++d) row[d] = i % 2 ? wide(rng) : near[d] + jitter(rng);
    inputs.push_back(row.begin(), row.end());
  }
  std::size_t labels_seen = 0;
  std::vector<int> seen;
  for (const SvmClassifier* svm : {&trained, &loaded}) {
    const std::vector<SvmPrediction> dense = svm->predict(inputs, 2);
    for (std::size_t i = 0; i < inputs.rows(); ++i) {
      const int reference = svm->predict_libsvm(inputs.row(i));
      ASSERT_EQ(dense[i].label, reference) << "input " << i;
      EXPECT_EQ(svm->predict(inputs.row(i)).label, reference);
      if (std::find(seen.begin(), seen.end(), reference) == seen.end()) seen.push_back(reference);
    }
    labels_seen = seen.size();
  }
  EXPECT_EQ(labels_seen, 7u);  // the inputs reach every class
}

TEST(SvmClassifier, RejectsBadTrainingSetsAndModels) {
  FeatureRows x(2);
  const float a[2] = {0, 1}, b[2] = {1, 0};
  x.push_back(a, a + 2);
  x.push_back(b, b + 2);
  EXPECT_THROW(SvmClassifier::train(x, {1}), std::invalid_argument);     // label count
  EXPECT_THROW(SvmClassifier::train(x, {1, 1}), std::invalid_argument);  // one class
  EXPECT_THROW(SvmClassifier::deserialize("not a model\n"), std::runtime_error);
  EXPECT_THROW(SvmClassifier::deserialize("kinsim-svm 1\ndims 2\noffset 0\n"), std::runtime_error);
}

/// The message deserialize throws, or "" when the text loads.
std::string load_error(const std::string& text) {
  try {
    SvmClassifier::deserialize(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SvmClassifier, CorruptLibsvmSectionsNeverReachLibsvm) {
  FeatureRows x;
  std::vector<int> y;
  rings(20, 4, x, y);
  SvmTrainingOptions options;
  options.log2_c = {3};
  options.log2_gamma = {-1};
  const std::string good = SvmClassifier::train(x, y, options).serialize();
  ASSERT_EQ(load_error(good), "");
  const std::size_t sv = good.find("\nSV\n") + 4;
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  // Cut inside the support vectors: libsvm would read past its arrays.
  EXPECT_NE(load_error(good.substr(0, sv + 40)).find("support vectors end before total_sv"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("total_sv ", "total_sv 1")).find("nr_sv does not add up"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("nr_class 3", "nr_class 4")).find("'rho' needs 6 values"),
            std::string::npos);
  EXPECT_NE(load_error(replaced(" 4:", " 9:")).find("past 4"), std::string::npos);
  EXPECT_NE(load_error(replaced("kernel_type rbf", "kernel_type poly")).find("RBF c_svc"),
            std::string::npos);
  EXPECT_EQ(load_error(replaced("dims 4", "dims 1000000000")),
            "SVM model: dims must be in 1..65536");
  // Every single-byte change ends in a model or one error, never a crash.
  for (std::size_t i = 0; i < good.size(); i += 7) {
    std::string t = good;
    t[i] = static_cast<char>(t[i] ^ 0x11);
    load_error(t);
  }
}

}  // namespace
}  // namespace kinsim::recognition
