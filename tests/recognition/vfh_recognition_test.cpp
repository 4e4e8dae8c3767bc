#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "recognition/global/chi_square_index.hpp"
#include "recognition/global/object_vfh.hpp"
#include "recognition/global/vfh_recognizer.hpp"

namespace kinsim::recognition {
namespace {

FeatureRows random_histograms(std::size_t rows, std::size_t dims, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  FeatureRows out(dims);
  std::vector<float> row(dims);
  for (std::size_t i = 0; i < rows; ++i) {
    for (float& v : row) v = u(rng) < 0.3f ? 0.0f : u(rng);  // sparse, as histograms are
    out.push_back(row.begin(), row.end());
  }
  return out;
}

TEST(ChiSquareIndex, FindsTheBruteForceNearestAndEveryRowItself) {
  const FeatureRows rows = random_histograms(400, 24, 3);
  const FeatureRows queries = random_histograms(50, 24, 4);
  const ChiSquareIndex index(rows);
  for (std::size_t q = 0; q < queries.rows(); ++q) {
    std::vector<Neighbour> brute;
    for (std::size_t i = 0; i < rows.rows(); ++i)
      brute.push_back({i, chi_square_distance(queries.row(q), rows.row(i), rows.dims)});
    std::sort(brute.begin(), brute.end(), [](const Neighbour& a, const Neighbour& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.index < b.index);
    });
    const std::vector<Neighbour> found = index.nearest(queries.row(q), 5);
    ASSERT_EQ(found.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(found[k].index, brute[k].index) << "query " << q << " rank " << k;
      EXPECT_EQ(found[k].distance, brute[k].distance);
    }
  }
  for (std::size_t i = 0; i < rows.rows(); ++i) {
    const std::vector<Neighbour> self = index.nearest(rows.row(i), 1);
    ASSERT_EQ(self.size(), 1u);
    EXPECT_EQ(self[0].index, i);
    EXPECT_EQ(self[0].distance, 0.0f);
  }
  EXPECT_EQ(index.nearest(rows.row(0), 1000).size(), rows.rows());
}

TEST(ChiSquareIndex, RejectsNegativeEntriesAndEmptyTables) {
  FeatureRows rows(2);
  EXPECT_THROW(ChiSquareIndex{rows}, std::invalid_argument);
  const float bad[2] = {0.5f, -1.0f};
  rows.push_back(bad, bad + 2);
  EXPECT_THROW(ChiSquareIndex{rows}, std::invalid_argument);
}

TEST(ChiSquareDistance, IsFlannsSumOverNonEmptyBins) {
  const float a[3] = {1, 0, 2}, b[3] = {3, 0, 2};
  EXPECT_FLOAT_EQ(chi_square_distance(a, b, 3), 4.0f / 4.0f);
}

/// Points on a shape's surface facing a camera at the origin: a box, a cylinder or a sphere
/// of random size, 2-3 m in front of it.
std::vector<Eigen::Vector3f> shape_view(int shape, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float size = 0.3f + 0.3f * u(rng);
  const Eigen::Vector3f centre(0.4f * (u(rng) - 0.5f), 0.4f * (u(rng) - 0.5f), 2.0f + u(rng));
  std::vector<Eigen::Vector3f> points;
  const int n = 60;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float s = (i + 0.5f) / n, t = (j + 0.5f) / n;
      Eigen::Vector3f p;
      if (shape == 0) {  // the box's front face and its top, both in view
        p = j < n / 2 ? Eigen::Vector3f(size * (s - 0.5f), size * (2 * t - 0.5f), -size / 2)
                      : Eigen::Vector3f(size * (s - 0.5f), -size / 2, size * (2 * t - 1.5f));
      } else if (shape == 1) {  // the near half of an upright cylinder
        const float a = static_cast<float>(M_PI) * s;
        p = Eigen::Vector3f(size / 2 * std::cos(a), size * (t - 0.5f), -size / 2 * std::sin(a));
      } else {  // the near hemisphere
        const float a = static_cast<float>(M_PI) * s, b = static_cast<float>(M_PI) * t;
        p = size / 2 *
            Eigen::Vector3f(std::cos(a) * std::sin(b), std::cos(b), -std::sin(a) * std::sin(b));
      }
      points.push_back(centre + p);
    }
  return points;
}

TEST(ObjectVfh, DoesNotDependOnPointOrderAndNeedsPoints) {
  std::mt19937_64 rng(5);
  std::vector<Eigen::Vector3f> points = shape_view(1, rng);
  const core::VfhSignature a = object_vfh(points);
  std::shuffle(points.begin(), points.end(), rng);
  points.push_back(Eigen::Vector3f::Constant(NAN));
  EXPECT_EQ(object_vfh(points), a);
  float total = 0;
  for (float v : a) total += v;
  EXPECT_GT(total, 0.0f);
  EXPECT_THROW(object_vfh(std::vector<Eigen::Vector3f>(3, Eigen::Vector3f(0, 0, 1))),
               std::invalid_argument);
}

TEST(VoxelThin, KeepsOneMeanPointPerVoxel) {
  const std::vector<Eigen::Vector3f> points = {
      {0.001f, 0.001f, 0.001f}, {0.003f, 0.003f, 0.003f}, {0.015f, 0, 0}, {NAN, 0, 0}};
  const std::vector<Eigen::Vector3f> thin = voxel_thin(points, 0.01f);
  ASSERT_EQ(thin.size(), 2u);
  EXPECT_TRUE(thin[0].isApprox(Eigen::Vector3f(0.002f, 0.002f, 0.002f)));
  EXPECT_TRUE(thin[1].isApprox(Eigen::Vector3f(0.015f, 0, 0)));
}

VfhViewDatabase shape_database(int per_class, std::uint64_t seed, int classes = 3) {
  std::mt19937_64 rng(seed);
  const char* names[3] = {"box", "cylinder", "sphere"};
  VfhViewDatabase db;
  for (int i = 0; i < per_class; ++i)
    for (int c = 0; c < classes; ++c) {
      ViewRecord r;
      r.class_name = names[c];
      r.instance = std::string(names[c]) + "-" + std::to_string(i);
      r.sensor = "synthetic";
      r.distance = 2.0;
      r.azimuth_deg = 10.0 * i;
      const std::vector<Eigen::Vector3f> points = shape_view(c, rng);
      r.points = points.size();
      db.add(r, object_vfh(points));
    }
  return db;
}

TEST(VfhRecognizer, SeparatesShapesRetrievesItsViewsAndRoundTrips) {
  SvmTrainingOptions svm;
  svm.log2_c = {1, 5, 9};
  svm.log2_gamma = {-9, -5, -1};
  svm.folds = 3;
  const VfhRecognizer recognizer = VfhRecognizer::train(shape_database(20, 1), {}, svm);
  EXPECT_EQ(recognizer.database().classes(),
            (std::vector<std::string>{"box", "cylinder", "sphere"}));
  // Unseen views (other sizes and places) get their class.
  const VfhViewDatabase test = shape_database(6, 2);
  for (std::size_t i = 0; i < test.size(); ++i) {
    core::VfhSignature s;
    std::copy(test.features().row(i), test.features().row(i) + 308, s.begin());
    EXPECT_EQ(recognizer.classify(s).class_name, test.records()[i].class_name) << i;
    EXPECT_EQ(recognizer.nearest(s, 1)[0].view->class_name, test.records()[i].class_name) << i;
  }
  // Every training view finds itself first.
  const VfhViewDatabase& db = recognizer.database();
  for (std::size_t i = 0; i < db.size(); ++i) {
    core::VfhSignature s;
    std::copy(db.features().row(i), db.features().row(i) + 308, s.begin());
    const std::vector<ViewMatch> m = recognizer.nearest(s, 3);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0].index, i);
    EXPECT_EQ(m[0].distance, 0.0f);
    EXPECT_LE(m[1].distance, m[2].distance);
  }
  const std::string bytes = recognizer.serialize();
  const VfhRecognizer back = VfhRecognizer::deserialize(bytes);
  EXPECT_EQ(back.serialize(), bytes);
  for (std::size_t i = 0; i < test.size(); ++i) {
    core::VfhSignature s;
    std::copy(test.features().row(i), test.features().row(i) + 308, s.begin());
    EXPECT_EQ(back.classify(s).class_name, recognizer.classify(s).class_name);
    EXPECT_EQ(back.nearest(s, 2)[1].index, recognizer.nearest(s, 2)[1].index);
  }
  std::string corrupt = bytes;
  corrupt[corrupt.size() - 5] ^= 0x40;
  EXPECT_THROW(VfhRecognizer::deserialize(corrupt), std::runtime_error);
  EXPECT_THROW(VfhRecognizer::deserialize(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(VfhRecognizer::deserialize("not a model\n"), std::runtime_error);
}

core::VfhSignature signature_of(const VfhViewDatabase& db, std::size_t i) {
  core::VfhSignature s;
  std::copy(db.features().row(i), db.features().row(i) + s.size(), s.begin());
  return s;
}

TEST(NoveltyGate, IsTheQuantileOfEachViewsDistanceToOtherInstances) {
  // Three instances, two views each: the limit comes from the nearest view of another
  // instance, never from the view's own instance (whose views here lie closest).
  VfhViewDatabase db;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int instance = 0; instance < 3; ++instance) {
    core::VfhSignature base;
    for (float& v : base) v = u(rng);
    for (int view = 0; view < 2; ++view) {
      core::VfhSignature s = base;
      for (float& v : s) v += 0.01f * u(rng);
      ViewRecord r;
      r.class_name = instance == 2 ? "b" : "a";
      r.instance = "i" + std::to_string(instance);
      db.add(r, s);
    }
  }
  std::vector<float> expected;
  for (std::size_t i = 0; i < db.size(); ++i) {
    float best = INFINITY;
    for (std::size_t j = 0; j < db.size(); ++j)
      if (db.records()[j].instance != db.records()[i].instance)
        best = std::min(best, chi_square_distance(db.features().row(i), db.features().row(j),
                                                  db.features().dims));
    expected.push_back(best);
  }
  std::sort(expected.begin(), expected.end());
  const ChiSquareIndex index(db.features());
  const NoveltyGate all = NoveltyGate::measure(db, index, 1.0);
  EXPECT_EQ(all.held_out, 6u);
  EXPECT_FLOAT_EQ(all.limit, expected.back());
  EXPECT_FLOAT_EQ(NoveltyGate::measure(db, index, 0.5).limit, expected[2]);
  EXPECT_GT(expected.front(), 10 * chi_square_distance(db.features().row(0), db.features().row(1),
                                                       db.features().dims));
  EXPECT_THROW(NoveltyGate::measure(db, index, 0.0), std::invalid_argument);
}

TEST(VfhRecognizer, CallsAShapeNoTrainingViewHasUnknown) {
  SvmTrainingOptions svm;
  svm.log2_c = {1, 5, 9};
  svm.log2_gamma = {-9, -5, -1};
  svm.folds = 3;
  VfhRecognizer recognizer = VfhRecognizer::train(shape_database(20, 1, 2), {}, svm);
  const VfhViewDatabase test = shape_database(10, 2);  // boxes, cylinders and spheres
  EXPECT_FALSE(recognizer.classify(signature_of(test, 0)).novelty.has_value());
  recognizer.measure_novelty_gate();
  ASSERT_TRUE(recognizer.novelty_gate().has_value());
  int known_rejected = 0, spheres_rejected = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    const ClassPrediction p = recognizer.classify(signature_of(test, i));
    ASSERT_TRUE(p.novelty.has_value());
    EXPECT_EQ(p.unknown, *p.novelty > 1.0) << i;
    (test.records()[i].class_name == "sphere" ? spheres_rejected : known_rejected) += p.unknown;
  }
  EXPECT_LE(known_rejected, 2);    // of 20 unseen boxes and cylinders
  EXPECT_GE(spheres_rejected, 9);  // of 10 spheres
  // The model file keeps the gate; a file without one classifies without it.
  const VfhRecognizer back = VfhRecognizer::deserialize(recognizer.serialize());
  ASSERT_TRUE(back.novelty_gate().has_value());
  EXPECT_EQ(back.novelty_gate()->limit, recognizer.novelty_gate()->limit);
  EXPECT_EQ(back.serialize(), recognizer.serialize());
}

}  // namespace
}  // namespace kinsim::recognition
